# SPDX-License-Identifier: GPL-3.0-or-later
"""Headless fitting, with the add-on's own pipeline:

    blender --background FILE.blend --python batch.py -- --armature NAME [--mesh NAME ...] [--weights-only]
            [--model M] [--gamma G] [--segmentation automatic|heat|cells] [--output OUT.blend] [--report REPORT.json]
    blender --background FILE.blend --python batch.py -- --all [...]

Without --mesh an armature is fitted to the meshes it already deforms (Armature modifier) or parents; --all does
that for every armature of the scene. Exit code 0 on success; otherwise 1 (fit) or 2 (arguments) with a one-line
error on stderr, and nothing saved. Run it from the installed add-on, or from a source checkout after a build
(addon/batch.py then finds the module in $GRAPHCVT_BUILD_DIR/python, default build/python)."""

import argparse
import importlib.util
import json
import math
import os
import sys
from dataclasses import asdict
from importlib import import_module
from pathlib import Path

PACKAGE = "cvt_armature_fit"


class ArgumentError(Exception):
    pass


class Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse would print the usage too: keep the error to one line
        raise ArgumentError(message)


def parse_arguments(argv, defaults):
    """@param defaults the add-on's core.options.FitOptions(), whose defaults the flags take"""
    parser = Parser(prog="batch.py", description="Fit armatures into meshes with CVT Armature Fit.")
    which = parser.add_mutually_exclusive_group(required=True)
    which.add_argument("--armature", help="name of the armature object to fit")
    which.add_argument("--all", action="store_true", help="fit every armature to the meshes it deforms or parents")
    parser.add_argument("--mesh", action="append", default=[], metavar="NAME",
                        help="a mesh object to fit into (repeat for several); default: the armature's meshes")
    parser.add_argument("--weights-only", action="store_true",
                        help="keep the bones where they are and only weight the meshes to them (in place of "
                             "Automatic Weights; e.g. the rig Rigify generated from a fitted metarig)")
    parser.add_argument("--model", choices=("centring", "paper"), type=str.lower, default="centring",
                        help="centring: centre the bones keeping the rig's shape (default); paper: the CVT energy")
    parser.add_argument("--keep-pose", choices=("auto", "on", "off"), type=str.lower,
                        help="centring: hold the rig's pose as a whole (on), or let its limbs turn (off); auto (the "
                             "default, or on with --pose-weight) holds a rig the meshes are already weighted to, and "
                             "then moves it into them as a whole first")
    parser.add_argument("--pose-weight", type=float,
                        help=f"centring: how firmly the pose is held (default {defaults.pose_weight:g}; given alone, "
                             f"--keep-pose on)")
    placing = parser.add_mutually_exclusive_group()
    placing.add_argument("--align", action="store_true",
                         help="first move the rig as a whole into the meshes (one that faces across them is turned "
                              "a quarter about Z first); default: only where it stands clearly off them")
    placing.add_argument("--no-align", action="store_true", help="never move the rig as a whole first")
    parser.add_argument("--cell-reach", type=float, default=defaults.cell_reach,
                        help=f"centring: cut each bone's cells to this far across it, a fraction of the size "
                             f"(default {defaults.cell_reach:g}; 0: whole cells)")
    parser.add_argument("--no-mirror", action="store_true",
                        help="leave the fit as it is where the meshes are their own mirror image")
    parser.add_argument("--gamma", type=float, default=defaults.gamma,
                        help=f"paper: regularisation weight (default {defaults.gamma:g})")
    parser.add_argument("--keep-shape", action="store_true",
                        help="regularise towards the rig's own angles at its joints")
    parser.add_argument("--sampling", type=float, default=defaults.sampling,
                        help=f"sampling interval as a fraction of the bbox diagonal (default "
                             f"{defaults.sampling:g})")
    parser.add_argument("--bones", choices=("deform", "selected"), default="deform",
                        help="fit every deform bone, or the selected ones as saved in the file (the other deform "
                             "bones stay, and are weighted with them)")
    parser.add_argument("--hard-weights", action="store_true",
                        help="each vertex wholly to its own bone (weight 1.0) instead of the heat's blend")
    parser.add_argument("--segmentation", choices=("automatic", "heat", "cells"), default="automatic",
                        help="vertex groups by bone heat over the surface (heat), by the nearest sample (cells), or "
                             "heat up to 150k vertices and cells above (automatic, the default)")
    parser.add_argument("--group-prefix", default="", help='vertex group name prefix, e.g. "DEF-" for Rigify')
    parser.add_argument("--no-groups", action="store_true", help="do not write vertex groups")
    parser.add_argument("--no-bind", action="store_true", help="add no Armature modifier, set no parent")
    parser.add_argument("--drop-other-groups", action="store_true",
                        help="remove vertex groups whose names are not fitted bones")
    parser.add_argument("--output", type=Path, help="save the fitted file here")
    parser.add_argument("--report", type=Path, help="write a JSON report here")
    arguments = parser.parse_args(argv)
    if arguments.all and arguments.mesh:
        parser.error("--mesh goes with --armature, not with --all")
    if arguments.weights_only and arguments.no_groups:
        parser.error("--weights-only writes vertex groups only: it cannot go with --no-groups")
    for flag, value in (("--pose-weight", arguments.pose_weight), ("--cell-reach", arguments.cell_reach),
                        ("--gamma", arguments.gamma)):
        if value is not None and not 0 <= value < math.inf:
            parser.error(f"{flag} must be finite and >= 0, not {value}")
    if arguments.pose_weight is not None and (arguments.keep_pose == "off" or arguments.weights_only or
                                              arguments.model == "paper"):
        parser.error("--pose-weight holds the centring fit's pose: it goes with neither --keep-pose off, "
                     "--weights-only nor --model paper")
    if arguments.keep_pose is None:  # a weight asked for is a pose to hold
        arguments.keep_pose = "on" if arguments.pose_weight is not None else defaults.keep_pose.lower()
    if arguments.pose_weight is None:
        arguments.pose_weight = defaults.pose_weight
    if not 0 < arguments.sampling <= 0.5:
        parser.error(f"--sampling must be in (0, 0.5], not {arguments.sampling}")
    return arguments


