# SPDX-License-Identifier: GPL-3.0-or-later
"""A metarig's arms moved to the character's shoulders: the arm found in the meshes and the remap of core.arm_tops."""
import numpy as np
import pytest

from addon_source import module

arm_tops = module("core.arm_tops")
metarig = module("core.metarig")
bones_module = module("core.bones")

UP = np.array([0.0, 0.0, 1.0])


def box(lo, hi):
    """A closed box as (V, T), outward."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    V = np.array([[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)], dtype=np.float64)
    T = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1], [2, 3, 7], [2, 7, 6],
                  [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return V, T


def soup(*boxes):
    V, T, offset = [], [], 0
    for lo, hi in boxes:
        v, t = box(lo, hi)
        V.append(v)
        T.append(t + offset)
        offset += len(v)
    return np.concatenate(V), np.concatenate(T)


def arm(side, height, thickness=0.2, slope=0.0):
    """An arm held out from the torso's side at x = 0.4 to x = 1.6, as twelve boxes; its middle line at `height` by
    the torso, falling by `slope` per unit out."""
    return [((side * x if side > 0 else side * (x + 0.1), -0.1, height - slope * (x + 0.05 - 0.4) - thickness / 2),
             (side * (x + 0.1) if side > 0 else side * x, 0.1, height - slope * (x + 0.05 - 0.4) + thickness / 2))
            for x in np.arange(0.4, 1.6 - 1e-9, 0.1)]


def character(arms=True, slope=0.0):
    """Legs to z = 1, a torso x in [-0.4, 0.4] to z = 2, a big head to z = 3.2, and arms held out at z = 1.85."""
    parts = [((-0.3, -0.1, 0), (-0.1, 0.1, 1)), ((0.1, -0.1, 0), (0.3, 0.1, 1)), ((-0.4, -0.2, 1), (0.4, 0.2, 2)),
             ((-0.5, -0.3, 2), (0.5, 0.3, 3.2))]
    if arms:
        parts += arm(1, 1.85, slope=slope) + arm(-1, 1.85, slope=slope)
    else:  # hanging by the torso's sides
        parts += [((0.45, -0.1, 1.0), (0.6, 0.1, 1.95)), ((-0.6, -0.1, 1.0), (-0.45, 0.1, 1.95))]
    return soup(*parts)


def bone(name, head, tail, parent=None, connected=False):
    return {"name": name, "parent": parent, "head": list(map(float, head)), "tail": list(map(float, tail)),
            "connected": connected}


def metarig_bones(shoulder_height=2.6):
    """A metarig of human proportions scaled to the character's height: its shoulders at `shoulder_height`."""
    bones = [bone("spine", (0, 0, 1), (0, 0, 2.5)), bone("spine.004", (0, 0, 2.5), (0, 0, 2.7), "spine", True),
             bone("spine.006", (0, 0, 2.7), (0, 0, 3.0), "spine.004", True)]
    for side, s in (("L", 1), ("R", -1)):
        dz = shoulder_height - 2.6
        bones += [bone(f"thigh.{side}", (s * 0.2, 0, 1), (s * 0.2, 0, 0.5), "spine"),
                  bone(f"shin.{side}", (s * 0.2, 0, 0.5), (s * 0.2, 0, 0.05), f"thigh.{side}", True),
                  bone(f"shoulder.{side}", (s * 0.05, 0, 2.6 + dz), (s * 0.3, 0, 2.6 + dz), "spine"),
                  bone(f"upper_arm.{side}", (s * 0.35, 0, 2.6 + dz), (s * 0.8, 0, 2.4 + dz), f"shoulder.{side}"),
                  bone(f"forearm.{side}", (s * 0.8, 0, 2.4 + dz), (s * 1.2, 0, 2.2 + dz), f"upper_arm.{side}", True),
                  bone(f"hand.{side}", (s * 1.2, 0, 2.2 + dz), (s * 1.35, 0, 2.15 + dz), f"forearm.{side}", True)]
    return bones


ARMS, LEGS = ["upper_arm.L", "upper_arm.R"], ["thigh.L", "thigh.R"]


def test_the_torso_side_is_the_cross_section_that_crosses_the_middle():
    V, T = soup(((-0.4, -0.2, 0), (0.4, 0.2, 1)), ((0.6, -0.1, 0.4), (0.9, 0.1, 0.6)))  # a torso, a hand beside it
    C = V[T][..., [0, 2, 1]]  # out (x), height (z), depth (y)

    def out(offset, sign=1):
        moved = C.copy()
        moved[..., 0] = sign * moved[..., 0] - offset
        return moved
    assert arm_tops.slice_reach(C, 0.5) == pytest.approx(0.4)  # not the hand's 0.9
    assert arm_tops.slice_reach(out(0, -1), 0.5) == pytest.approx(0.4)
    assert arm_tops.slice_reach(out(0.5), 0.5) is None  # from x = 0.5 out: no piece crosses it
    assert arm_tops.slice_reach(C, 2.0) is None  # above the meshes
    # the torso's front face is two triangles, which meet at their diagonal a rounding apart: at these heights they
    # are two pieces without the tolerance (0.12 and 0.16 out), one within it
    for height in (0.65, 0.7):
        assert arm_tops.slice_reach(C, height) < 0.2
        assert arm_tops.slice_reach(C, height, tolerance=1e-9) == pytest.approx(0.4)


