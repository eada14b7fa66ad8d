# SPDX-License-Identifier: GPL-3.0-or-later
"""Align First's Auto choice. An armature that stands clearly off the meshes, as one added at the origin at its own
size does, is first placed on their bounding box: scaled to its diagonal and centred, as the paper places its
templates (section 5), and as the engine places an armature far off with Align First (start_placement.h). One that
faces across them is turned by Align First. One placed on the character is left as it is.

Measured with Rigify's metarig in the 33 humans of shared/data (docs/accuracy.md, "Metarig cases"): scaled to the
mesh's height and stood on its floor, its joints' bbox diagonal is 0.66-0.91 of the mesh's and its middle on theirs;
as Rigify adds it (at the origin, at its own size), 0.09-0.53 and 0.10-0.30 of the mesh's diagonal off. From there,
placed on the box: J 4.76% of the diagonal (the 22 humans 2.17%); Align First instead: 4.87% (2.47%); neither:
7.69% (6.11%)."""

from dataclasses import dataclass

import numpy as np

SIZE_RANGE = (0.6, 1.6)  # the joints' bbox diagonal over the meshes'
MIDDLE_OFF = 0.25        # the distance between the two bboxes' middles, over the meshes' diagonal
CHOICES = ("AUTO", "ON", "OFF")


@dataclass
class FirstPlacement:
    align: bool = False      # Align First (the engine's: turned if need be, then moved as a whole by the cells)
    scale: float = 1.0       # placed on the box first: x -> to + scale * (x - origin)
    origin: tuple = (0.0, 0.0, 0.0)
    to: tuple = (0.0, 0.0, 0.0)
    note: str = None         # for the report

    def moves(self):
        """Whether it places the armature anywhere but where it stands."""
        return self.scale != 1.0 or tuple(self.origin) != tuple(self.to)

    def placed(self, point):
        return [float(c) for c in np.asarray(self.to) + self.scale * (np.asarray(point, dtype=np.float64) -
                                                                     np.asarray(self.origin))]


def first_placement(choice, joints, vertices, faces_across=lambda placement: False):
    """@param choice one of CHOICES
    @param joints (n, 3) ends of the bones to fit, vertices (m, 3) of the meshes' faces (Soup.face_vertices), in one
           space
    @param faces_across asked for AUTO, with the placement so far: whether the armature placed so has its left-right
           axis along the meshes' front-back one (graphcvt.faces_across), which Align First turns
    @return FirstPlacement"""
    if choice not in CHOICES:
        raise ValueError(f"Align First must be one of {', '.join(CHOICES)}, not {choice!r}")
    if choice != "AUTO":
        return FirstPlacement(align=choice == "ON")
    joints, vertices = np.asarray(joints, dtype=np.float64), np.asarray(vertices, dtype=np.float64)
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    diagonal = np.linalg.norm(high - low)
    if not diagonal > 0 or len(joints) == 0:
        return FirstPlacement()  # the engine names what is wrong
    joints_low, joints_high = joints.min(axis=0), joints.max(axis=0)
    size = np.linalg.norm(joints_high - joints_low) / diagonal
    off = np.linalg.norm((joints_high + joints_low) / 2 - (high + low) / 2) / diagonal
    placement = FirstPlacement()
    if size > 0 and not (SIZE_RANGE[0] <= size <= SIZE_RANGE[1] and off <= MIDDLE_OFF):
        placement = FirstPlacement(scale=1 / size, origin=tuple((joints_high + joints_low) / 2),
                                   to=tuple((high + low) / 2),
                                   note=f"Align First (Auto): the armature was {size:.2g} of the meshes' size, its "
                                        f"middle {off:.2g} of their size from theirs; it was placed on their bounding "
                                        f"box first")
    if faces_across(placement):
        placement.align = True
        placement.note = ("Align First (Auto): the armature faced across the meshes (its left-right axis along "
                          "their front-back one); it was turned and moved into them as a whole first")
    return placement