def script_arguments():
    return sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []


def load_package():
    """The add-on package this script belongs to (its own directory), without registering it."""
    here = Path(__file__).resolve().parent
    loaded = sys.modules.get(PACKAGE)
    if loaded is not None and Path(loaded.__file__).resolve().parent == here:
        return loaded
    if not list(here.glob("graphcvt*.so")):
        build = Path(os.environ.get("GRAPHCVT_BUILD_DIR", here.parent / "build")) / "python"
        if build.is_dir():  # a source checkout: the module is in the build tree
            sys.path.insert(0, str(build))
    name = PACKAGE if loaded is None else PACKAGE + "_batch"  # another copy is enabled: do not replace it
    spec = importlib.util.spec_from_file_location(name, here / "__init__.py", submodule_search_locations=[str(here)])
    package = importlib.util.module_from_spec(spec)
    sys.modules[name] = package
    spec.loader.exec_module(package)
    return package


def meshes_of(scene, armature):
    """The meshes an armature already deforms (Armature modifier) or parents."""
    return [obj for obj in scene.objects if obj.type == 'MESH' and (
        obj.parent == armature or
        any(modifier.type == 'ARMATURE' and modifier.object == armature for modifier in obj.modifiers))]


def scene_object(scene, name, kind):
    obj = scene.objects.get(name)
    if obj is None:
        raise ArgumentError(f"no object '{name}' in scene '{scene.name}'")
    if obj.type != kind:
        raise ArgumentError(f"'{name}' is not {'an armature' if kind == 'ARMATURE' else 'a mesh'}")
    return obj


def jobs(scene, arguments):
    """[(armature, meshes)] to fit, checked against the scene before any fit starts."""
    if arguments.all:
        found = [(obj, meshes_of(scene, obj)) for obj in scene.objects if obj.type == 'ARMATURE']
        found = [(armature, meshes) for armature, meshes in found if meshes]
        if not found:
            raise ArgumentError(f"no armature in scene '{scene.name}' deforms or parents a mesh")
        return found
    armature = scene_object(scene, arguments.armature, 'ARMATURE')
    meshes = [scene_object(scene, name, 'MESH') for name in arguments.mesh] or meshes_of(scene, armature)
    if not meshes:
        raise ArgumentError(f"armature '{armature.name}' deforms or parents no mesh: name meshes with --mesh")
    return [(armature, meshes)]


