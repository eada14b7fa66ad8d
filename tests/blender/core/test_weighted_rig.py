# SPDX-License-Identifier: GPL-3.0-or-later
"""core.weighted_rig: Keep Pose's and Align First's Auto for an armature the meshes are already weighted to."""

import numpy as np
import pytest

from addon_source import module

bones_module = module("core.bones")
options = module("core.options")
weighted_rig = module("core.weighted_rig")


def chain(group_weights, bound=True):
    """Three deform bones in a chain, with the meshes' group weights summed per bone (absent: no group), the meshes
    bound to it or not."""
    return bones_module.ArmatureBones(
        names=["hips", "spine", "head"], parents=[None, "hips", "spine"], heads=np.zeros((3, 3)),
        tails=np.ones((3, 3)), connected=[False, True, True], deform=[True] * 3, selected=[True] * 3,
        matrix=np.eye(4), group_weights=group_weights, bound=bound)


WEIGHTED = {"hips": 40.0, "spine": 25.5, "head": 80.0}


def test_a_rig_the_meshes_are_weighted_to_is_held_and_aligned_first():
    chosen, notes, align_note = weighted_rig.weighted_rig_options("Armature", chain(WEIGHTED), options.FitOptions())
    assert (chosen.keep_pose, chosen.align) == ("ON", "AUTO")  # Auto may still place it on the meshes' box first
    assert chosen.engine_arguments()["pose_weight"] == options.FitOptions().pose_weight > 0
    assert len(notes) == 1 and notes[0].startswith("Keep Pose (Auto)") and align_note.startswith("Align First (Auto)")
    assert "'Armature'" in notes[0] and "'Armature'" in align_note


@pytest.mark.parametrize("group_weights", [{}, {"hips": 0.5, "spine": 0.2}, {"other": 100.0}])
def test_a_template_lets_its_limbs_turn_and_is_placed_only_where_it_stands_off(group_weights):
    """No group, groups of less than one vertex's worth (traces, as core.bones.HELPER_WEIGHT), or groups of other
    bones' names: a template."""
    template = chain(group_weights)
    chosen, notes, align_note = weighted_rig.weighted_rig_options("Armature", template, options.FitOptions())
    assert (chosen.keep_pose, chosen.align, notes, align_note) == ("OFF", "AUTO", [], None)
    assert chosen.engine_arguments()["pose_weight"] == 0.0


@pytest.mark.parametrize("change", ["not bound", "paper", "weight 0"])
def test_a_rig_is_held_only_where_the_meshes_are_bound_to_it_and_a_pose_weight_holds_it(change):
    """Meshes weighted to another armature of the same bones' names (not bound to this one); the paper's energy,
    which holds no pose; a pose weight of 0, which holds nothing."""
    bones = chain(WEIGHTED, bound=change != "not bound")
    chosen = options.FitOptions(model="PAPER" if change == "paper" else "CENTRING",
                                pose_weight=0.0 if change == "weight 0" else 1.0)
    chosen, notes, align_note = weighted_rig.weighted_rig_options("Armature", bones, chosen)
    assert (chosen.keep_pose, chosen.align, notes, align_note) == ("OFF", "AUTO", [], None)


def test_an_unknown_keep_pose_is_named():
    with pytest.raises(module("core.errors").FitError, match="Keep Pose must be one of AUTO, ON, OFF, not 'on'"):
        weighted_rig.weighted_rig_options("Armature", chain(WEIGHTED), options.FitOptions(keep_pose="on"))


def test_the_users_choices_stay():
    bones = chain(WEIGHTED)
    for keep_pose in ("ON", "OFF"):
        for align in ("ON", "OFF", "AUTO"):
            chosen, notes, align_note = weighted_rig.weighted_rig_options(
                "Armature", bones, options.FitOptions(keep_pose=keep_pose, align=align))
            assert (chosen.keep_pose, chosen.align, notes) == (keep_pose, align, [])
            assert (align_note is not None) == ((keep_pose, align) == ("ON", "AUTO"))
    chosen, _, align_note = weighted_rig.weighted_rig_options("Armature", bones, options.FitOptions(align="OFF"))
    assert (chosen.keep_pose, chosen.align, align_note) == ("ON", "OFF", None)


def test_selected_bones_and_weights_only_are_not_aligned():
    """Selected Bones keeps the other bones where they are, so the rig is not moved as a whole; with Move Bones off
    nothing is held or moved."""
    selected = options.FitOptions(bones="SELECTED")
    chosen, notes, align_note = weighted_rig.weighted_rig_options("Armature", chain(WEIGHTED), selected)
    assert (chosen.keep_pose, len(notes), align_note) == ("ON", 1, None)
    weights_only = options.FitOptions(move_bones=False)
    chosen, notes, align_note = weighted_rig.weighted_rig_options("Armature", chain(WEIGHTED), weights_only)
    assert (chosen.keep_pose, notes, align_note) == ("OFF", [], None)


def test_auto_and_unknown_keep_pose_are_refused_by_the_engine_arguments():
    with pytest.raises(ValueError, match="chosen with the scene"):
        options.FitOptions().engine_arguments()
    with pytest.raises(ValueError, match="Keep Pose must be one of AUTO, ON, OFF, not 'MAYBE'"):
        options.FitOptions(keep_pose="MAYBE").engine_arguments()
