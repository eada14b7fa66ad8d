# SPDX-License-Identifier: GPL-3.0-or-later
"""Objects linked from a library, or library overrides: refused only for what the fit would write into them."""

import bpy
import numpy as np
import pytest

import blender_scene as bs


@pytest.fixture
def library(empty_scene, tmp_path):
    """The Chick saved as a library, its pose cleared; the scene emptied. @return (path, armature name, mesh name)"""
    armature, meshes = bs.import_fbx(bs.character("Chick"))
    for bone in armature.pose.bones:
        bone.matrix_basis.identity()
    names = armature.name, meshes[0].name
    path = tmp_path / "chick_library.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(path), copy=True)
    bpy.ops.wm.read_homefile(use_empty=True)
    return path, *names


def bring(path, name, link):
    """The object `name` of the library, linked (read-only) or appended (local), in the scene."""
    with bpy.data.libraries.load(str(path), link=link) as (source, target):
        target.objects = [name]
    obj = target.objects[0]
    bpy.context.scene.collection.objects.link(obj)
    return obj


def test_a_linked_armature_is_weighted_to_but_not_moved(library, addon):
    path, armature_name, mesh_name = library
    armature, mesh = bring(path, armature_name, link=True), bring(path, mesh_name, link=False)
    bones = bs.world_ends(armature)
    bs.select([mesh, armature], armature)
    with pytest.raises(addon.core.errors.FitError, match=f"armature '{armature_name}' is linked from a library"):
        addon.blender.pipeline.fit(bpy.context, armature, [mesh], addon.core.options.FitOptions())
    for group in list(mesh.vertex_groups):
        mesh.vertex_groups.remove(group)
    addon.blender.pipeline.fit(bpy.context, armature, [mesh], addon.core.options.FitOptions(move_bones=False))
    assert all(np.array_equal(bones[name][k], ends[k]) for name, ends in bs.world_ends(armature).items()
               for k in (0, 1))
    assert len(mesh.vertex_groups) > 5 and mesh.parent == armature  # weighted and bound
    bs.assert_blended(bs.group_memberships(mesh))
    armature.pose.bones[0].location = (0, 0, 1)  # a pose (not the library's): the fit cannot read the rest pose then
    with pytest.raises(addon.core.errors.FitError, match="linked from a library and posed"):
        addon.blender.pipeline.fit(bpy.context, armature, [mesh], addon.core.options.FitOptions(move_bones=False))


def test_a_linked_mesh_takes_the_bones_but_no_groups(library, addon):
    path, armature_name, mesh_name = library
    armature, mesh = bring(path, armature_name, link=False), bring(path, mesh_name, link=True)
    bs.select([mesh, armature], armature)
    with pytest.raises(addon.core.errors.FitError, match=f"mesh '{mesh_name}' is linked .* Vertex Groups off"):
        addon.blender.pipeline.fit(bpy.context, armature, [mesh], addon.core.options.FitOptions())
    with pytest.raises(addon.core.errors.FitError, match=f"mesh '{mesh_name}' is linked .* Bind off"):
        addon.blender.pipeline.fit(bpy.context, armature, [mesh], addon.core.options.FitOptions(write_groups=False))
    before = bs.world_ends(armature)
    entry, _ = addon.blender.pipeline.fit(bpy.context, armature, [mesh],
                                          addon.core.options.FitOptions(write_groups=False, bind=False))
    assert entry["iterations"] > 0
    assert max(np.abs(bs.world_ends(armature)[name][k] - before[name][k]).max() for name in before for k in (0, 1)) > 0


def test_a_library_override_armature_is_weighted_to_but_not_moved(library, addon):
    path, armature_name, mesh_name = library
    armature, mesh = bring(path, armature_name, link=True), bring(path, mesh_name, link=False)
    armature = armature.override_create(remap_local_usages=True)
    assert armature.override_library is not None and armature.library is None
    bs.select([mesh, armature], armature)
    with pytest.raises(addon.core.errors.FitError, match=f"armature '{armature.name}' is a library override"):
        addon.blender.pipeline.fit(bpy.context, armature, [mesh], addon.core.options.FitOptions())
    addon.blender.pipeline.fit(bpy.context, armature, [mesh], addon.core.options.FitOptions(move_bones=False))
    bs.assert_blended(bs.group_memberships(mesh))


def test_a_library_override_mesh_is_named_so(library, addon):
    path, armature_name, mesh_name = library
    armature, mesh = bring(path, armature_name, link=False), bring(path, mesh_name, link=True)
    mesh = mesh.override_create(remap_local_usages=True)
    bs.select([mesh, armature], armature)
    with pytest.raises(addon.core.errors.FitError, match="is a library override whose mesh data is linked"):
        addon.blender.pipeline.fit(bpy.context, armature, [mesh], addon.core.options.FitOptions(move_bones=False))
