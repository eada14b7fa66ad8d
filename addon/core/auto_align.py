# SPDX-License-Identifier: GPL-3.0-or-later
"""Align First's Auto choice. An armature that stands clearly off the meshes, as one added at the origin at its own
size does, is first placed on their bounding box: scaled to its diagonal and centred, as the paper places its
templates (section 5), and as the engine places an armature far off with Align First (start_placement.h). A rig that
stands on its legs (a Rigify metarig) is placed as a user places it instead: scaled to the meshes' height along its
own up and stood on their floor (`stood_on_floor`). One that faces across them is turned by Align First. One placed
on the character is left as it is.

Measured with Rigify's metarig in the 33 humans of shared/data (docs/accuracy.md, "Metarig cases"): scaled to the
mesh's height and stood on its floor, its joints' bbox diagonal is 0.66-0.91 of the mesh's and its middle on theirs;
as Rigify adds it (at the origin, at its own size), 0.09-0.53 and 0.10-0.30 of the mesh's diagonal off. From there,
placed on the box: J 4.76% of the diagonal (the 22 humans 2.17%); Align First instead: 4.87% (2.47%); neither:
7.69% (6.11%). With the metarig's rules of session 16 (core.arm_tops, core.wrists), placed on the box 2.83% (2.05%),
stood on the floor at the height 2.63% (1.80%), as placed by the user (2.62%, 1.80%)."""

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


def stood_on_floor(joints, vertices, up):
    """The placement a user gives a rig that stands on its legs: scaled to the meshes' height along `up` (a unit
    vector: the rig's own up) and stood on their floor, the two bboxes' middles across it on one another; None where
    either has no height along up."""
    up = np.asarray(up, dtype=np.float64)
    rig_heights, mesh_heights = joints @ up, vertices @ up
    if not (np.ptp(rig_heights) > 0 and np.ptp(mesh_heights) > 0):
        return None
    rig_middle = (joints.min(axis=0) + joints.max(axis=0)) / 2
    mesh_middle = (vertices.min(axis=0) + vertices.max(axis=0)) / 2
    return FirstPlacement(scale=float(np.ptp(mesh_heights) / np.ptp(rig_heights)),
                          origin=tuple(rig_middle + (rig_heights.min() - rig_middle @ up) * up),
                          to=tuple(mesh_middle + (mesh_heights.min() - mesh_middle @ up) * up))


def first_placement(choice, joints, vertices, faces_across=lambda placement: False, up=None):
    """@param choice one of CHOICES
    @param joints (n, 3) ends of the bones to fit, vertices (m, 3) of the meshes' faces (Soup.face_vertices), in one
           space
    @param faces_across asked for AUTO, with the placement so far: whether the armature placed so has its left-right
           axis along the meshes' front-back one (graphcvt.faces_across), which Align First turns
    @param up a unit vector, for a rig that stands on its legs (a Rigify metarig: core.leg_tops.legs_up): placed,
           it is scaled to the meshes' height along it and stood on their floor rather than put on their box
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
        note = (f"Align First (Auto): the armature was {size:.2f} times the meshes' size, its middle {off:.2f} of "
                f"their size from theirs; it was ")
        placement = None if up is None else stood_on_floor(joints, vertices, up)
        if placement is not None:
            placement.note = note + "scaled to their height and stood on their floor first"
        else:
            placement = FirstPlacement(scale=1 / size, origin=tuple((joints_high + joints_low) / 2),
                                       to=tuple((high + low) / 2), note=note + "placed on their bounding box first")
    if faces_across(placement):
        placement.align = True
        placement.note = ("Align First (Auto): the armature faced across the meshes (its left-right axis along "
                          "their front-back one); it was turned and moved into them as a whole first")
    return placement
