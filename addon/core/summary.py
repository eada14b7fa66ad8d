# SPDX-License-Identifier: GPL-3.0-or-later
"""What one fit did, as the status-bar line and as a JSON-ready report entry."""


def moved_bones(result):
    """The bones the fit moved: those with groups but the fixed ones (Selected Bones' unselected bones; the
    pipeline adds 'fixed_bones' to the engine's result)."""
    fixed = set(result.get("fixed_bones", ()))
    return [name for name in result["bone_names"] if name not in fixed]


def summary_line(result, mesh_count, moved=True):
    meshes = f"{mesh_count} mesh{'es' if mesh_count != 1 else ''}"
    if not moved:
        return (f"Weighted {meshes} to {len(result['bone_names'])} bones (bones kept where they are): "
                f"{result['seconds']:.2f} s")
    return (f"Fitted {len(moved_bones(result))} bones into {meshes}: "
            f"{len(result['samples'])} samples, {result['iterations']} iterations, "
            f"energy {result['energy']:.4g}, {result['seconds']:.2f} s")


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
        "warnings": list(result["warnings"]),
    }
