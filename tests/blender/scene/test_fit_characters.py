# SPDX-License-Identifier: GPL-3.0-or-later
"""Each FBX character's own rig, moved and scaled away, fitted back by the operator."""

import bpy
import numpy as np
import pytest

import blender_scene as bs

CHARACTERS = ["Chick", "Horse", "Male_Casual"]
REFIT = dict(bones='SELECTED', **bs.REFIT_OPTIONS)  # the bones that carry weight, as a template


def axes(bone):
    """(y, z) axes in armature space (Blender 3.4's Bone.z_axis is relative to the parent)."""
    matrix = np.array(bone.matrix_local)
    return matrix[:3, 1], matrix[:3, 2]


def z_axes(armature):
    return {bone.name: axes(bone)[1] for bone in armature.data.bones}


@pytest.fixture(params=CHARACTERS)
def displaced(request, empty_scene):
    return bs.displaced_character(bs.character(request.param))


@pytest.mark.parametrize("name", CHARACTERS)
def test_fit_moves_the_rig_back_closer_to_the_artists(name, empty_scene):
    armature, meshes, reference, weighted = bs.displaced_character(bs.character(name))
    before = bs.mean_joint_error(bs.world_ends(armature, weighted), reference)
    bs.select(meshes + [armature], armature)
    assert bpy.ops.object.cvt_fit_armature(**REFIT) == {'FINISHED'}
    after = bs.mean_joint_error(bs.world_ends(armature, weighted), reference)
    print(f"{armature.name}: mean joint error {before:.4f} -> {after:.4f}")
    assert after < before


def test_fit_writes_bones_groups_and_binding_and_keeps_the_rig(displaced):
    armature, meshes, reference, weighted = displaced
    noted = weighted[0]  # by name: edit mode makes Bone references stale
    armature.data.bones[noted]["rig_note"] = "kept"
    armature.pose.bones[noted].constraints.new('COPY_ROTATION')
    hierarchy = [(b.name, b.parent and b.parent.name, b.use_connect, b.use_deform) for b in armature.data.bones]
    old_z = z_axes(armature)
    start = bs.world_ends(armature, weighted)

    bs.select(meshes + [armature], armature)
    assert bpy.ops.object.cvt_fit_armature(**REFIT) == {'FINISHED'}
    assert bs.mean_joint_error(bs.world_ends(armature, weighted), start) > 0  # the fit was written
    # names, hierarchy, flags, custom properties and constraints stay
    assert [(b.name, b.parent and b.parent.name, b.use_connect, b.use_deform) for b in armature.data.bones] \
        == hierarchy
    assert armature.data.bones[noted]["rig_note"] == "kept"
    assert len(armature.pose.bones[noted].constraints) == 1
    # roll: each bone's new Z axis is its old one made perpendicular to the new bone
    for b in armature.data.bones:
        y, z = axes(b)
        expected = old_z[b.name] - np.dot(old_z[b.name], y) * y
        assert np.dot(z, expected / np.linalg.norm(expected)) > 1 - 1e-4, b.name
    for obj in meshes:
        weights = bs.group_memberships(obj)
        bs.assert_blended(weights)
        assert {g.name for g in obj.vertex_groups} >= set(weighted)
        assert [m.object for m in obj.modifiers if m.type == 'ARMATURE'] == [armature]
        assert obj.parent == armature


def test_one_undo_restores_bones_and_groups(displaced):
    armature, meshes, _, _ = displaced
    bs.select(meshes + [armature], armature)
    bpy.ops.ed.undo_push(message="before fit")
    before = bs.scene_state(armature, meshes)
    names = armature.name, [obj.name for obj in meshes]
    # bpy.ops pushes an undo step only when asked to (its third positional argument), as the UI always does
    assert bpy.ops.object.cvt_fit_armature('EXEC_DEFAULT', True, **REFIT) == {'FINISHED'}
    assert bs.scene_state(armature, meshes) != before
    bpy.ops.ed.undo()
    armature = bpy.data.objects[names[0]]  # undo reloads the data: references are stale
    meshes = [bpy.data.objects[name] for name in names[1]]
    bs.assert_same_state(bs.scene_state(armature, meshes), before)


