# SPDX-License-Identifier: GPL-3.0-or-later
"""Blender's bone heat (parent with Automatic Weights) against our segmentation, with the artist's skeleton, on
the characters of shared/data (issue 5's segmentation figures, docs/accuracy.md).

    blender --background --factory-startup --python tools/bone_heat.py -- [--build-dir build] [--data DIR]
            [--json OUT.json] [NAME ...]

Per character: the mesh is built from NAME.obj (vertex order kept, so the artist's weights apply), an armature from
NAME.json's joints with use_deform only on the bones that carry skin weight, and bone heat is run. S = share of
vertices whose heaviest bone is the artist's heaviest; bone heat fails on a mesh when it leaves vertices without any
weight. Ours: the vertex groups graphcvt.fit_bones gives the artist's own bones where they are (the add-on's path;
every weighted bone fitted, no joint moved), both the segmentation the fit returns (heat: bone heat over the welded
surface, surface_heat.h, and joint caps, joint_caps.h) and the paper's cells (each vertex to the bone of its nearest
sample; samples every 0.02 of the diagonal)."""
import json
import pathlib
import sys
import time

import bpy
import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tools"))
from blender_tool_arguments import character_tool_parser, parse_after_dashes  # noqa: E402


def parse_arguments():
    return parse_after_dashes(character_tool_parser("bone_heat.py"))


def build_scene(V, T, joints, weighted):
    bpy.ops.wm.read_homefile(use_empty=True)
    mesh = bpy.data.meshes.new("body")
    mesh.from_pydata(V.tolist(), [], T.tolist())
    body = bpy.data.objects.new("body", mesh)
    bpy.context.scene.collection.objects.link(body)
    armature = bpy.data.objects.new("rig", bpy.data.armatures.new("rig"))
    bpy.context.scene.collection.objects.link(armature)
    bpy.context.view_layer.objects.active = armature
    bpy.ops.object.mode_set(mode='EDIT')
    edit = armature.data.edit_bones
    made = []
    for j, w in zip(joints, weighted):
        bone = edit.new(j["name"])
        bone.head = j["head"]
        tail = j["tail"] if j["tail"] is not None else np.add(j["head"], [0, 0, 1e-3])
        bone.tail = tail if np.linalg.norm(np.subtract(tail, j["head"])) > 1e-6 else np.add(j["head"], [0, 0, 1e-3])
        bone.use_deform = bool(w)
        made.append(bone)
    for bone, j in zip(made, joints):
        if j["parent"] is not None:
            bone.parent = made[j["parent"]]
    names = [bone.name for bone in made]
    bpy.ops.object.mode_set(mode='OBJECT')
    return body, armature, names


def heaviest_groups(body, names):
    """Per vertex, the index in `names` of its heaviest group (-1 when it has no weight)."""
    index = {group.index: names.index(group.name) for group in body.vertex_groups if group.name in names}
    best = np.full(len(body.data.vertices), -1)
    for v in body.data.vertices:
        groups = [(g.weight, index[g.group]) for g in v.groups if g.group in index and g.weight > 0]
        if groups:
            best[v.index] = max(groups)[1]
    return best


def our_bones(graphcvt, V, T, bones, segmentation, h):
    """Per vertex, the index among the artist's joints of the bone fit_bones gives it, the joints unmoved."""
    fit = graphcvt.fit_bones(V, T, bones, model="paper", move_joints=False, mirror=False, segmentation=segmentation,
                             h=h)
    index = {b["name"]: k for k, b in enumerate(bones)}
    return np.array([index[fit["bone_names"][k]] for k in fit["vertex_labels"]])


def main():
    arguments = parse_arguments()
    sys.path.insert(0, str(arguments.build_dir / "python"))
    import graphcvt
    from accuracy_self_cases import artist_bones, heaviest_bone

    names = arguments.names or sorted(p.stem for p in arguments.data.glob("*.obj"))
    rows = []
    for name in names:
        V, T = graphcvt.read_mesh(str(arguments.data / f"{name}.obj"))
        document = json.loads((arguments.data / f"{name}.json").read_text())
        joints = document["joints"]
        bones, weighted = artist_bones(arguments.data / f"{name}.json", fit_weight=0)  # every weighted bone
        artist = heaviest_bone(arguments.data / f"{name}.json")
        bone_names = [j["name"] for j in joints]
        truth = np.array([bone_names.index(b) if b is not None else -1 for b in artist])
        scored = truth >= 0
        body, armature, made = build_scene(V, T, joints, weighted)
        bpy.ops.object.select_all(action='DESELECT')
        body.select_set(True)
        armature.select_set(True)
        bpy.context.view_layer.objects.active = armature
        start = time.monotonic()
        bpy.ops.object.parent_set(type='ARMATURE_AUTO')
        heat_seconds = time.monotonic() - start
        heat = heaviest_groups(body, made)
        h = 0.02 * np.linalg.norm(V.max(0) - V.min(0))
        start = time.monotonic()
        ours = our_bones(graphcvt, V, T, bones, "heat", h)
        ours_seconds = time.monotonic() - start
        cells = our_bones(graphcvt, V, T, bones, "cells", h)
        row = {"character": name, "vertices": len(V),
               "heat_unweighted": int((heat < 0).sum()), "heat_failed": bool((heat < 0).any()),
               "heat_S": float(np.mean(heat[scored] == truth[scored])), "heat_seconds": heat_seconds,
               "ours_S": float(np.mean(ours[scored] == truth[scored])), "ours_seconds": ours_seconds,
               "cells_S": float(np.mean(cells[scored] == truth[scored]))}
        rows.append(row)
        print(f"{name[-50:]:50s} heat S {100 * row['heat_S']:5.1f}% unweighted {row['heat_unweighted']:5d}"
              f"  ours S {100 * row['ours_S']:5.1f}%  cells S {100 * row['cells_S']:5.1f}%", flush=True)
    ok = [r for r in rows if not r["heat_failed"]]
    failed = [r for r in rows if r["heat_failed"]]
    print(f"bone heat succeeds on {len(ok)} of {len(rows)}: heat S {100 * np.mean([r['heat_S'] for r in ok]):.1f}%, "
          f"ours {100 * np.mean([r['ours_S'] for r in ok]):.1f}%, cells {100 * np.mean([r['cells_S'] for r in ok]):.1f}%")
    if failed:
        print(f"bone heat leaves vertices unweighted on {len(failed)}: heat S "
              f"{100 * np.mean([r['heat_S'] for r in failed]):.1f}%, ours {100 * np.mean([r['ours_S'] for r in failed]):.1f}%"
              f" (every vertex assigned), ours below 80% on {sum(r['ours_S'] < 0.8 for r in failed)}: "
              + ", ".join(f"{r['character']} {100 * r['ours_S']:.1f}%" for r in failed if r['ours_S'] < 0.8))
    print(f"seconds over all {len(rows)} meshes, in this run: bone heat {sum(r['heat_seconds'] for r in rows):.2f}, "
          f"ours {sum(r['ours_seconds'] for r in rows):.2f} (all cores)")
    if arguments.json:
        arguments.json.write_text(json.dumps(rows, indent=2))


main()
