# SPDX-License-Identifier: GPL-3.0-or-later
"""All selected meshes as one triangle soup in world space, and the way back from the soup's vertices to each
object's own vertices (concatenated, each keeping its offset into the soup)."""

from dataclasses import dataclass
from typing import Optional

import numpy as np

from .errors import FitError
from .transforms import flips_orientation, transform_points


@dataclass
class MeshPart:
    """One object's evaluated mesh.

    vertices: #V by 3 in object space; triangles: #T by 3 indices into vertices; matrix: object to world.
    own_vertices: #O by 3 in object space, the object's own (unevaluated) vertices when a modifier changed the
    vertex count; None when the evaluated vertices are the object's vertices one to one."""

    name: str
    vertices: np.ndarray
    triangles: np.ndarray
    matrix: np.ndarray
    own_vertices: Optional[np.ndarray] = None


@dataclass
class Soup:
    """V: #V by 3 float64 world space; T: #T by 3 int32 into V.
    label_slices[i]: the rows of V (and so of the engine's vertex labels) that are part i's own vertices."""

    V: np.ndarray
    T: np.ndarray
    names: list
    label_slices: list

    def face_vertices(self):
        """The rows of V that some triangle uses: what the meshes' extent is measured on. A vertex in no face (a
        loose one, or a label-only one) is no part of the surface, and one far off would make the meshes look
        huge."""
        used = np.zeros(len(self.V), dtype=bool)
        used[self.T.ravel()] = True
        return self.V[used]

    def labels_of(self, labels):
        """Split one label (or one row of labels) per row of V into one array per part, in the parts' vertex
        order."""
        labels = np.asarray(labels)
        if labels.ndim == 0 or labels.shape[0] != len(self.V):
            raise FitError(f"the engine returned {labels.shape[0] if labels.ndim else 0} vertex labels for "
                           f"{len(self.V)} vertices")
        return [labels[part] for part in self.label_slices]


def world_triangles(part):
    """The part's triangles in world space, wound so that they still face outward after a mirroring matrix."""
    triangles = np.asarray(part.triangles, dtype=np.int32).reshape(-1, 3)
    if flips_orientation(part.matrix):
        triangles = triangles[:, [0, 2, 1]]
    return triangles


# Blender stores an infinite coordinate as the largest float32 (3.4e38); a vertex there is no part of a character.
# (One made the soup's box so large that the whole body was "no volume".)
BLENDER_INFINITY = 1e38


def build_soup(parts):
    """Concatenate the parts. Vertices that only carry labels (own_vertices of parts whose modifiers changed the
    vertex count) go after all triangle vertices, referenced by no triangle.

    @throws FitError for no parts, a part without faces, or non-finite coordinates"""
    if not parts:
        raise FitError("no mesh selected: select the character's mesh objects and the armature")
    blocks, triangle_blocks, label_only = [], [], []
    offset = 0
    for part in parts:
        if len(part.triangles) == 0:
            raise FitError(f"mesh '{part.name}' has no faces")
        vertices = transform_points(part.matrix, part.vertices)
        if not np.isfinite(vertices).all():
            raise FitError(f"mesh '{part.name}' has vertices that are not finite numbers")
        in_faces = np.unique(np.asarray(part.triangles, dtype=np.int64))  # a loose vertex is no part of the surface
        far = in_faces[(np.abs(np.asarray(part.vertices)[in_faces]) >= BLENDER_INFINITY).any(axis=1)]
        if len(far):
            raise FitError(f"mesh '{part.name}': vertex {int(far[0])} is at "
                           f"{np.abs(np.asarray(part.vertices)[far[0]]).max():.3g}, Blender's stand-in for an infinite "
                           "coordinate: move or delete it")
        blocks.append(vertices)
        triangle_blocks.append(world_triangles(part) + offset)
        offset += len(vertices)
    label_slices = []
    triangle_offset = 0
    for part, vertices in zip(parts, blocks):
        if part.own_vertices is None:
            label_slices.append(slice(triangle_offset, triangle_offset + len(vertices)))
        else:
            own = transform_points(part.matrix, part.own_vertices)
            label_slices.append(slice(offset, offset + len(own)))
            label_only.append(own)
            offset += len(own)
        triangle_offset += len(vertices)
    V = np.ascontiguousarray(np.concatenate(blocks + label_only), dtype=np.float64)
    T = np.ascontiguousarray(np.concatenate(triangle_blocks), dtype=np.int32)
    return Soup(V=V, T=T, names=[part.name for part in parts], label_slices=label_slices)