@pytest.mark.parametrize("name", CHARACTERS)
def test_the_defaults_hold_and_align_a_rig_the_meshes_are_weighted_to(name, empty_scene, addon):
    """Keep Pose's Auto (core.weighted_rig): the character's own rig, moved away, is weighted to by its meshes, so
    the defaults hold its pose and take Align First, exactly as Keep Pose On and Align First On do, and bring it
    much closer than letting its limbs turn (measured: Chick 0.30% against 2.39% of the diagonal, Horse 1.65%
    against 5.06%, Male_Casual 0.58% against 1.60%). Without its groups the same rig is a template, and so is a copy
    of it, whose bones' names the groups bear but to which the meshes are not bound."""
    def fitted(options, groups=True, copy=False):
        for obj in list(bpy.data.objects):
            bpy.data.objects.remove(obj)
        armature, meshes, reference, weighted = bs.displaced_character(bs.character(name))
        if not groups:
            for obj in meshes:
                obj.vertex_groups.clear()
        if copy:
            armature = armature.copy()
            armature.data = armature.data.copy()
            bpy.context.collection.objects.link(armature)
        diagonal = np.linalg.norm(np.subtract(*bs.bbox(bs.world_vertices(meshes)[0])))
        entry, _ = addon.blender.pipeline.fit(bpy.context, armature, meshes, addon.core.options.FitOptions(**options))
        ends = bs.world_ends(armature, weighted)
        return entry, ends, bs.mean_joint_error(ends, reference) / diagonal

    entry, ends, auto = fitted({})
    assert any(w.startswith("Keep Pose (Auto): the meshes are bound and weighted to") for w in entry["notes"])
    assert any(w.startswith("Align First (Auto): the meshes are bound and weighted to") for w in entry["notes"])
    _, held_ends, _ = fitted(dict(keep_pose="ON", align="ON"))
    assert all(np.array_equal(ends[bone][k], held_ends[bone][k]) for bone in ends for k in (0, 1))
    _, _, turned = fitted(dict(keep_pose="OFF"))
    print(f"{name}: Keep Pose Auto {100 * auto:.2f}%, Off {100 * turned:.2f}% of the diagonal")
    assert auto < 0.6 * turned and auto < 0.025
    for template in (dict(groups=False), dict(copy=True)):
        entry, _, _ = fitted({}, **template)
        assert not any(w.startswith(("Keep Pose", "Align First")) and "weighted to" in w
                       for w in entry["notes"] + entry["warnings"])


@pytest.mark.parametrize("groups", [True, False])
def test_the_meshes_are_read_at_rest(empty_scene, addon, groups):
    """Male_Casual's file poses its rig (its animation's first frame, arms down): the fit reads the mesh at the
    rig's Rest Position, its own T-posed vertices, also after a script cleared its vertex groups (Blender then kept
    the mesh deformed by the pose, at Rest Position too, until the mesh was tagged for an update)."""
    armature, meshes = bs.import_fbx(bs.character("Male_Casual"))
    assert addon.blender.scene_read.posed(armature)
    if not groups:
        for obj in meshes:
            obj.vertex_groups.clear()
    prepared = addon.blender.pipeline.prepare(bpy.context, armature, meshes, addon.core.options.FitOptions())
    own = np.concatenate([[tuple(obj.matrix_world @ v.co) for v in obj.data.vertices] for obj in meshes])
    assert prepared.soup.V.shape == own.shape
    np.testing.assert_allclose(prepared.soup.V, own, atol=1e-6 * np.linalg.norm(np.ptp(own, axis=0)))
    assert armature.data.pose_position == 'POSE'


def test_align_first_brings_back_a_rig_placed_far_off(empty_scene):
    """The paper's Fig. 9 case E in Blender: the human's rig at 0.4 of its size and lifted by 40% of the diagonal.
    Without Align First the fit tangles in the chest (docs/accuracy.md); with it, the rig comes back."""
    armature, meshes = bs.import_fbx(bs.character("Male_Casual"))
    weighted = bs.weighted_bones(armature, meshes)
    reference = bs.world_ends(armature, weighted)
    low, high = bs.bbox(bs.world_vertices(meshes)[0])
    bs.displace(armature, (low + high) / 2, 0.4, np.linalg.norm(high - low) * np.array([0.0, 0.0, 0.4]))
    for bone in armature.data.bones:
        bone.select = bone.name in weighted
    before = bs.mean_joint_error(bs.world_ends(armature, weighted), reference)
    bs.select(meshes + [armature], armature)
    assert bpy.ops.object.cvt_fit_armature(align='ON', **REFIT) == {'FINISHED'}
    after = bs.mean_joint_error(bs.world_ends(armature, weighted), reference)
    print(f"far-off rig: mean joint error {before:.4f} -> {after:.4f}")
    assert after < 0.1 * before