@pytest.mark.parametrize("slope", [0.0, 0.3])
def test_an_arm_held_out_meets_the_body_at_the_torsos_side(slope):
    V, T = character(slope=slope)
    axes = arm_tops.frame(UP, (1, 0, 0))
    diagonal = np.linalg.norm(V.max(0) - V.min(0))
    for side in (1, -1):
        arm = arm_tops.find_arm(V, T, axes, side, diagonal)
        assert arm.reach == pytest.approx(1.6) and arm.torso == pytest.approx(0.4)
        # the arm's middle line by the torso; sloped, the stepped boxes' line passes within half a step of it
        np.testing.assert_allclose(arm.point(arm.torso, axes), [side * 0.4, 0, 1.85], atol=0.002 + 0.05 * slope)
        assert arm.slope == pytest.approx(-slope, abs=0.05)  # falling out


def test_no_arm_is_found_where_the_arms_hang_or_the_body_is_as_wide():
    V, T = character(arms=False)
    axes = arm_tops.frame(UP, (1, 0, 0))
    diagonal = np.linalg.norm(V.max(0) - V.min(0))
    assert arm_tops.find_arm(V, T, axes, 1, diagonal) is None
    bones = metarig_bones()
    assert arm_tops.arms_to_shoulders(bones, ARMS, LEGS, V, T) == (bones, None)
    wide = soup(((-1.6, -0.5, 0), (1.6, 0.5, 3.2)))
    assert arm_tops.find_arm(*wide, axes, 1, np.linalg.norm([3.2, 1, 3.2])) is None


def test_a_metarigs_arms_go_to_the_shoulders_and_its_spine_is_stretched_to_them():
    V, T = character()
    bones = metarig_bones()
    moved, distance = arm_tops.arms_to_shoulders(bones, ARMS, LEGS, V, T)
    assert distance == pytest.approx(np.linalg.norm([0.05, 0, 0.75]))
    by_name = {b["name"]: b for b in moved}
    hips, old, new, top = 1.0, 2.6, 1.85, 3.0
    scale = arm_tops.ARM_SHARE * (1.6 - 0.4) / arm_tops.chain_length(bones, "upper_arm.L")
    for s, side in ((1, "L"), (-1, "R")):
        target = np.array([s * 0.4, 0, 1.85])
        np.testing.assert_allclose(by_name[f"upper_arm.{side}"]["head"], target, atol=1e-9)
        # the chain scaled about its head, its shape kept: the hand's tail at the share of the arm asked
        np.testing.assert_allclose(by_name[f"forearm.{side}"]["head"], target + scale * np.array([s * 0.45, 0, -0.2]),
                                   atol=1e-9)
        np.testing.assert_allclose(by_name[f"hand.{side}"]["tail"], target + scale * np.array([s * 1.0, 0, -0.45]),
                                   atol=1e-9)
        # the shoulder bone's tail goes with the upper arm, its head is stretched with the spine
        np.testing.assert_allclose(by_name[f"shoulder.{side}"]["tail"], [s * 0.35, 0, 1.85], atol=1e-9)
        np.testing.assert_allclose(by_name[f"shoulder.{side}"]["head"], [s * 0.05, 0, new], atol=1e-9)
        # the legs stay
        for end in ("head", "tail"):
            assert by_name[f"thigh.{side}"][end] == next(b for b in bones if b["name"] == f"thigh.{side}")[end]
    # piecewise linear along the vertical: the hips and the top stay, the shoulders' height goes to the arms', the
    # neck keeps the torso's scale up to the head bone's head, and the head bone reaches the rest of the way
    torso = (new - hips) / (old - hips)
    assert by_name["spine"]["head"] == [0, 0, 1]
    assert by_name["spine"]["tail"][2] == pytest.approx(hips + (2.5 - hips) * torso)
    assert by_name["spine.004"]["tail"][2] == pytest.approx(new + (2.7 - old) * torso)
    assert by_name["spine.006"]["head"][2] == pytest.approx(new + (2.7 - old) * torso)
    assert by_name["spine.006"]["tail"] == pytest.approx([0, 0, top])
    assert bones[0]["tail"] == [0, 0, 2.5]  # the caller's list is not changed


def test_a_metarig_whose_shoulders_are_near_the_arms_found_is_left_as_it_is():
    V, T = character()
    bones = metarig_bones(shoulder_height=1.9)  # 5 points of the diagonal (4.5) off at most
    assert arm_tops.arms_to_shoulders(bones, ARMS, LEGS, V, T) == (bones, None)


def test_a_turned_character_and_metarig_are_moved_along_their_own_frame():
    """Both turned 0.5 rad about y: every end is the turned image of the upright result's."""
    turn = np.array([[np.cos(0.5), 0, np.sin(0.5)], [0, 1, 0], [-np.sin(0.5), 0, np.cos(0.5)]])
    V, T = character()
    bones = metarig_bones()
    upright, _ = arm_tops.arms_to_shoulders(bones, ARMS, LEGS, V, T)
    turned_bones = [dict(b, head=list(turn @ b["head"]), tail=list(turn @ b["tail"])) for b in bones]
    turned, _ = arm_tops.arms_to_shoulders(turned_bones, ARMS, LEGS, V @ turn.T, T)
    for a, b in zip(upright, turned):
        for end in ("head", "tail"):
            np.testing.assert_allclose(turn @ a[end], b[end], atol=1e-9, err_msg=(a["name"], end))


def test_the_arm_bases_are_rigifys_arms():
    bones = bones_module.ArmatureBones(
        names=["spine", "upper_arm.L", "forearm.L", "upper_arm.R"], parents=[None, "spine", "upper_arm.L", "spine"],
        heads=np.zeros((4, 3)), tails=np.ones((4, 3)), connected=[False, False, True, False],
        deform=[True] * 4, selected=[True] * 4, matrix=np.eye(4),
        rigify_types={"spine": "spines.basic_spine", "upper_arm.L": "limbs.arm", "upper_arm.R": "limbs.arm"})
    assert metarig.arm_bases(bones) == ["upper_arm.L", "upper_arm.R"]
