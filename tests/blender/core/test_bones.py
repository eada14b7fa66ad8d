# SPDX-License-Identifier: GPL-3.0-or-later

import numpy as np
import pytest

from addon_source import module

bones_module = module("core.bones")
errors = module("core.errors")


def armature(matrix=None, deform=(True, True, False), selected=(False, True, False)):
    """root -> arm (connected) -> ik (not deform), armature space."""
    return bones_module.ArmatureBones(
        names=["root", "arm", "ik"], parents=[None, "root", "arm"],
        heads=np.array([[0, 0, 0], [0, 0, 1], [0, 0, 2]], dtype=np.float64),
        tails=np.array([[0, 0, 1], [0, 0, 2], [0, 1, 2]], dtype=np.float64),
        connected=[False, True, False], deform=list(deform), selected=list(selected),
        matrix=np.eye(4) if matrix is None else matrix)


def scale_and_move():
    m = np.diag([2.0, 2.0, 2.0, 1.0])
    m[:3, 3] = (1, 2, 3)
    return m


def test_engine_bones_are_in_world_space_with_the_users_choice():
    bones = armature(scale_and_move()).engine_bones("SELECTED")
    assert [b["name"] for b in bones] == ["root", "arm", "ik"]
    assert [b["parent"] for b in bones] == [None, "root", "arm"]
    assert bones[1]["head"] == [1.0, 2.0, 5.0] and bones[1]["tail"] == [1.0, 2.0, 7.0]
    assert [b["fit"] for b in bones] == [True, True, True] and [b["fixed"] for b in bones] == [True, False, True]
    assert [b["deform"] for b in bones] == [True, True, False]
    assert [b["connected"] for b in bones] == [False, True, False]
    assert all(isinstance(c, float) for b in bones for c in b["head"] + b["tail"])
    assert all(b["fit"] for b in armature().engine_bones("DEFORM"))


def test_no_bone_to_fit_is_refused_before_the_engine_runs():
    with pytest.raises(errors.FitError, match="the armature has no deform bones"):
        armature(deform=(False, False, False)).engine_bones("DEFORM")
    with pytest.raises(errors.FitError, match="select deform bones"):
        armature(selected=(False, False, True)).engine_bones("SELECTED")


def test_local_ends_undo_the_armature_matrix():
    bones = armature(scale_and_move())
    world = {b["name"]: (np.array(b["head"]), np.array(b["tail"])) for b in bones.engine_bones("DEFORM")}
    heads, tails = bones.local_ends(world)
    np.testing.assert_allclose(heads, bones.heads, atol=1e-12)
    np.testing.assert_allclose(tails, bones.tails, atol=1e-12)


@pytest.mark.parametrize("change, message", [
    (lambda w: w.pop("ik"), "no position for bone 'ik'"),
    (lambda w: w.update(arm=(np.array([0, 0, np.nan]), np.zeros(3))), "non-finite position for bone 'arm'"),
    (lambda w: w.update(root=(np.ones(3), np.ones(3))), "shrank bone 'root' to zero length"),
])
def test_unusable_engine_results_are_refused(change, message):
    bones = armature()
    world = {name: (bones.heads[i], bones.tails[i]) for i, name in enumerate(bones.names)}
    change(world)
    with pytest.raises(errors.FitError, match=message):
        bones.local_ends(world)


def test_deform_leaves_out_a_helper_the_meshes_weight_by_a_trace():
    """Where the meshes are weighted to the armature, a deform bone whose group adds up to less than one vertex's
    worth (a floor root) is not fitted by 'DEFORM'; a bone without a group is, and so is every bone where no bone's
    group reaches one vertex (a template over meshes weighted to another rig, or not at all)."""
    bones = armature(deform=(True, True, True))
    bones.group_weights = {"root": 0.48, "arm": 240.0}
    assert bones.helpers() == ["root"]
    assert [b["fit"] for b in bones.engine_bones("DEFORM")] == [False, True, True]  # ik: no group
    # the user's choice stands: a selected helper is fitted; the bones not selected stay, with their groups
    # (ik, in no group of meshes weighted to the armature, has no weights to keep and follows)
    assert [b["fit"] for b in bones.engine_bones("SELECTED")] == [False, True, False]
    assert [b["fixed"] for b in bones.engine_bones("SELECTED")] == [False, False, False]  # none takes part
    bones.selected = [True, True, False]
    assert [b["fit"] for b in bones.engine_bones("SELECTED")] == [True, True, False]
    bones.group_weights = {"root": 0.48, "arm": 0.2}
    assert bones.helpers() == [] and all(b["fit"] for b in bones.engine_bones("DEFORM"))
    bones.group_weights = {}
    assert bones.helpers() == []



