# SPDX-License-Identifier: GPL-3.0-or-later
"""The Blender side: reading the scene, writing it back, the operator and its panel. Thin over core/."""

import bpy

from .operator import OBJECT_OT_cvt_fit_armature
from .properties import CVTFitSettings
from .ui import VIEW3D_PT_cvt_fit, draw_menu_entry, draw_parent_entry

classes = (
    CVTFitSettings,
    OBJECT_OT_cvt_fit_armature,
    VIEW3D_PT_cvt_fit,
)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Scene.cvt_fit = bpy.props.PointerProperty(type=CVTFitSettings)
    bpy.types.VIEW3D_MT_object.append(draw_menu_entry)
    bpy.types.VIEW3D_MT_object_parent.append(draw_parent_entry)


def unregister():
    bpy.types.VIEW3D_MT_object_parent.remove(draw_parent_entry)
    bpy.types.VIEW3D_MT_object.remove(draw_menu_entry)
    del bpy.types.Scene.cvt_fit
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
