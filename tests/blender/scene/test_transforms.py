# SPDX-License-Identifier: GPL-3.0-or-later
"""The fit works in world space. Object transforms that leave every vertex and bone where it is in the world (the
data moved one way, the object the other) change neither the fitted bones nor the groups; a character mirrored by
its objects' negative scale fits as its mirror image."""

import bpy
import numpy as np
from mathutils import Matrix

import blender_scene as bs
from test_fit_characters import REFIT


def fitted(addon, move_objects):
    """World-space bone ends, each mesh's weights, the meshes' diagonal and the fit's warnings, the fit run (as the
    operator runs it) after move_objects(armature, meshes)."""
    armature, meshes, reference, weighted = bs.displaced_character(bs.character("Male_Casual"))
    # The file's animation keys the armature's transform and pose, and would put them back at the next evaluation;
    # and its pose moves the meshes by offsets in bone space, which a change of the armature's scale would rescale.
    armature.animation_data_clear()
    for bone in armature.pose.bones:
        bone.matrix_basis = Matrix()
    move_objects(armature, meshes)
    bs.select(meshes + [armature], armature)
    entry, _ = addon.blender.pipeline.fit(bpy.context, armature, meshes, addon.core.options.FitOptions(**REFIT))
    ends = bs.world_ends(armature, weighted)
    weights = [(bs.group_memberships(obj), [group.name for group in obj.vertex_groups]) for obj in meshes]
    diagonal = np.linalg.norm(np.subtract(*bs.bbox(bs.world_vertices(meshes)[0])))
    for obj in meshes + [armature]:
        bpy.data.objects.remove(obj)
    return ends, weights, diagonal, entry["warnings"]


def keep_in_world(obj, change, world):
    """Give obj the object transform world @ change with its data moved by change's inverse: every vertex (or bone)
    stays where it was in the world (world: its matrix_world before its parent moved)."""
    obj.data.transform(change.inverted())
    obj.matrix_world = world @ change


def as_it_is(armature, meshes):
    pass


def turned_and_scaled(armature, meshes):
    worlds = [obj.matrix_world.copy() for obj in meshes]  # the meshes are the armature's children
    keep_in_world(armature, Matrix.Translation((0.3, -0.2, 0.1)) @ Matrix.Rotation(-0.4, 4, 'X') @ Matrix.Scale(2.5, 4),
                  armature.matrix_world.copy())
    for obj, world in zip(meshes, worlds):
        keep_in_world(obj, Matrix.Rotation(0.7, 4, 'Z') @ Matrix.Scale(1.5, 4), world)


MIRROR = Matrix.Diagonal((-1.0, 1.0, 1.0, 1.0))


def mirrored(armature, meshes):
    """The armature's scale x negated (its child meshes follow): the world is the character's mirror image, and
    each mesh's triangles, as Blender stores them, face inward there."""
    armature.matrix_world = MIRROR @ armature.matrix_world


def same_weights(weights, others, tolerance):
    assert len(others) == len(weights)
    for (matrix, groups), (other, other_groups) in zip(weights, others):
        assert sorted(other_groups) == sorted(groups)
        difference = np.abs(other[:, [other_groups.index(group) for group in groups]] - matrix)
        assert difference.max() < tolerance, np.sort(difference.max(axis=1))[-5:]


def test_object_transforms_that_keep_the_world_change_nothing(empty_scene, addon):
    ends, weights, diagonal, _ = fitted(addon, as_it_is)
    moved_ends, moved_weights, moved_diagonal, _ = fitted(addon, turned_and_scaled)
    assert abs(moved_diagonal - diagonal) < 1e-6 * diagonal
    assert max(np.abs(moved_ends[name][k] - ends[name][k]).max() for name in ends for k in (0, 1)) < 1e-5 * diagonal
    # Weights are written to 1/1000. Vertices copied a rounding apart are one vertex whichever way the transform's
    # rounding goes (position_ids.h): this character's right sole has eight such pairs, and before, the transform
    # moved weights there by up to 0.11.
    same_weights(weights, moved_weights, 2e-3)