def check_writable(flag, path):
    """Before the fit: a path whose directory cannot be made or written to is refused then, not after a long fit.
    @throws ArgumentError naming the flag and the path"""
    try:
        if path.is_dir():  # Blender would move the directory aside and save under its name
            raise ArgumentError(f"{flag} {path} is a directory: name a file")
        existing = path.resolve().parent
        while not existing.exists():
            existing = existing.parent
    except OSError as error:  # "[Errno 36] File name too long: '...'" named no flag
        raise ArgumentError(f"{flag} {path}: {error.strerror}") from None
    if not existing.is_dir():
        raise ArgumentError(f"{flag} {path}: '{existing}' is not a directory")
    if not os.access(existing, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
        raise ArgumentError(f"{flag} {path}: permission denied")


def opened_report(path):
    """The report file, opened before the .blend is saved: a report that cannot be written leaves nothing saved."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        return path.open("w")
    except OSError as error:
        raise RuntimeError(f"--report {path}: {error.strerror}") from None


def main(argv):
    import bpy

    package = load_package()
    options_module = import_module(".core.options", package.__name__)
    arguments = parse_arguments(argv, options_module.FitOptions())
    for flag, path in (("--output", arguments.output), ("--report", arguments.report)):
        if path is not None:
            check_writable(flag, path)
    pipeline = import_module(".blender.pipeline", package.__name__)
    options = options_module.FitOptions(
        move_bones=not arguments.weights_only, model=arguments.model.upper(), keep_pose=arguments.keep_pose.upper(),
        pose_weight=arguments.pose_weight,
        align="ON" if arguments.align else "OFF" if arguments.no_align else "AUTO", mirror=not arguments.no_mirror,
        cell_reach=arguments.cell_reach, gamma=arguments.gamma, keep_shape=arguments.keep_shape,
        sampling=arguments.sampling, bones=arguments.bones.upper(), write_groups=not arguments.no_groups,
        smooth_weights=not arguments.hard_weights, segmentation=arguments.segmentation.upper(),
        group_prefix=arguments.group_prefix, bind=not arguments.no_bind,
        keep_other_groups=not arguments.drop_other_groups)
    context = bpy.context
    source = bpy.data.filepath
    entries = []
    for armature, meshes in jobs(context.scene, arguments):
        try:
            entry, line = pipeline.fit(context, armature, meshes, options)
        except Exception as error:
            raise RuntimeError(f"armature '{armature.name}': {pipeline.describe_error(error)}") from error
        print(f"batch.py: {armature.name}: {line}")
        for note in entry["notes"]:  # as the operator reports them (also in --report)
            print(f"batch.py: {armature.name}: note: {' '.join(note.split())}")
        for warning in entry["warnings"]:
            print(f"batch.py: {armature.name}: warning: {' '.join(warning.split())}", file=sys.stderr)
        entries.append(entry)
    report = None if arguments.report is None else opened_report(arguments.report)
    try:
        if arguments.output is not None:
            try:
                arguments.output.parent.mkdir(parents=True, exist_ok=True)
            except OSError as error:
                raise RuntimeError(f"--output {arguments.output}: {error.strerror}") from None
            try:
                bpy.ops.wm.save_as_mainfile(filepath=str(arguments.output.resolve()), check_existing=False)
            except RuntimeError as error:  # Blender's own words: "Error: Cannot open file ...@ for writing: ..."
                reason = str(error).strip().removeprefix("Error:").strip().splitlines()[0]
                raise RuntimeError(f"--output {arguments.output}: Blender could not save it ({reason})") from None
        if report is not None:
            report.write(json.dumps({"file": source, "blender": bpy.app.version_string,
                                     "addon_version": ".".join(map(str, package.bl_info["version"])),
                                     "options": asdict(options),
                                     "output": str(arguments.output) if arguments.output else None,
                                     "armatures": entries}, indent=2) + "\n")
    except BaseException:
        if report is not None:
            report.close()
            arguments.report.unlink(missing_ok=True)  # no report of a run that failed
        raise
    if report is not None:
        report.close()


def run():
    try:
        main(script_arguments())
    except ArgumentError as error:
        print(f"batch.py: error: {error}", file=sys.stderr)
        sys.exit(2)
    except Exception as error:
        print(f"batch.py: error: {' '.join(str(error).split())}", file=sys.stderr)
        sys.exit(1)
    sys.exit(0)


if __name__ == "__main__":
    run()
