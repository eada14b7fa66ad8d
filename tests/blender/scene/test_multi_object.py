# SPDX-License-Identifier: GPL-3.0-or-later
"""A character in several objects (body, clothes, eyes ...) fits as one soup; each object gets its own groups."""

import bpy
import numpy as np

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