def test_a_mirrored_character_fits_as_its_mirror_image(empty_scene, addon):
    ends, weights, diagonal, _ = fitted(addon, as_it_is)
    mirrored_ends, mirrored_weights, _, warnings = fitted(addon, mirrored)
    # Read as Blender stores them, the mirrored meshes would face inward: the fit turns their triangles first, so
    # that the engine neither has to nor says so.
    assert not any("inward" in warning for warning in warnings), warnings
    flip = np.diag([-1.0, 1.0, 1.0])
    error = max(np.abs(flip @ mirrored_ends[name][k] - ends[name][k]).max() for name in ends for k in (0, 1))
    assert error < 1e-6 * diagonal, error / diagonal
    same_weights(weights, mirrored_weights, 2e-3)


def with_a_loose_vertex(armature, meshes):
    """A vertex in no face, a thousand times the character's size off, added to its first mesh (Blender meshes keep
    such vertices)."""
    mesh = meshes[0].data
    mesh.vertices.add(1)
    mesh.vertices[-1].co = (1e4, 1e4, 1e4)
    mesh.update()


def test_a_loose_vertex_far_off_changes_nothing(empty_scene, addon):
    # Before, the meshes' size came from every vertex: Auto placed the armature on a box a thousand times too big,
    # and the engine welded vertices a thousandth of the character apart.
    ends, weights, diagonal, _ = fitted(addon, as_it_is)
    loose_ends, loose_weights, _, _ = fitted(addon, with_a_loose_vertex)
    assert max(np.abs(loose_ends[name][k] - ends[name][k]).max() for name in ends for k in (0, 1)) < 1e-9 * diagonal
    (matrix, groups), others = loose_weights[0], loose_weights[1:]
    same_weights(weights, [(matrix[:-1], groups)] + others, 1e-9)
    assert abs(matrix[-1].sum() - 1) < 2e-3  # the loose vertex wholly in its nearest bones, as Automatic Weights does


def test_objects_parented_to_a_bone_stay_where_they_are(empty_scene, addon):
    """A prop parented to a bone followed the bone's new rest pose, away from the character's hand; so did a mesh
    fitted while parented to one of its bones."""
    armature, meshes, _, _ = bs.displaced_character(bs.character("Male_Casual"))
    armature.animation_data_clear()
    for bone in armature.pose.bones:
        bone.matrix_basis = Matrix()
    bpy.ops.mesh.primitive_cube_add(size=0.1, location=(0.5, 0.1, 1.2))
    prop = bpy.context.active_object
    hand = next(bone.name for bone in armature.data.bones if "Hand" in bone.name)
    world = prop.matrix_world.copy()
    prop.parent, prop.parent_type, prop.parent_bone = armature, 'BONE', hand
    prop.matrix_world = world
    bpy.context.view_layer.update()
    before, basis = prop.matrix_world.copy(), prop.matrix_basis.copy()
    ends_before = bs.world_ends(armature)
    bs.select(meshes + [armature], armature)
    addon.blender.pipeline.fit(bpy.context, armature, meshes, addon.core.options.FitOptions(**REFIT))
    bpy.context.view_layer.update()
    ends_after = bs.world_ends(armature)
    moved = max(np.abs(np.subtract(ends_after[name][0], ends_before[name][0])).max() for name in ends_before)
    assert moved > 0.01  # the bones did move
    assert np.abs(np.array(prop.matrix_world) - np.array(before)).max() < 1e-5
    assert prop.parent_bone == hand and prop.matrix_basis == basis  # its parent inverse took the change


def test_a_mesh_parented_to_an_empty_is_bound_where_it_is_and_the_report_says_so(empty_scene, addon):
    """Bind parents the meshes to the armature: one held by an empty (an imported hierarchy's) loses that parent,
    which the report names; the mesh stays where it is in the world."""
    def under_an_empty(armature, meshes):
        holder = bpy.data.objects.new("Holder", None)
        bpy.context.scene.collection.objects.link(holder)
        holder.location = (0.5, 0, 0)
        bpy.context.view_layer.update()
        world = meshes[0].matrix_world.copy()
        meshes[0].parent = holder
        meshes[0].matrix_world = world
        bpy.context.view_layer.update()

    _, _, _, warnings = fitted(addon, under_an_empty)
    assert any(w.startswith("mesh '") and "was parented to 'Holder': Bind parented it to '" in w for w in warnings)
    _, _, _, warnings = fitted(addon, lambda armature, meshes: None)
    assert not any("Bind parented it" in w for w in warnings)
