# SPDX-License-Identifier: GPL-3.0-or-later
"""A metarig's legs shortened to the crotch: the vertical remap of core.leg_tops."""
import numpy as np

from addon_source import module

leg_tops = module("core.leg_tops")
metarig = module("core.metarig")
bones_module = module("core.bones")


def bone(name, head, tail):
    return {"name": name, "parent": None, "head": list(head), "tail": list(tail)}


def legs_and_spine():
    """Feet at 0, thigh heads at 1, the head's top at 2 (world z)."""
    return [bone("spine", (0, 0, 1), (0, 0, 2)), bone("thigh.L", (0.2, 0, 1), (0.2, 0, 0.5)),
            bone("shin.L", (0.2, 0, 0.5), (0.2, 0, 0)), bone("thigh.R", (-0.2, 0, 1), (-0.2, 0, 0.5)),
            bone("shin.R", (-0.2, 0, 0.5), (-0.2, 0, 0))]


def test_thigh_heads_go_to_a_reach_above_the_crotch_the_floor_and_top_stay():
    bones = legs_and_spine()
    lowered, heights = leg_tops.lowered_to_crotch(bones, ["thigh.L", "thigh.R"], crotch=0.5, diagonal=2.0)
    target = 0.5 + leg_tops.CROTCH_REACH * 2.0
    assert heights == (1.0, target)
    by_name = {b["name"]: b for b in lowered}
    assert np.allclose(by_name["thigh.L"]["head"], [0.2, 0, target])
    assert np.allclose(by_name["spine"]["head"], [0, 0, target])
    assert np.allclose(by_name["shin.R"]["tail"], [-0.2, 0, 0]) and np.allclose(by_name["spine"]["tail"], [0, 0, 2])
    # piecewise linear: the knee halfway down the legs stays halfway
    assert np.isclose(by_name["shin.L"]["head"][2], target / 2)
    assert by_name["thigh.L"]["head"][:2] == [0.2, 0]  # only heights change
    assert bones[1]["head"] == [0.2, 0, 1]  # the caller's list is not changed


def test_a_turned_metarig_is_remapped_along_its_own_up():
    """The same legs turned 0.5 rad about y, with up turned as they are: every end is the turned image of the
    upright remap's."""
    c, s = np.cos(0.5), np.sin(0.5)
    turn = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    bones = legs_and_spine()
    turned = [dict(b, head=list(turn @ b["head"]), tail=list(turn @ b["tail"])) for b in bones]
    upright, heights = leg_tops.lowered_to_crotch(bones, ["thigh.L", "thigh.R"], crotch=0.5, diagonal=2.0)
    lowered, turned_heights = leg_tops.lowered_to_crotch(turned, ["thigh.L", "thigh.R"], crotch=0.5, diagonal=2.0,
                                                         up=turn @ [0, 0, 1])
    assert np.allclose(turned_heights, heights)
    for a, b in zip(upright, lowered):
        assert np.allclose(turn @ a["head"], b["head"]) and np.allclose(turn @ a["tail"], b["tail"])
    # read along the world's vertical instead, the turned legs are still taken to stand (0.5 rad < 60 degrees), and
    # would be remapped wrongly: up must be the metarig's
    wrong, _ = leg_tops.lowered_to_crotch(turned, ["thigh.L", "thigh.R"], crotch=0.5, diagonal=2.0)
    assert not np.allclose(wrong[0]["head"], lowered[0]["head"])


def chained(bones):
    """The shins as the thighs' connected children, as fit_bones' bone list has them."""
    return [dict(b, parent=b["name"].replace("shin", "thigh"), connected=True) if b["name"].startswith("shin") else b
            for b in bones]


def test_the_metarigs_up_runs_from_its_ankles_to_its_thigh_heads_however_it_stands():
    c, s = np.cos(0.5), np.sin(0.5)
    for turn in (np.eye(3), np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]), np.diag([-1.0, 1.0, 1.0])):  # a mirror too
        bones = [dict(b, head=list(turn @ b["head"]), tail=list(turn @ b["tail"])) for b in chained(legs_and_spine())]
        assert np.allclose(leg_tops.legs_up(bones, ["thigh.L", "thigh.R"]), turn @ [0, 0, 1])
    upside_down = [dict(b, head=[b["head"][0], 0, -b["head"][2]], tail=[b["tail"][0], 0, -b["tail"][2]])
                   for b in chained(legs_and_spine())]
    assert np.allclose(leg_tops.legs_up(upside_down, ["thigh.L", "thigh.R"]), [0, 0, -1])
    no_shins = [b for b in legs_and_spine() if not b["name"].startswith("shin")]  # the thighs' own tails
    assert np.allclose(leg_tops.legs_up(no_shins, ["thigh.L", "thigh.R"]), [0, 0, 1])
    flat = [dict(b, tail=b["head"]) if b["name"].startswith("thigh") else b for b in no_shins]
    assert leg_tops.legs_up(flat, ["thigh.L", "thigh.R"]) is None


def test_the_meshes_stand_along_up_unless_it_runs_through_their_depth():
    rng = np.random.default_rng(1)
    standing = rng.uniform([-1, -0.2, 0], [1, 0.2, 2], size=(500, 3))  # a T-pose: wide and tall, shallow
    assert leg_tops.meshes_stand(standing, np.array([0, 0, 1.0]), [1, 0, 0])
    assert not leg_tops.meshes_stand(standing, np.array([0, 1.0, 0]), [1, 0, 0])  # a metarig lying on its back
    assert leg_tops.meshes_stand(standing, np.array([0, 0, 1.0]), [0, 0, 1])  # no direction across: no judgement


def test_legs_that_reach_no_higher_or_no_crotch_stay():
    bones = legs_and_spine()
    assert leg_tops.lowered_to_crotch(bones, ["thigh.L", "thigh.R"], crotch=0.98, diagonal=2.0) == (bones, None)
    assert leg_tops.lowered_to_crotch(bones, ["thigh.L", "thigh.R"], crotch=None, diagonal=2.0) == (bones, None)
    assert leg_tops.lowered_to_crotch(bones, ["thigh.L", "thigh.R"], crotch=-0.5, diagonal=2.0) == (bones, None)
    spread = [dict(b, tail=[3 * b["tail"][0], 0, 1]) if b["name"].startswith("thigh") else b for b in bones]
    assert leg_tops.lowered_to_crotch(spread, ["thigh.L", "thigh.R"], crotch=0.5, diagonal=2.0) == (spread, None)
    assert leg_tops.legs_stand(bones, ["thigh.L", "thigh.R"]) and not leg_tops.legs_stand(spread, ["thigh.L"])
    # a surface lower down between the legs (a robe's closed hem) is no crotch
    low = leg_tops.LOWEST_CROTCH * 0.9
    assert leg_tops.lowered_to_crotch(bones, ["thigh.L", "thigh.R"], crotch=low, diagonal=2.0) == (bones, None)


def test_the_legs_are_the_bones_that_start_a_rigify_leg():
    names = ["spine", "thigh.L", "shin.L", "thigh.R"]
    armature = bones_module.ArmatureBones(
        names=names, parents=[None, "spine", "thigh.L", "spine"], heads=np.zeros((4, 3)), tails=np.ones((4, 3)),
        connected=[False, False, True, False], deform=[True] * 4, selected=[True] * 4, matrix=np.eye(4),
        rigify_types={"spine": "spines.basic_spine", "thigh.L": "limbs.leg", "thigh.R": "limbs.leg"})
    assert metarig.leg_bases(armature) == ["thigh.L", "thigh.R"]
