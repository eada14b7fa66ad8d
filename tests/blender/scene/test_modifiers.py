# SPDX-License-Identifier: GPL-3.0-or-later
"""A character modelled as one half with a Mirror modifier: the fit reads the whole body (the modifier's result),
weights the half's own vertices, and binds with the Armature modifier after the Mirror, so that the mirrored half
takes the other side's groups and follows the other side's bones."""

import bmesh
import bpy
import numpy as np
from mathutils import Matrix

import blender_scene as bs


def weights_by_name(obj):
    matrix = bs.group_memberships(obj)
    return {group.name: matrix[:, group.index] for group in obj.vertex_groups}


def half_with_mirror(body):
    """A copy of body with the vertices at x < 0 (world) deleted, its groups and Armature modifier gone, and a
    Mirror modifier (x, clipping at the middle) in their place."""
    half = body.copy()
    half.data = body.data.copy()
    bpy.context.collection.objects.link(half)
    mesh = bmesh.new()
    mesh.from_mesh(half.data)
    bmesh.ops.delete(mesh, geom=[v for v in mesh.verts if (half.matrix_world @ v.co).x < -1e-4], context='VERTS')
    mesh.to_mesh(half.data)
    mesh.free()
    half.vertex_groups.clear()
    for modifier in [m for m in half.modifiers if m.type == 'ARMATURE']:
        half.modifiers.remove(modifier)
    half.modifiers.new("Mirror", 'MIRROR').use_clip = True
    return half


def weighted_human(addon):
    """The bundled human at rest (its file's animation cleared), weighted to its own rig with Move Bones off:
    @return (armature, body, those options)"""
    armature, (body,) = bs.import_fbx(bs.character("Male_Casual"))
    armature.animation_data_clear()
    for bone in armature.pose.bones:
        bone.matrix_basis = Matrix()
    options = addon.core.options.FitOptions(move_bones=False)
    addon.blender.pipeline.fit(bpy.context, armature, [body], options)
    return armature, body, options


def test_a_half_with_a_mirror_modifier_weights_as_the_whole_and_its_mirror_follows_the_other_side(empty_scene, addon):
    armature, body, options = weighted_human(addon)
    whole = weights_by_name(body)
    whole_positions = np.array([tuple(body.matrix_world @ v.co) for v in body.data.vertices])

    half = half_with_mirror(body)
    body.hide_set(True)
    entry, _ = addon.blender.pipeline.fit(bpy.context, armature, [half], options)
    assert [m.type for m in half.modifiers] == ['MIRROR', 'ARMATURE']
    halves = weights_by_name(half)
    positions = np.array([tuple(half.matrix_world @ v.co) for v in half.data.vertices])
    distances = np.linalg.norm(positions[:, None, :] - whole_positions[None, :, :], axis=2)
    nearest = distances.argmin(axis=1)
    assert distances.min(axis=1).max() < 1e-6  # each vertex of the half is the body's vertex there
    for name, weights in halves.items():  # the half's vertices weighted as the whole body's are (the whole,
        # weighted to its own rig, gives its root, in no group of the FBX, none; the half, in no group, gives it one)
        theirs = whole[name][nearest] if name in whole else np.zeros(len(nearest))
        assert np.abs(weights - theirs).max() < 0.1, name
    off_the_middle = positions[:, 0] > 0.02 * np.linalg.norm(np.subtract(*bs.bbox(whole_positions)))
    assert not any(weights[off_the_middle].any() for name, weights in halves.items() if name.endswith(".R"))

    # The mirrored half takes the .R groups: turning UpperArm.R moves vertices at x < 0 and none at x > 0.
    def evaluated_positions():
        return bs.world_vertices([half])[0]
    rest = evaluated_positions()
    bone = armature.pose.bones["UpperArm.R"]
    bone.rotation_mode = 'XYZ'
    bone.rotation_euler = (0, 0, np.radians(60))
    bpy.context.view_layer.update()
    moved = np.linalg.norm(evaluated_positions() - rest, axis=1) > 1e-4
    assert moved.any() and (rest[moved, 0] < 0).all()


def test_a_mesh_under_a_subdivision_modifier_keeps_smooth_weights(empty_scene, addon):
    # The mesh's own vertices are no vertices of the subdivided surface: the add-on appends them to the soup in no
    # triangle, and alone each took its nearest bone wholly (1% of its vertices in more than one group,
    # against 66% without the modifier). They take the weights of the nearest surface vertex now.
    armature, body, options = weighted_human(addon)
    plain = bs.group_memberships(body)
    body.modifiers.new("Subdivision", 'SUBSURF').levels = 1
    addon.blender.pipeline.fit(bpy.context, armature, [body], options)
    subdivided = bs.group_memberships(body)
    blended, blended_plain = ((subdivided > 0).sum(axis=1) > 1).mean(), ((plain > 0).sum(axis=1) > 1).mean()
    assert blended > 0.5 * blended_plain, (blended, blended_plain)
    np.testing.assert_allclose(subdivided.sum(axis=1), 1, atol=5e-3)
