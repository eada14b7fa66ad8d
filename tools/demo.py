# SPDX-License-Identifier: GPL-3.0-or-later
"""The main job, headless: fit a rig into the bundled character and show the result.

    blender --background --factory-startup --python tools/demo.py -- [--build-dir build] [--out out]
            [--character tests/data/Male_Casual.fbx] [--rig metarig|own]

--rig metarig (default): Rigify's basic human metarig, scaled to the character's height, is fitted into the mesh
with the add-on's defaults (the centring fit; Keep Pose's Auto lets a template's limbs turn, so that the metarig's
lowered arms turn into the character's; on a metarig only its bones are written), Rigify generates the control rig, and the add-on weights the
mesh to the generated rig's deform bones (Move Bones off) and binds it.
--rig own: the character's own skeleton, scaled 0.8 and shifted, is fitted back (its bones that carry weight; the
others follow them); the report gives the mean joint error before and after against the file's own rig (blender_scene.REFIT_OPTIONS).

Writes OUT/fitted.blend, OUT/report.json, OUT/fitted.png (mesh and fitted bones, front and side), with the metarig
OUT/weights.png (the generated rig's groups, and the mesh posed by it: docs/metarig_weights.png), and the
packaged add-on it ran (OUT/addon, made by tools/build_addon.py from the build). The scene set-up is the Blender
tests' own (tests/blender/scene/blender_scene.py)."""

import argparse
import importlib.util
import json
import sys
from dataclasses import asdict
from pathlib import Path

import addon_utils
import bpy
import numpy as np

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tests" / "blender" / "scene"))
import blender_scene as bs  # noqa: E402


def parse_arguments():
    parser = argparse.ArgumentParser(prog="demo.py")
    parser.add_argument("--build-dir", type=Path, default=REPO / "build")
    parser.add_argument("--out", type=Path, default=REPO / "out")
    parser.add_argument("--character", type=Path, default=bs.BUNDLED_HUMAN)
    parser.add_argument("--rig", choices=("metarig", "own"), default="metarig")
    return parser.parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])


