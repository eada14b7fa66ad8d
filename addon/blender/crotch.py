# SPDX-License-Identifier: GPL-3.0-or-later
"""A Rigify metarig's legs shortened to the character's crotch (core.leg_tops), found by a ray straight up from
below the meshes, between the thighs, through Blender's BVH tree over the soup. Up is the metarig's own, along its
legs (core.leg_tops.legs_up), so that a character leaning with its metarig is measured along its body; where the
meshes do not stand along it (a metarig lying over a standing character), the legs are left as they are."""

import numpy as np
from mathutils import Vector
from mathutils.bvhtree import BVHTree

from ..core.leg_tops import legs_up, lowered_to_crotch, meshes_stand, thigh_heads
from ..core.metarig import leg_bases


def first_surface_above(soup, point, up):
    """The height along `up` of the lowest surface of the soup straight above `point` (along up), or None where
    there is none."""
    V = soup.face_vertices()
    below = float((V @ up).min() - 0.01 * np.linalg.norm(V.max(0) - V.min(0)))
    start = point + (below - point @ up) * up
    tree = BVHTree.FromPolygons(soup.V.tolist(), soup.T.tolist())
    hit = tree.ray_cast(Vector(start.tolist()), Vector(up.tolist()))[0]
    return None if hit is None else float(np.array(hit) @ up)


def between_the_legs(heads, V, up):
    """Where the ray goes up: between the two thigh heads front to back, and in the middle of the meshes from left to
    right (the metarig placed 1.5% of the diagonal to one side had its ray meet the inner thigh). Across `up` only."""
    middle = heads.mean(axis=0)
    left = heads[0] - heads[1]
    left -= (left @ up) * up
    if not np.linalg.norm(left) > 0:
        return middle
    left /= np.linalg.norm(left)
    along = V @ left
    return middle + (0.5 * (along.min() + along.max()) - middle @ left) * left


def legs_to_crotch(engine_bones, bones, soup):
    """@param engine_bones fit_bones' bone list, placed (world space)
    @param bones core.bones.ArmatureBones of a Rigify metarig
    @return (the bone list, its legs shortened where they reached above the crotch; a note for the report, or None)"""
    bases = leg_bases(bones)
    if len(bases) != 2:
        return engine_bones, None
    V = soup.face_vertices()
    diagonal = float(np.linalg.norm(V.max(0) - V.min(0)))
    up = legs_up(engine_bones, bases)
    heads = thigh_heads(engine_bones, bases)
    if up is None or not meshes_stand(V, up, heads[0] - heads[1]):
        return engine_bones, None
    middle = between_the_legs(heads, V, up)
    lowered, heights = lowered_to_crotch(engine_bones, bases, first_surface_above(soup, middle, up), diagonal, up)
    if heights is None:
        return engine_bones, None
    return lowered, (f"Rigify metarig: its legs were shortened to the crotch, the thighs' heads lowered from "
                     f"{heights[0]:.4g} to {heights[1]:.4g}")
