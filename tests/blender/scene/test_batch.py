# SPDX-License-Identifier: GPL-3.0-or-later
"""addon/batch.py in a separate headless Blender, on a saved .blend."""

import json
import os
import subprocess
from pathlib import Path

import bpy
import numpy as np
import pytest

import blender_scene as bs

SOURCE_BATCH = bs.REPO / "addon" / "batch.py"


def run_batch(script, blend, *arguments):
    environment = dict(os.environ, GRAPHCVT_BUILD_DIR=str(bs.build_dir()))
    return subprocess.run([bpy.app.binary_path, "--background", "--factory-startup", str(blend),
                           "--python", str(script), "--", *map(str, arguments)],
                          capture_output=True, text=True, env=environment, timeout=600)


def our_errors(completed):
    return [line for line in completed.stderr.splitlines() if line.startswith("batch.py: error:")]


@pytest.fixture(scope="module")
def chick_file(tmp_path_factory):
    """A saved .blend with Chick's rig displaced: @return (path, world bone ends as saved)"""
    bpy.ops.wm.read_homefile(use_empty=True)
    armature, _, _, _ = bs.displaced_character(bs.character("Chick"))
    ends = bs.world_ends(armature)
    path = tmp_path_factory.mktemp("batch") / "chick.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(path), check_existing=False)
    bpy.ops.wm.read_homefile(use_empty=True)
    return path, ends


def test_batch_fits_a_saved_file_and_writes_a_report(chick_file, tmp_path):
    blend, saved = chick_file
    output, report = tmp_path / "out" / "fitted.blend", tmp_path / "report.json"
    completed = run_batch(SOURCE_BATCH, blend, "--armature", "Armature", "--gamma", "0.03",
                          "--output", output, "--report", report)
    assert completed.returncode == 0, completed.stderr
    entry, = json.loads(report.read_text())["armatures"]
    assert entry["armature"] == "Armature" and entry["meshes"] == ["Icosphere"]
    assert entry["bones_fitted"] > 0 and entry["samples"] > 0 and entry["iterations"] > 0
    assert np.isfinite(entry["energy"]) and entry["seconds"] > 0

    bpy.ops.wm.open_mainfile(filepath=str(output))
    armature, mesh = bpy.data.objects["Armature"], bpy.data.objects["Icosphere"]
    fitted = bs.world_ends(armature, entry["fitted_bones"])
    assert max(np.linalg.norm(fitted[name][0] - saved[name][0]) for name in fitted) > 1e-3
    weights = bs.group_memberships(mesh)
    fitted_groups = np.array([group.name in entry["fitted_bones"] for group in mesh.vertex_groups])
    bs.assert_blended(weights[:, fitted_groups])
    bpy.ops.wm.read_homefile(use_empty=True)


def test_batch_weights_only_keeps_the_saved_bones(chick_file, tmp_path):
    blend, saved = chick_file
    output, report = tmp_path / "weighted.blend", tmp_path / "report.json"
    completed = run_batch(SOURCE_BATCH, blend, "--armature", "Armature", "--weights-only",
                          "--output", output, "--report", report)
    assert completed.returncode == 0, completed.stderr
    assert "Weighted 1 mesh to" in completed.stdout
    entry, = json.loads(report.read_text())["armatures"]
    assert entry["iterations"] == 0
    bpy.ops.wm.open_mainfile(filepath=str(output))
    armature, mesh = bpy.data.objects["Armature"], bpy.data.objects["Icosphere"]
    assert all(np.array_equal(saved[name][k], ends[k]) for name, ends in bs.world_ends(armature).items()
               for k in range(2))
    weights = bs.group_memberships(mesh)
    bs.assert_blended(weights[:, np.array([group.name in entry["fitted_bones"] for group in mesh.vertex_groups])])
    bpy.ops.wm.read_homefile(use_empty=True)


def test_batch_all_from_the_installed_addon(chick_file, tmp_path, addon):
    blend, _ = chick_file
    report = tmp_path / "report.json"
    completed = run_batch(Path(addon.__file__).parent / "batch.py", blend, "--all", "--report", report)
    assert completed.returncode == 0, completed.stderr
    assert [e["armature"] for e in json.loads(report.read_text())["armatures"]] == ["Armature"]


@pytest.mark.parametrize("arguments, held, auto", [([], True, True), (["--keep-pose", "off"], False, False),
                                                   (["--keep-pose", "OFF"], False, False),
                                                   (["--pose-weight", "2"], True, False)])
def test_batch_holds_the_pose_of_a_rig_its_meshes_are_weighted_to(chick_file, tmp_path, arguments, held, auto):
    """Keep Pose's Auto (core.weighted_rig): the Chick's mesh is weighted to its rig, so by default the pose is held
    and Align First taken; --keep-pose off lets its limbs turn; a --pose-weight alone asks for a held pose."""
    blend, _ = chick_file
    report = tmp_path / "report.json"
    completed = run_batch(SOURCE_BATCH, blend, "--armature", "Armature", *arguments, "--report", report)
    assert completed.returncode == 0, completed.stderr
    entry = json.loads(report.read_text())["armatures"][0]
    said = "the meshes are bound and weighted to 'Armature'"
    assert any(n.startswith(f"Keep Pose (Auto): {said}") for n in entry["notes"]) == auto
    assert any(n.startswith(f"Align First (Auto): {said}") for n in entry["notes"]) == held
    # the same notes on stdout and warnings on stderr, one line each, as the operator reports them
    notes = [line for line in completed.stdout.splitlines() if line.startswith("batch.py: Armature: note: ")]
    assert notes == [f"batch.py: Armature: note: {' '.join(n.split())}" for n in entry["notes"]]
    warnings = [line for line in completed.stderr.splitlines() if line.startswith("batch.py: Armature: warning: ")]
    assert warnings == [f"batch.py: Armature: warning: {' '.join(w.split())}" for w in entry["warnings"]]