def load_addon(build_dir, out):
    """Package the add-on from the build and enable it from the package folder, as an installed add-on."""
    spec = importlib.util.spec_from_file_location("build_addon", REPO / "tools" / "build_addon.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    package = tool.build(REPO, build_dir, out / "addon")["package"]
    sys.path.insert(0, str(package.parent))
    import cvt_armature_fit
    cvt_armature_fit.register()
    return cvt_armature_fit


def framed(axis, view):
    axis.set_aspect("equal")
    axis.autoscale()
    axis.set_title(view)
    axis.axis("off")


def saved(figure, path, title):
    import matplotlib.pyplot as plt
    figure.suptitle(title, fontsize=10)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def front_and_side(ends):
    """The world axes a picture projects onto, (across, up) for the front and (depth, up) for the side: across is
    the horizontal axis nearer the armature's own left-right (its .L bones' heads less their .R namesakes'), so that a
    character facing along X is drawn from its front too."""
    pairs = [ends[name][0] - ends[name[:-2] + ".R"][0] for name in ends
             if name.endswith(".L") and name[:-2] + ".R" in ends]
    left = np.abs(np.sum(pairs, axis=0)) if pairs else np.array([1.0, 0.0, 0.0])
    return ((0, 2), (1, 2)) if left[0] >= left[1] else ((1, 2), (0, 2))


def picture(path, body, armature, fitted_names, title, reference=None):
    """Mesh edges and bones projected front and side (front_and_side: XZ and YZ for a character facing along Y):
    fitted bones solid, the bones that follow them dotted, the file's own rig dashed grey; blue left (.L), red
    right (.R)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    pose_position = armature.data.pose_position
    armature.data.pose_position = 'REST'  # the mesh as the bones were fitted into it
    V, T = bs.world_vertices([body])
    armature.data.pose_position = pose_position
    ends = bs.world_ends(armature)
    figure, axes = plt.subplots(1, 2, figsize=(12, 7), gridspec_kw={"width_ratios": [2.2, 1]})
    for axis, (i, j), view in zip(axes, front_and_side(ends), ("front", "side")):
        axis.add_collection(LineCollection(V[T[:, [0, 1, 2, 0]]][:, :, [i, j]], colors="0.8", linewidths=0.4))
        for head, tail in (reference or {}).values():
            axis.plot([head[i], tail[i]], [head[j], tail[j]], color="0.45", lw=1, ls="--")
        for name, (head, tail) in ends.items():
            colour = "tab:blue" if ".L" in name else "tab:red" if ".R" in name else "black"
            axis.plot([head[i], tail[i]], [head[j], tail[j]], color=colour, lw=2,
                      ls="-" if name in fitted_names else ":")
            axis.plot([head[i]], [head[j]], "o", color=colour, ms=3)
        framed(axis, view)
    saved(figure, path, title)


def weights_picture(path, body, rig, title):
    """The mesh coloured by the deform bone each vertex weighs most (each triangle's corner quads), front and side at
    rest, and front with the generated rig's FK arms lowered and its left forearm bent: the groups follow the parts,
    and the mesh follows the rig."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection
    weights = bs.group_memberships(body)
    deform = [group.name in rig.data.bones and rig.data.bones[group.name].use_deform for group in body.vertex_groups]
    weights[:, ~np.array(deform)] = 0
    heaviest = weights.argmax(axis=1)
    palette = plt.get_cmap("tab20")
    V, T = bs.world_vertices([body])
    colours = palette(heaviest[T].reshape(-1) % 20)  # per corner: each vertex's own bone, not a triangle's
    pose = rig.pose.bones
    for side, turn in (("L", -40), ("R", 40)):  # about the FK controls' own X and Z, which lie oblique: down
        pose[f"upper_arm_parent.{side}"]["IK_FK"] = 1.0
        pose[f"upper_arm_fk.{side}"].rotation_mode = 'XYZ'
        pose[f"upper_arm_fk.{side}"].rotation_euler = (np.radians(-40), 0, np.radians(turn))
    pose["forearm_fk.L"].rotation_mode = 'XYZ'
    pose["forearm_fk.L"].rotation_euler = (np.radians(70), 0, 0)
    bpy.context.view_layer.update()
    posed = bs.world_vertices([body])[0]
    for side in ("L", "R"):
        pose[f"upper_arm_fk.{side}"].rotation_euler = (0, 0, 0)
    pose["forearm_fk.L"].rotation_euler = (0, 0, 0)
    bpy.context.view_layer.update()
    figure, axes = plt.subplots(1, 3, figsize=(15, 6), gridspec_kw={"width_ratios": [2.2, 1, 2.2]})
    for axis, points, (i, j), view in zip(axes, (V, V, posed), ((0, 2), (1, 2), (0, 2)),
                                          ("front", "side", "posed: FK arms lowered, left forearm bent")):
        corners = points[T][:, :, [i, j]]  # each triangle in three quads, one per corner: the corner, the middles of
        middle = corners.mean(axis=1, keepdims=True)  # its two edges and the triangle's middle
        edges = (corners + np.roll(corners, -1, axis=1)) / 2  # edge k from corner k to k + 1
        quads = np.stack([corners, edges, np.repeat(middle, 3, axis=1), np.roll(edges, 1, axis=1)], axis=2)
        depth = points[T].mean(axis=1)[:, 0] if view == "side" else -points[T].mean(axis=1)[:, 1]
        order = np.argsort(depth)  # far triangles first (the views look along +y and -x)
        # Per triangle, far ones first: its three quads filled, then its outline, so that near faces hide far edges.
        polygons = [polygon for t in order for polygon in (*quads[t], corners[t])]
        clear, edge = (0, 0, 0, 0), (0.3, 0.3, 0.3, 1)
        faces = [colour for t in order for colour in (*colours.reshape(-1, 3, 4)[t], clear)]
        edges = [colour for _ in order for colour in (clear, clear, clear, edge)]
        axis.add_collection(PolyCollection(polygons, facecolors=faces, edgecolors=edges, linewidths=0.15))
        framed(axis, view)
    saved(figure, path, title)


def main():
    arguments = parse_arguments()
    out = arguments.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    addon = load_addon(arguments.build_dir.resolve(), out)
    bpy.ops.wm.read_homefile(use_empty=True)
    report = {"character": str(arguments.character), "rig": arguments.rig, "blender": bpy.app.version_string}
    if arguments.rig == "metarig":
        addon_utils.enable("rigify", default_set=True)
        armature, body = bs.human_with_metarig(arguments.character)
        options = addon.core.options.FitOptions()
        reference = None
    else:
        armature, meshes, reference, _ = bs.displaced_character(arguments.character)
        body = meshes[0]
        report["mean_joint_error_before"] = bs.mean_joint_error(bs.world_ends(armature, reference), reference)
        options = addon.core.options.FitOptions(bones="SELECTED", **bs.REFIT_OPTIONS)
    report["options"] = asdict(options)
    entry, line = addon.blender.pipeline.fit(bpy.context, armature, [body], options)
    print(f"demo: {line}")
    report["fit"] = entry
    if reference is not None:
        report["mean_joint_error_after"] = bs.mean_joint_error(bs.world_ends(armature, reference), reference)
        print(f"demo: mean joint error {report['mean_joint_error_before']:.4f} -> "
              f"{report['mean_joint_error_after']:.4f}")
    picture(out / "fitted.png", body, armature, set(entry["fitted_bones"]),
            f"{arguments.character.stem}, {arguments.rig}: {line}", reference)
    if arguments.rig == "metarig":
        bs.select([armature], armature)
        bpy.ops.pose.rigify_generate()
        rig = armature.data.rigify_target_rig
        weights = addon.core.options.FitOptions(move_bones=False)
        report["weights"], line = addon.blender.pipeline.fit(bpy.context, rig, [body], weights)
        print(f"demo: {line}")
        weights_picture(out / "weights.png", body, rig, f"{arguments.character.stem}: the generated rig's groups: {line}")
        report["generated_rig"] = rig.name
    bpy.ops.wm.save_as_mainfile(filepath=str(out / "fitted.blend"), check_existing=False)
    (out / "report.json").write_text(json.dumps(report, indent=2) + "\n")
    print(f"demo: wrote {out / 'fitted.blend'}, {out / 'report.json'}, {out / 'fitted.png'}"
          + (f", {out / 'weights.png'}" if arguments.rig == "metarig" else ""))


if __name__ == "__main__":
    try:
        main()
    except Exception as error:
        print(f"demo.py: error: {error}", file=sys.stderr)
        sys.exit(1)
    sys.exit(0)
