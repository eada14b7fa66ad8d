# SPDX-License-Identifier: GPL-3.0-or-later
"""A character in several objects (body, clothes, eyes ...) fits as one soup; each object gets its own groups."""

import bpy
import numpy as np
import pytest

import blender_scene as bs
from test_fit_characters import REFIT


def split_by_material(obj):
    """The mesh cut into one object per material: open pieces that only together enclose the body."""
    bs.select([obj], obj)
    bpy.ops.object.mode_set(mode='EDIT')
    bpy.ops.mesh.select_all(action='SELECT')
    bpy.ops.mesh.separate(type='MATERIAL')
    bpy.ops.object.mode_set(mode='OBJECT')
    return [o for o in bpy.context.selected_objects if o.type == 'MESH']


def test_separate_objects_fit_as_one_soup(empty_scene):
    armature, meshes, reference, weighted = bs.displaced_character(bs.character("Male_Casual"))
    before = bs.mean_joint_error(bs.world_ends(armature, weighted), reference)
    pieces = split_by_material(meshes[0])
    assert len(pieces) >= 3
    counts = {obj.name: len(obj.data.vertices) for obj in pieces}

    bs.select(pieces + [armature], armature)
    # Smooth Weights off: each vertex wholly in its own bone's group, which shows each piece's owners plainly
    assert bpy.ops.object.cvt_fit_armature(smooth_weights=False, **REFIT) == {'FINISHED'}

    assert bs.mean_joint_error(bs.world_ends(armature, weighted), reference) < before
    owners = set()
    for obj in pieces:
        weights = bs.group_memberships(obj)
        assert len(obj.data.vertices) == counts[obj.name]
        assert ((weights > 0).sum(axis=1) == 1).all(), obj.name
        assert set(weights[weights > 0]) == {1.0}, obj.name
        used = {obj.vertex_groups[i].name for i in np.flatnonzero((weights > 0).any(axis=0))}
        assert used <= set(weighted), obj.name
        owners.add(frozenset(used))
        assert [m.object for m in obj.modifiers if m.type == 'ARMATURE'] == [armature]
    assert len(owners) > 1  # different pieces hold different bones


def linked_pair(location, mirrored_location):
    """A cube at location and its linked duplicate (the same mesh data) at mirrored_location, scaled -1 along x as
    a mirrored copy is."""
    bpy.ops.mesh.primitive_cube_add(size=0.15, location=tuple(location))
    first = bpy.context.active_object
    second = first.copy()
    bpy.context.collection.objects.link(second)
    second.location, second.scale.x = tuple(mirrored_location), -1
    bpy.context.view_layer.update()
    return first, second


def test_linked_duplicates_that_need_other_groups_are_refused_and_the_scene_kept(empty_scene, addon):
    """A left and a right shoe from one mesh share its vertex groups: written one after the other, the left shoe was
    left wholly on Foot.R. Now refused, naming both and the way out, with nothing written."""
    armature, meshes = bs.import_fbx(bs.character("Male_Casual"))
    head, tail = bs.world_ends(armature)["Foot.L"]
    foot = (head + tail) / 2
    shoes = list(linked_pair(foot, foot * [-1, 1, 1]))
    before = bs.scene_state(armature, meshes + shoes)
    options = addon.core.options.FitOptions(move_bones=False)
    with pytest.raises(addon.core.errors.FitError, match="share the mesh data .* Make Single User"):
        addon.blender.pipeline.fit(bpy.context, armature, meshes + shoes, options)
    bs.assert_same_state(bs.scene_state(armature, meshes + shoes), before)

    shoes[1].data = shoes[1].data.copy()  # Make Single User: each shoe on its own foot
    addon.blender.pipeline.fit(bpy.context, armature, meshes + shoes, options)
    for shoe, foot_bone in zip(shoes, ("Foot.L", "Foot.R")):
        weights = bs.group_memberships(shoe)
        assert shoe.vertex_groups[int(weights.sum(axis=0).argmax())].name == foot_bone


def test_linked_duplicates_on_one_bone_are_weighted_once(empty_scene, addon):
    """Two instances of one mesh inside the head (eyes) both go wholly to Head: the shared groups fit both."""
    armature, meshes = bs.import_fbx(bs.character("Male_Casual"))
    head, tail = bs.world_ends(armature)["Head"]
    eye = head + 0.4 * (tail - head) + [0.05, 0, 0]
    eyes = list(linked_pair(eye, eye * [-1, 1, 1]))
    addon.blender.pipeline.fit(bpy.context, armature, meshes + eyes, addon.core.options.FitOptions(move_bones=False))
    weights = bs.group_memberships(eyes[0])
    assert eyes[0].vertex_groups[int(weights.sum(axis=0).argmax())].name == "Head"
    assert (weights.sum(axis=1) > 0.999).all()