def test_deform_leaves_out_the_bones_in_no_group_of_meshes_bound_to_the_armature():
    """The meshes' own rig (bound and weighted): a deform bone in none of their groups deforms nothing (a pole
    target), and 'DEFORM' leaves it out, naming it; a template over meshes weighted to another rig (not bound) fits
    it, and 'SELECTED' fits it where the user chose it."""
    bones = armature(deform=(True, True, True))
    bones.group_weights = {"root": 40.0, "arm": 240.0}
    assert bones.ungrouped() == [] and all(b["fit"] for b in bones.engine_bones("DEFORM"))
    bones.bound = True
    assert bones.ungrouped() == ["ik"]
    assert [b["fit"] for b in bones.engine_bones("DEFORM")] == [True, True, False]
    assert bones.left_out_notes("DEFORM", True) == \
        ["not fitted (they follow their parents), in no vertex group of the meshes bound to the armature: ik"]
    bones.selected = [False, True, True]
    assert [b["fit"] for b in bones.engine_bones("SELECTED")] == [True, True, True]
    assert bones.left_out_notes("SELECTED", True) == []
    bones.group_weights = {"root": 0.2}  # bound, but weighted by no more than a trace: nothing is left out so
    assert bones.ungrouped() == []


def test_the_report_names_the_bones_deform_leaves_out():
    bones = armature(deform=(True, True, True))
    bones.group_weights = {"root": 0.48, "arm": 240.0}
    assert bones.left_out_notes("DEFORM", True) == \
        ["not fitted (they follow their parents), weighted by less than one vertex's worth: root"]
    assert bones.left_out_notes("DEFORM", False) == ["given no group, weighted by less than one vertex's worth: root"]
    bones.selected = [True, False, False]
    assert bones.left_out_notes("SELECTED", True) == []
    bones.selected = [False, True, False]
    assert bones.left_out_notes("SELECTED", True) == bones.left_out_notes("DEFORM", True)


def chain_with_leaf(name="arm_end", connected=False, leaf_head=(0, 0, 2)):
    """root -> arm -> a leaf bone (`name`), every bone deforming, none selected."""
    return bones_module.ArmatureBones(
        names=["root", "arm", name], parents=[None, "root", "arm"],
        heads=np.array([[0, 0, 0], [0, 0, 1], leaf_head], dtype=np.float64),
        tails=np.array([[0, 0, 1], [0, 0, 2], [0, 0, 3]], dtype=np.float64),
        connected=[False, True, connected], deform=[True] * 3, selected=[False] * 3, matrix=np.eye(4))


@pytest.mark.parametrize("name,connected", [("arm_end", True), ("arm_end", False), ("HeadTop_End", False)])
def test_deform_leaves_out_a_leaf_that_marks_a_chains_end_where_the_meshes_carry_no_groups(name, connected):
    """An FBX leaf bone ('..._end' at its parent's tail, no children) follows its parent, unless its group holds a
    vertex's worth: then it deforms."""
    bones = chain_with_leaf(name, connected)
    assert bones.leaf_ends() == [name]
    assert [b["fit"] for b in bones.engine_bones("DEFORM")] == [True, True, False]
    assert bones.left_out_notes("DEFORM", True) == \
        [f"not fitted (they follow their parents), leaf bones marking where a chain ends: {name}"]
    assert bones.left_out_notes("DEFORM", False) == [f"given no group, leaf bones marking where a chain ends: {name}"]
    bones.selected = [False, False, True]  # chosen, it is fitted
    assert [b["fit"] for b in bones.engine_bones("SELECTED")] == [True, True, True]
    bones.group_weights = {"root": 50.0}  # the meshes weighted to the rig, the leaf in no group (as an FBX has it)
    assert bones.leaf_ends() == [name]
    bones.group_weights = {"root": 50.0, name: 3.0}  # its group holds weight: it deforms
    assert bones.leaf_ends() == [] and all(b["fit"] for b in bones.engine_bones("DEFORM"))


