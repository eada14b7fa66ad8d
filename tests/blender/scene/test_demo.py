# SPDX-License-Identifier: GPL-3.0-or-later
"""tools/demo.py, the README's main job after set-up and build, in a separate headless Blender: Rigify's metarig
fitted into the bundled human, the rig generated, the mesh weighted to it and bound."""

import json
import os
import subprocess

import bpy

import blender_scene as bs


def test_the_demo_fits_generates_weights_and_binds(tmp_path):
    out = tmp_path / "out"
    environment = dict(os.environ, GRAPHCVT_BUILD_DIR=str(bs.build_dir()))
    completed = subprocess.run([bpy.app.binary_path, "--background", "--factory-startup", "--python",
                                str(bs.REPO / "tools" / "demo.py"), "--", "--build-dir", str(bs.build_dir()),
                                "--out", str(out)], capture_output=True, text=True, env=environment, timeout=600)
    assert completed.returncode == 0, completed.stderr
    report = json.loads((out / "report.json").read_text())
    assert report["rig"] == "metarig" and report["generated_rig"] == "rig"
    assert len(report["fit"]["fitted_bones"]) == 27 and report["fit"]["iterations"] > 0
    assert any(w.startswith("not fitted, Rigify's heel pivots") for w in report["fit"]["notes"])
    assert report["weights"]["iterations"] == 0 and len(report["weights"]["fitted_bones"]) == 35
    assert (out / "fitted.png").stat().st_size > 0 and (out / "weights.png").stat().st_size > 0

    bpy.ops.wm.open_mainfile(filepath=str(out / "fitted.blend"))
    rig = bpy.data.objects["rig"]
    body, = [obj for obj in bpy.data.objects if obj.type == 'MESH' and obj.parent == rig]
    assert any(m.type == 'ARMATURE' and m.object == rig for m in body.modifiers)
    deform = {bone.name for bone in rig.data.bones if bone.use_deform}
    weights = bs.group_memberships(body)
    in_deform = [group.name in deform for group in body.vertex_groups]
    assert (weights[:, in_deform].sum(axis=1) > 0.99).all()  # every vertex wholly on the rig's deform bones
    bpy.ops.wm.read_homefile(use_empty=True)
