# SPDX-License-Identifier: GPL-3.0-or-later
"""CVT Armature Fit: fits a template armature into a character mesh by minimising the regularised Lloyd energy of
a centroidal Voronoi tessellation of its bones (native engine graphcvt), writes the fitted rest pose, vertex
groups from the segmentation, and binds the mesh.

Layers: core/ is plain Python (no bpy), blender/ is the Blender glue, engine.py finds the native module, batch.py
is the headless command. A legacy add-on for Blender 3.4+ (bl_info) and a 4.2+ extension (blender_manifest.toml,
staged beside this file by tools/build_addon.py)."""

bl_info = {
    "name": "CVT Armature Fit",
    "author": "CVT Armature Fit authors",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > CVT Fit, View3D > Object > Fit Armature (CVT)",
    "description": "Fit an armature into the selected meshes with a centroidal Voronoi tessellation of its bones, "
                   "and write vertex groups from the segmentation",
    "category": "Rigging",
}


def register():
    from . import blender  # bpy only from here on: core/ stays importable without Blender
    blender.register()


def unregister():
    from . import blender
    blender.unregister()
