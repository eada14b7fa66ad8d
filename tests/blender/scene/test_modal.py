# SPDX-License-Identifier: GPL-3.0-or-later
"""The interactive path (invoke, modal progress, Esc, one Ctrl+Z) needs a window: modal_session.py runs in a
Blender on a virtual display (xvfb-run, Debian package xvfb); skipped where there is none."""

import json
import shutil
import subprocess
from pathlib import Path

import bpy
import pytest

SESSION = Path(__file__).resolve().parent / "modal_session.py"


@pytest.mark.skipif(shutil.which("xvfb-run") is None, reason="needs xvfb-run (apt-get install xvfb)")
def test_modal_fit_cancels_with_esc_finishes_and_undoes_in_one_step(package_files, tmp_path):
    out = tmp_path / "modal.json"
    completed = subprocess.run(
        ["xvfb-run", "-a", "-s", "-screen 0 1280x800x24", bpy.app.binary_path, "--factory-startup",
         "--enable-event-simulate", "--python", str(SESSION), "--", str(package_files["package"]), str(out)],
        capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert out.exists(), completed.stdout[-2000:] + completed.stderr[-2000:]
    results = json.loads(out.read_text())
    assert "error" not in results, results["error"]
    assert results["slow_invoke"] == ["RUNNING_MODAL"]  # in a worker thread, under a modal handler
    assert results["invoke"] == ["RUNNING_MODAL"]       # a quick fit too
    assert results["fitting_in_worker"]
    assert results["cancel_unchanged"]                   # Esc: nothing written
    assert results["registered_after_cancel"] == []
    assert results["fit_changed_scene"]
    assert results["registered_after_fit"] == ["OBJECT_OT_cvt_fit_armature"]
    assert results["undo_restored"]                      # one Ctrl+Z