def test_a_helper_weighted_by_a_trace_is_not_fitted(empty_scene, addon):
    """A deform bone whose vertex group holds less than one vertex's worth (a floor root, as the Stegosaurus's) is
    left out by Deform Bones where the meshes are weighted to the rig: it follows its parent, and the report says
    so (core.bones.HELPER_WEIGHT)."""
    armature, meshes = bs.import_fbx(bs.character("Chick"))
    bs.select([armature], armature)
    bpy.ops.object.mode_set(mode='EDIT')
    root = next(bone for bone in armature.data.edit_bones if bone.parent is None)
    helper = armature.data.edit_bones.new("floor_root")
    helper.head = root.head - root.vector
    helper.tail = helper.head + 0.5 * root.vector
    helper.parent, helper.use_deform = root, True
    bpy.ops.object.mode_set(mode='OBJECT')
    meshes[0].vertex_groups.new(name="floor_root").add([0], 0.3, 'REPLACE')
    bs.select(meshes + [armature], armature)
    entry, _ = addon.blender.pipeline.fit(bpy.context, armature, meshes,
                                          addon.core.options.FitOptions(keep_pose="ON"))
    assert "floor_root" not in entry["fitted_bones"] and len(entry["fitted_bones"]) > 5
    assert any("floor_root" in note and "less than one vertex" in note for note in entry["notes"])


def loose_pieces(obj):
    """Per vertex of a mesh object, its loose piece: vertices at the same position are one, edges join them."""
    parent = list(range(len(obj.data.vertices)))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    at = {}
    for v in obj.data.vertices:
        parent[root(v.index)] = root(at.setdefault(tuple(round(c, 6) for c in v.co), v.index))
    for edge in obj.data.edges:
        parent[root(edge.vertices[0])] = root(edge.vertices[1])
    return [root(i) for i in range(len(parent))]


def test_detached_face_pieces_go_wholly_to_the_artists_head(empty_scene):
    """Male_Casual's eyes and brows are six pieces of their own (10 to 42 vertices). Its artist gives them to the
    Head; after fitting the displaced rig back, each is wholly in one group, weight 1, and that group is the Head
    (docs/math.md, "Attached pieces": the heat alone had split them or given them to the Neck)."""
    armature, meshes, _, _ = bs.displaced_character(bs.character("Male_Casual"))
    body = meshes[0]
    names = {group.index: group.name for group in body.vertex_groups}
    artist = [names[max(v.groups, key=lambda g: g.weight).group] if v.groups else None for v in body.data.vertices]
    pieces = loose_pieces(body)
    small = [p for p in set(pieces) if pieces.count(p) <= 50]
    assert len(small) == 6
    bs.select(meshes + [armature], armature)
    assert bpy.ops.object.cvt_fit_armature(**REFIT) == {'FINISHED'}
    weights = bs.group_memberships(body)
    groups = [group.name for group in body.vertex_groups]
    for p in small:
        members = [i for i, q in enumerate(pieces) if q == p]
        assert {artist[i] for i in members} == {"Head"}
        held = {groups[k] for i in members for k in np.nonzero(weights[i] > 0)[0]}
        assert held == {"Head"}, (len(members), held)
        assert np.allclose(weights[members].max(axis=1), 1, atol=1e-3)


def test_a_mesh_bound_to_another_armature_keeps_it_and_the_report_says_so(empty_scene, addon):
    """Rigging again with a new armature: the mesh's Armature modifier for its old rig stays (as Blender's Automatic
    Weights leaves it), and the warning says that the mesh now follows both."""
    old, meshes = bs.import_fbx(bs.character("Male_Casual"))
    new = old.copy()
    new.data = old.data.copy()
    bpy.context.collection.objects.link(new)
    entry, _ = addon.blender.pipeline.fit(bpy.context, new, meshes, addon.core.options.FitOptions(move_bones=False))
    assert sorted(m.object.name for m in meshes[0].modifiers if m.type == 'ARMATURE') == sorted([old.name, new.name])
    assert any(f"Armature modifier for '{old.name}'" in warning for warning in entry["warnings"]), entry["warnings"]