@pytest.mark.parametrize("arguments, message", [
    ([], "one of the arguments --armature --all is required"),
    (["--armature", "Nope"], "no object 'Nope'"),
    (["--armature", "Icosphere"], "'Icosphere' is not an armature"),
    (["--armature", "Armature", "--mesh", "Armature"], "'Armature' is not a mesh"),
    (["--armature", "Armature", "--gamma", "-1"], "--gamma must be finite and >= 0, not -1.0"),
    (["--armature", "Armature", "--pose-weight", "-1"], "--pose-weight must be finite and >= 0, not -1.0"),
    (["--armature", "Armature", "--pose-weight", "inf"], "--pose-weight must be finite and >= 0, not inf"),
    (["--armature", "Armature", "--cell-reach", "nan"], "--cell-reach must be finite and >= 0, not nan"),
    (["--armature", "Armature", "--pose-weight", "2", "--keep-pose", "off"], "--pose-weight holds the centring fit's"),
    (["--armature", "Armature", "--pose-weight", "2", "--model", "paper"], "it goes with neither --keep-pose off"),
    (["--armature", "Armature", "--keep-pose", "maybe"], "argument --keep-pose: invalid choice: 'maybe'"),
    (["--armature", "Armature", "--bogus"], "unrecognized arguments: --bogus"),
    (["--armature", "Armature", "--weights-only", "--no-groups"], "--weights-only writes vertex groups only"),
    (["--armature", "Armature", "--align", "--no-align"], "argument --no-align: not allowed with argument --align"),
])
def test_a_bad_argument_exits_non_zero_with_one_line(chick_file, tmp_path, arguments, message):
    blend, _ = chick_file
    completed = run_batch(SOURCE_BATCH, blend, *arguments, "--output", tmp_path / "never.blend")
    assert completed.returncode == 2
    error, = our_errors(completed)
    assert message in error
    assert not (tmp_path / "never.blend").exists()


def test_a_failed_fit_exits_non_zero_and_saves_nothing(tmp_path):
    bpy.ops.wm.read_homefile(use_empty=True)
    bpy.ops.mesh.primitive_plane_add()
    plane = bpy.context.active_object
    bpy.ops.object.armature_add()
    plane.parent = bpy.context.active_object
    blend = tmp_path / "plane.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(blend), check_existing=False)
    bpy.ops.wm.read_homefile(use_empty=True)
    completed = run_batch(SOURCE_BATCH, blend, "--all", "--output", tmp_path / "never.blend")
    assert completed.returncode == 1
    error, = our_errors(completed)
    assert "armature 'Armature': cannot fit" in error and "volume" in error
    assert not (tmp_path / "never.blend").exists()


def test_an_output_that_is_a_directory_is_refused(chick_file, tmp_path):
    # Blender moved the directory aside (to DIR1) and saved the .blend under its name, and the run exited 0.
    blend, _ = chick_file
    directory = tmp_path / "out"
    directory.mkdir()
    (directory / "keep.txt").write_text("mine\n")
    completed = run_batch(SOURCE_BATCH, blend, "--armature", "Armature", "--output", directory)
    assert completed.returncode == 2
    error, = our_errors(completed)
    assert f"--output {directory} is a directory" in error
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"] and (directory / "keep.txt").read_text() == "mine\n"


@pytest.mark.parametrize("flag", ["--report", "--output"])
def test_a_path_that_cannot_be_written_is_refused_before_the_fit(chick_file, tmp_path, flag):
    """A file where the folder would be: found only once the fit had run, which on a big character is minutes."""
    blend, _ = chick_file
    blocked = tmp_path / "file"
    blocked.write_text("")
    paths = {"--output": tmp_path / "never.blend", "--report": tmp_path / "report.json"}
    paths[flag] = blocked / "sub" / "out"
    completed = run_batch(SOURCE_BATCH, blend, "--armature", "Armature", *(x for f, p in paths.items() for x in (f, p)))
    assert completed.returncode == 2
    assert our_errors(completed) == [f"batch.py: error: {flag} {paths[flag]}: '{blocked}' is not a directory"]
    assert "Fitted" not in completed.stdout
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]


def test_a_file_blender_cannot_save_is_named_in_one_line(chick_file, tmp_path):
    """A name too long for the file system gave "[Errno 36] File name too long: '...'", naming no flag; Blender's own
    save error ("Error: Cannot open file ...@ for writing") came after ours, which did not say which path failed."""
    blend, _ = chick_file
    output = tmp_path / ("x" * 300 + ".blend")
    completed = run_batch(SOURCE_BATCH, blend, "--armature", "Armature", "--output", output)
    assert completed.returncode == 2
    assert our_errors(completed) == [f"batch.py: error: --output {output}: File name too long"]
    unwritable = Path("/proc") / "fitted.blend"  # no file can be made there, not even by root
    completed = run_batch(SOURCE_BATCH, blend, "--armature", "Armature", "--output", unwritable)
    assert completed.returncode == 1
    error, = our_errors(completed)
    assert error.startswith(f"batch.py: error: --output {unwritable}: Blender could not save it (") and \
        "Cannot open file" in error, error
