# SPDX-License-Identifier: GPL-3.0-or-later
"""What one fit did, as the status-bar line and as a JSON-ready report entry."""

import numpy as np


def counted(count, noun):
    """'1 bone', '2 bones'."""
    return f"{count} {noun}{'' if count == 1 else 's'}"


def empty_groups_note(bone_names, bones, weights):
    """The report's line for the bones whose groups hold no vertex, or None. Such a bone's part of the mesh went
    to its neighbours (a bone on another's place, a finger left outside a hand): it deforms nothing.

    @param bones, weights the written weights: per vertex, indices into bone_names and their weights"""
    held = set(np.asarray(bones)[np.asarray(weights) > 0].ravel().tolist())
    empty = [name for k, name in enumerate(bone_names) if k not in held]
    if not empty:
        return None
    return f"no vertex went to {counted(len(empty), 'bone')}, whose groups are empty: {', '.join(empty)}"


def moved_bones(result):
    """The bones the fit moved: those with groups but the fixed ones (Selected Bones' unselected bones; the
    pipeline adds 'fixed_bones' to the engine's result)."""
    fixed = set(result.get("fixed_bones", ()))
    return [name for name in result["bone_names"] if name not in fixed]


# A fitted bone shorter than this share of the meshes' size has (nearly) no part of them: Rigify's full metarig's
# fingers in mitten hands ended 0.04% long, 4 to 40 of them per character (a Rigify review, session 17).
SHORT_SHARE = 0.005


def short_bones_note(result, diagonal, share=SHORT_SHARE):
    """The report's note for the moved bones the fit left shorter than `share` of the meshes' bbox diagonal, or
    None. @param diagonal the meshes' size"""
    short = [name for name in moved_bones(result)
             if sum((a - b) ** 2 for a, b in zip(*result["bones"][name])) ** 0.5 < share * diagonal]
    if not short:
        return None
    listed = ", ".join(short[:6]) + (f" and {len(short) - 6} more" if len(short) > 6 else "")
    return (f"{counted(len(short), 'bone')} ended shorter than {100 * share:g}% of the meshes' size ({listed}): the "
            f"meshes may have no part for them (mitten hands have no fingers)")


def summary_line(result, mesh_count, moved=True):
    meshes = f"{mesh_count} mesh{'es' if mesh_count != 1 else ''}"  # (not counted(): "meshs")
    if not moved:
        return (f"Weighted {meshes} to {counted(len(result['bone_names']), 'bone')} (bones kept where they are): "
                f"{result['seconds']:.2f} s")
    # (the energy, which says nothing to a rigger, is in the report entry)
    return (f"Fitted {counted(len(moved_bones(result)), 'bone')} into {meshes} in {result['seconds']:.2f} s "
            f"({len(result['samples'])} samples, {result['iterations']} iterations)")


def report_entry(result, armature_name, mesh_names, vertex_count, triangle_count):
    """Plain numbers and strings, for json.dump."""
    return {
        "armature": armature_name,
        "meshes": list(mesh_names),
        "vertices": int(vertex_count),
        "triangles": int(triangle_count),
        "bones_fitted": len(moved_bones(result)),
        "fitted_bones": moved_bones(result),
        "weighted_bones": list(result["bone_names"]),  # the bones that got vertex groups
        "samples": len(result["samples"]),
        "iterations": int(result["iterations"]),
        "evaluations": int(result["evaluations"]),
        "rounds": int(result["rounds"]),
        "energy": float(result["energy"]),
        "seconds": float(result["seconds"]),
        "volume": float(result["volume"]),
        "flipped": bool(result["flipped"]),
        "notes": [],  # what the add-on chose or did for the user (the pipeline adds them)
        "warnings": list(result["warnings"]),  # what the user should look at
    }
