# SPDX-License-Identifier: GPL-3.0-or-later
"""What one fit did, as the status-bar line and as a JSON-ready report entry."""


def summary_line(result, mesh_count, moved=True):
    meshes = f"{mesh_count} mesh{'es' if mesh_count != 1 else ''}"
    if not moved:
        return (f"Weighted {meshes} to {len(result['bone_names'])} bones (bones kept where they are): "
                f"{result['seconds']:.2f} s")
    return (f"Fitted {len(result['bone_names'])} bones into {meshes}: "
            f"{len(result['samples'])} samples, {result['iterations']} iterations, "
            f"energy {result['energy']:.4g}, {result['seconds']:.2f} s")


def report_entry(result, armature_name, mesh_names, vertex_count, triangle_count):
    """Plain numbers and strings, for json.dump."""
    return {
        "armature": armature_name,
        "meshes": list(mesh_names),
        "vertices": int(vertex_count),
        "triangles": int(triangle_count),
        "bones_fitted": len(result["bone_names"]),
        "fitted_bones": list(result["bone_names"]),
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