def test_selected_bones_are_refit_in_the_rig_as_it_stands(empty_scene):
    """Align First's Auto measures the rig by the bones Deform Bones would fit, whichever are selected: sized by the
    one selected bone (0.24 of the Chick's size) it placed the whole rig on the mesh's box, four times its size."""
    def fitted(align):
        bpy.ops.wm.read_homefile(use_empty=True)
        armature, meshes = bs.import_fbx(bs.character("Chick"))
        for bone in armature.data.bones:
            bone.select = bone.select_head = bone.select_tail = False
        armature.data.bones[0].select = True
        bs.select(meshes + [armature], armature)
        assert bpy.ops.object.cvt_fit_armature(bones='SELECTED', align=align) == {'FINISHED'}
        return bs.world_ends(armature)

    auto, off = fitted('AUTO'), fitted('OFF')
    assert max(np.abs(np.subtract(auto[name][k], off[name][k])).max() for name in off for k in (0, 1)) < 1e-9


def test_a_locked_group_rewritten_is_named(empty_scene, addon):
    armature, meshes = bs.import_fbx(bs.character("Chick"))
    locked = meshes[0].vertex_groups[0]
    locked.lock_weight = True
    name = locked.name
    options = addon.core.options.FitOptions(move_bones=False)
    entry, _ = addon.blender.pipeline.fit(bpy.context, armature, meshes, options)
    assert any("locked vertex groups rewritten" in warning and name in warning for warning in entry["warnings"])
    assert meshes[0].vertex_groups[name].lock_weight


def test_selected_bones_move_alone_and_every_deform_bone_is_weighted(empty_scene, addon):
    """Selected Bones on one bone of the Chick's leg. The other bones used to be left out and follow: the shin's
    cells were then the whole body, and it left the leg for the middle of the body (2.7 units, half the Chick's
    size), its parent stretched after it; and only its group was written, while the other groups kept their old
    weights (each vertex's weights added up to 1.2-2.0). Now the bones not selected stay where they are, but for the
    ends they share with it, and are weighted with it, as a weights-only fit where the bones end weights them."""
    armature, meshes = bs.import_fbx(bs.character("Chick"))
    chosen = "Bone.004"  # the right shin: Bone.003 (thigh) -> Bone.004 -> Bone.005 (foot) -> Bone.005_end
    for bone in armature.data.bones:
        bone.select = bone.select_head = bone.select_tail = bone.name == chosen
    start = bs.world_ends(armature)
    low, high = bs.bbox(bs.world_vertices(meshes)[0])
    bs.select(meshes + [armature], armature)
    entry, _ = addon.blender.pipeline.fit(bpy.context, armature, meshes,
                                          addon.core.options.FitOptions(bones="SELECTED", align="OFF"))
    assert entry["fitted_bones"] == [chosen] and len(entry["weighted_bones"]) == 10  # the three _end leaves follow
    ends = bs.world_ends(armature)
    moved = [np.linalg.norm(ends[chosen][k] - start[chosen][k]) for k in (0, 1)]
    assert 1e-4 < max(moved) < 0.05 * np.linalg.norm(high - low), moved  # it moved, within its leg
    shared = {tuple(np.round(point, 6)) for point in start[chosen]}
    for name, (head, tail) in start.items():
        for k, point in enumerate((head, tail)):
            if tuple(np.round(point, 6)) not in shared and name not in ("Bone.005_end",):
                assert np.abs(ends[name][k] - point).max() < 1e-5, name  # the others stay
    weights = bs.group_memberships(meshes[0])
    names = [group.name for group in meshes[0].vertex_groups]
    weighted = np.array([name in entry["weighted_bones"] for name in names])
    assert weighted.sum() == len(entry["weighted_bones"])
    bs.assert_blended(weights[:, weighted])  # every vertex's weights add up to 1

    addon.blender.pipeline.fit(bpy.context, armature, meshes,
                               addon.core.options.FitOptions(bones="SELECTED", move_bones=False))
    again = bs.group_memberships(meshes[0])
    assert [group.name for group in meshes[0].vertex_groups] == names
    assert np.abs(again - weights).max() <= 1e-3
