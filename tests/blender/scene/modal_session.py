# SPDX-License-Identifier: GPL-3.0-or-later
"""The operator as the UI runs it (invoke, modal progress, Esc, Ctrl+Z), in a Blender with a window:

    xvfb-run -a blender --factory-startup --enable-event-simulate --python modal_session.py -- PACKAGE_DIR OUT.json

Driven by a timer, since the event loop only starts after this script; test_modal.py runs it and reads OUT.json."""

import json
import sys
import threading
import time
import traceback
from pathlib import Path

import bpy

sys.path.insert(0, str(Path(__file__).resolve().parent))
import blender_scene as bs  # noqa: E402

PACKAGE_DIR, OUT = map(Path, sys.argv[sys.argv.index("--") + 1:])
sys.path.insert(0, str(PACKAGE_DIR.parent))
import cvt_armature_fit  # noqa: E402

cvt_armature_fit.register()
results = {}


def view3d_override():
    window = bpy.context.window_manager.windows[0]
    area = next(a for a in window.screen.areas if a.type == 'VIEW_3D')
    region = next(r for r in area.regions if r.type == 'WINDOW')
    return window, dict(window=window, area=area, region=region)


def fitting():
    return any(thread.name == "cvt-armature-fit" for thread in threading.enumerate())


def steps():
    """A generator: each yield is the seconds to wait before the next step."""
    yield 0.5
    armature, meshes, _, _ = bs.displaced_character(bs.character("Male_Casual"))
    bs.select(meshes + [armature], armature)
    before = bs.scene_state(armature, meshes)
    window, override = view3d_override()
    with bpy.context.temp_override(**override):
        bpy.ops.ed.undo_push(message="set-up")  # what the UI does after each of the user's steps

    with bpy.context.temp_override(**override):
        # The paper's energy at this sampling takes longer than a second: time to press Esc.
        results["slow_invoke"] = sorted(bpy.ops.object.cvt_fit_armature('INVOKE_DEFAULT', sampling=0.003,
                                                                          bones='SELECTED', model='PAPER'))
    yield 0.5
    results["fitting_in_worker"] = fitting()
    window.event_simulate(type='ESC', value='PRESS')
    window.event_simulate(type='ESC', value='RELEASE')
    start = time.monotonic()
    while fitting() and time.monotonic() - start < 60:
        yield 0.2
    yield 0.5
    results["cancel_unchanged"] = bs.scene_state(armature, meshes) == before
    results["registered_after_cancel"] = [op.bl_idname for op in bpy.context.window_manager.operators]

    with bpy.context.temp_override(**override):
        # The default fit, well under a second: it too finishes in the modal handler, inside one undo step.
        results["invoke"] = sorted(bpy.ops.object.cvt_fit_armature('INVOKE_DEFAULT', sampling=0.01,
                                                                     bones='SELECTED'))
    start = time.monotonic()
    while fitting() and time.monotonic() - start < 120:
        yield 0.2
    yield 0.5
    results["fit_changed_scene"] = bs.scene_state(armature, meshes) != before
    results["registered_after_fit"] = [op.bl_idname for op in bpy.context.window_manager.operators]
    names = armature.name, [obj.name for obj in meshes]
    with bpy.context.temp_override(**override):
        bpy.ops.ed.undo()
    yield 0.5
    armature = bpy.data.objects[names[0]]
    meshes = [bpy.data.objects[name] for name in names[1]]
    results["undo_restored"] = bs.scene_state(armature, meshes) == before


def drive(sequence=steps()):
    try:
        return next(sequence)
    except StopIteration:
        pass
    except Exception:
        results["error"] = traceback.format_exc()
    OUT.write_text(json.dumps(results, indent=2))
    bpy.ops.wm.quit_blender()
    return None


bpy.app.timers.register(drive, first_interval=0.5)
