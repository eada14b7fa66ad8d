# SPDX-License-Identifier: GPL-3.0-or-later
"""The operator: fit the selected armature into the selected meshes.

From a script (execute) the fit runs in the calling thread. From the UI (invoke) it runs in a worker thread under
a modal handler, which writes the result when the fit is done (so that Blender's undo step holds the whole
operation, however quick the fit); a fit that takes longer than a second shows its progress and can be cancelled
with Esc. Nothing is written until the fit has finished, so a cancelled or failed fit leaves the scene as it
was."""

import time

import bpy

from ..core.options import FitOptions
from . import pipeline
from .modes import ModeGuard
from .properties import draw_options, fit_properties
from .scene_read import pick_armature, pick_meshes

# Events that only move the view: passed through while the fit runs, every other event is held back so that the
# scene cannot change under the fit.
_NAVIGATION = {'MIDDLEMOUSE', 'WHEELUPMOUSE', 'WHEELDOWNMOUSE', 'TRACKPADPAN', 'TRACKPADZOOM', 'MOUSEROTATE',
               'MOUSEMOVE', 'INBETWEEN_MOUSEMOVE', 'NDOF_MOTION'}
_SHOW_PROGRESS_AFTER = 1.0  # seconds


class OBJECT_OT_cvt_fit_armature(bpy.types.Operator):
    """Move the bones of the selected armature to fit inside the selected meshes (centroidal Voronoi \
tessellation of the bones), and give each mesh vertex to the bone that fits it"""
    bl_idname = "object.cvt_fit_armature"
    bl_label = "Fit Armature (CVT)"
    bl_options = {'REGISTER', 'UNDO'}
    __annotations__ = fit_properties()

    @classmethod
    def poll(cls, context):
        # Deliberately loose: execute names what is missing, where a failing poll could not say why.
        return context.view_layer is not None

    def draw(self, context):
        draw_options(self.layout, self)

    def execute(self, context):
        try:
            entry, line = pipeline.fit(context, pick_armature(context), pick_meshes(context),
                                       FitOptions.from_object(self))
        except Exception as error:
            self.report({'ERROR'}, pipeline.describe_error(error))
            return {'CANCELLED'}
        return self._succeeded(entry, line)

    def invoke(self, context, event):
        if bpy.app.background:
            return self.execute(context)
        self._guard = ModeGuard(context)
        try:
            self._prepared = pipeline.prepare(context, pick_armature(context), pick_meshes(context),
                                              FitOptions.from_object(self))
        except Exception as error:
            return self._fail(context, error)
        self._job = self._prepared.job()
        self._job.start()
        self._started = time.monotonic()
        self._showing = False
        wm = context.window_manager
        self._timer = wm.event_timer_add(0.05, window=context.window)
        wm.modal_handler_add(self)
        return {'RUNNING_MODAL'}

    def modal(self, context, event):
        if event.type == 'ESC' and event.value == 'PRESS':
            self._job.cancel()
        if event.type == 'TIMER':
            if self._job.done:
                self._end_modal(context)
                return self._finish(context)
            if time.monotonic() - self._started > _SHOW_PROGRESS_AFTER:
                self._show_progress(context)
        if event.type in _NAVIGATION:
            return {'PASS_THROUGH'}
        return {'RUNNING_MODAL'}

    def cancel(self, context):
        # Blender ends the modal (a file is loaded, the window closes): stop the worker and write nothing.
        self._job.cancel()
        self._job.wait()
        self._end_modal(context)
        self._guard.restore(context)

    def _show_progress(self, context):
        if not self._showing:
            context.window_manager.progress_begin(0, 100)
            self._showing = True
        job = self._job
        context.window_manager.progress_update(int(99 * job.fraction))
        state = "cancelling" if job.cancelled else "Esc to cancel"
        context.workspace.status_text_set(
            f"CVT fit: round {job.round + 1}, iteration {job.iteration}, energy {job.energy:.5g} ({state})")

    def _end_modal(self, context):
        wm = context.window_manager
        wm.event_timer_remove(self._timer)
        if self._showing:
            wm.progress_end()
            context.workspace.status_text_set(None)

    def _finish(self, context):
        job = self._job
        if job.cancelled and job.error is None:
            self._guard.restore(context)
            self.report({'WARNING'}, "CVT fit cancelled: nothing was changed")
            return {'CANCELLED'}
        try:
            entry, line = pipeline.finish(context, self._prepared, job)
        except Exception as error:
            return self._fail(context, error)
        self._guard.restore(context)
        return self._succeeded(entry, line)

    def _succeeded(self, entry, line):
        # What the add-on chose or did is information; what the user should look at is a warning: a metarig's
        # every fit had shown its by-design notes (no groups, not bound, heel pivots) as warnings.
        for note in entry["notes"]:
            self.report({'INFO'}, note)
        for warning in entry["warnings"]:
            self.report({'WARNING'}, warning)
        self.report({'INFO'}, line)
        return {'FINISHED'}

    def _fail(self, context, error):
        self._guard.restore(context)
        self.report({'ERROR'}, pipeline.describe_error(error))
        return {'CANCELLED'}
