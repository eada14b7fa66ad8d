# SPDX-License-Identifier: GPL-3.0-or-later
"""The sidebar panel (tab "CVT Fit"), the Object menu entry, and one in Object > Parent beside Blender's "With
Automatic Weights": the weights alone (Move Bones off), which hold on meshes of many pieces."""

import bpy

from ..core.errors import FitError
from ..core.options import FitOptions
from .operator import OBJECT_OT_cvt_fit_armature
from .properties import draw_options
from .scene_read import pick_armature, rigify_types


class VIEW3D_PT_cvt_fit(bpy.types.Panel):
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "CVT Fit"
    bl_label = "CVT Armature Fit"

    def draw(self, context):
        layout = self.layout
        settings = context.scene.cvt_fit
        draw_options(layout.column(), settings)
        meshes = [obj for obj in context.selected_objects if obj.type == 'MESH']
        try:
            armature = pick_armature(context)
        except FitError:
            armature = None
        layout.label(text=f"{armature.name if armature else 'no armature'}, {len(meshes)} "
                          f"mesh{'es' if len(meshes) != 1 else ''}", icon='ARMATURE_DATA')
        if armature is not None and rigify_types(armature):
            layout.label(text="Rigify metarig: its bones only; then weight the generated rig", icon='INFO')
        elif armature is not None and armature.data.get("rig_id") is not None:
            layout.label(text="Rigify's generated rig: weight it with Move Bones off", icon='INFO')
        operator = layout.operator(OBJECT_OT_cvt_fit_armature.bl_idname, icon='BONE_DATA')
        for name in FitOptions.names():
            setattr(operator, name, getattr(settings, name))


def draw_menu_entry(self, context):
    self.layout.separator()
    self.layout.operator(OBJECT_OT_cvt_fit_armature.bl_idname, icon='BONE_DATA')


def draw_parent_entry(self, context):
    self.layout.separator()
    operator = self.layout.operator(OBJECT_OT_cvt_fit_armature.bl_idname, text="Armature Deform With CVT Weights",
                                    icon='BONE_DATA')
    operator.move_bones = False
