# SPDX-License-Identifier: GPL-3.0-or-later
"""Align First's Auto choice: move the armature as a whole first only where it stands clearly off the meshes, as an
armature added at the origin at its own size does, or faces across them; leave one placed on the character as it
is.

Measured with Rigify's metarig in the 33 humans of shared/data (docs/accuracy.md, "Metarig cases"): scaled to the
mesh's height and stood on its floor, its joints' bbox diagonal is 0.66-0.91 of the mesh's and its middle on theirs;
as Rigify adds it (at the origin, at its own size), 0.09-0.53 and 0.10-0.30 of the mesh's diagonal off. Align First
takes the second from J 7.69% to 4.87% of the diagonal, and costs the first (median 2.08% -> 2.79%)."""

import numpy as np

SIZE_RANGE = (0.6, 1.6)  # the joints' bbox diagonal over the meshes'
MIDDLE_OFF = 0.25        # the distance between the two bboxes' middles, over the meshes' diagonal
CHOICES = ("AUTO", "ON", "OFF")


def align_first(choice, joints, vertices, faces_across=lambda: False):
    """@param choice one of CHOICES
    @param joints (n, 3) ends of the bones to fit, vertices (m, 3), in one space
    @param faces_across asked only where size and place say nothing: whether the armature's left-right axis is the
           meshes' front-back one (graphcvt.faces_across), which Align First turns
    @return (whether to align, a note for the report or None)"""
    if choice not in CHOICES:
        raise ValueError(f"Align First must be one of {', '.join(CHOICES)}, not {choice!r}")
    if choice != "AUTO":
        return choice == "ON", None
    joints, vertices = np.asarray(joints, dtype=np.float64), np.asarray(vertices, dtype=np.float64)
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    diagonal = np.linalg.norm(high - low)
    if not diagonal > 0 or len(joints) == 0:
        return False, None  # the engine names what is wrong
    size = np.linalg.norm(joints.max(axis=0) - joints.min(axis=0)) / diagonal
    off = np.linalg.norm((joints.max(axis=0) + joints.min(axis=0)) / 2 - (high + low) / 2) / diagonal
    if not (SIZE_RANGE[0] <= size <= SIZE_RANGE[1] and off <= MIDDLE_OFF):
        return True, (f"Align First (Auto): the armature was {size:.2g} of the meshes' size, its middle {off:.2g} of "
                      f"their size from theirs; it was moved into them as a whole first")
    if faces_across():
        return True, ("Align First (Auto): the armature faced across the meshes (its left-right axis along their "
                      "front-back one); it was turned and moved into them as a whole first")
    return False, None