def test_a_chain_of_end_markers_is_left_out_whole():
    """Mixamo's HeadTop_End, and the FBX's leaf HeadTop_End_end after it: both mark the head's end."""
    bones = bones_module.ArmatureBones(
        names=["Head", "HeadTop_End", "HeadTop_End_end"], parents=[None, "Head", "HeadTop_End"],
        heads=np.array([[0, 0, 0], [0, 0, 1], [0, 0, 2]], dtype=np.float64),
        tails=np.array([[0, 0, 1], [0, 0, 2], [0, 0, 3]], dtype=np.float64),
        connected=[False, False, False], deform=[True] * 3, selected=[False] * 3, matrix=np.eye(4))
    assert bones.leaf_ends() == ["HeadTop_End", "HeadTop_End_end"]
    bones.group_weights = {"HeadTop_End_end": 2.0}  # the leaf deforms: so does the bone it hangs from
    assert bones.leaf_ends() == []


@pytest.mark.parametrize("change", ["not a leaf", "apart from its parent", "another name", "a root"])
def test_a_bone_that_only_looks_like_a_chains_end_is_fitted(change):
    if change == "not a leaf":
        bones = bones_module.ArmatureBones(
            names=["root", "arm_end", "hand"], parents=[None, "root", "arm_end"],
            heads=np.array([[0, 0, 0], [0, 0, 1], [0, 0, 2]], dtype=np.float64),
            tails=np.array([[0, 0, 1], [0, 0, 2], [0, 0, 3]], dtype=np.float64),
            connected=[False, True, True], deform=[True] * 3, selected=[False] * 3, matrix=np.eye(4))
    elif change == "apart from its parent":
        bones = chain_with_leaf(leaf_head=(0, 0.1, 2))
    elif change == "another name":
        bones = chain_with_leaf("arm_tip", connected=True)
    else:
        bones = bones_module.ArmatureBones(
            names=["root_end"], parents=[None], heads=np.zeros((1, 3)), tails=np.ones((1, 3)), connected=[False],
            deform=[True], selected=[False], matrix=np.eye(4))
    assert bones.leaf_ends() == [] and all(b["fit"] for b in bones.engine_bones("DEFORM"))


def test_a_long_chain_of_end_markers_and_a_rig_of_nothing_else():
    """Found without recursion (a chain of 600 '_end' bones had raised RecursionError); a rig whose only deform
    bones are such markers fits them; a helper is named as a helper alone."""
    count = 600
    names = ["root"] + [f"b{k}_end" for k in range(count)]
    heads = np.array([[0, 0, k] for k in range(count + 1)], dtype=np.float64)
    long_chain = bones_module.ArmatureBones(
        names=names, parents=[None] + names[:-1], heads=heads, tails=heads + [0, 0, 1],
        connected=[False] + [True] * count, deform=[True] * (count + 1), selected=[False] * (count + 1),
        matrix=np.eye(4))
    assert long_chain.leaf_ends() == names[1:]
    long_chain.deform[0] = False
    fitted = [b for b in long_chain.engine_bones("DEFORM") if b["fit"] and b["deform"]]
    assert long_chain.leaf_ends() == [] and len(fitted) == count
    bones = chain_with_leaf("Head_end", connected=True)
    bones.group_weights = {"root": 50.0, "Head_end": 0.5}
    assert bones.helpers() == ["Head_end"] and bones.leaf_ends() == []
