# SPDX-License-Identifier: GPL-3.0-or-later
"""An armature's bones as the engine's bone list (DESIGN.md "Armature to graph"), and the engine's new bone ends
back in armature space, checked before anything is written."""

from dataclasses import dataclass, field

import numpy as np

from .errors import FitError
from .metarig import heel_pivots
from .transforms import transform_points

# Blender removes bones shorter than this when it leaves edit mode (armature_from_edit), in armature units.
MIN_BONE_LENGTH = 1e-6

# Where the meshes are already weighted to the armature, a deform bone whose vertex group adds up to less than one
# vertex's worth is a helper weighted by a trace (a floor root): fitted, it draws the rig towards it (the
# Stegosaurus's floor root, between its legs: 1.78% -> 8.16% of the diagonal, docs/accuracy.md). Its parent carries it.
HELPER_WEIGHT = 1.0


@dataclass
class ArmatureBones:
    """The rest pose of an armature, bones in the armature's order.

    heads, tails: #B by 3 in armature space; matrix: armature object to world."""

    names: list
    parents: list          # parent's name or None
    heads: np.ndarray
    tails: np.ndarray
    connected: list
    deform: list
    selected: list
    matrix: np.ndarray
    group_weights: dict = field(default_factory=dict)  # bone name -> its vertex group's weights summed over the
                                                       # meshes (bones without a group are absent)
    rigify_types: dict = field(default_factory=dict)  # bone name -> its Rigify rig type, for the bones that start
                                                      # a rig of a Rigify metarig (absent for other armatures)
    rigify_generated: bool = False  # the rig Rigify generated from a metarig (its bones are driven by its controls)

    def is_metarig(self):
        return bool(self.rigify_types)

    def helpers(self):
        """The deform bones that 'DEFORM' leaves out: their groups add up to less than HELPER_WEIGHT, where some
        deform bone's add up to that much (the meshes are weighted to this armature)."""
        deform = [name for name, d in zip(self.names, self.deform) if d]
        if not any(self.group_weights.get(name, 0) >= HELPER_WEIGHT for name in deform):
            return []
        return [name for name in deform if self.group_weights.get(name, HELPER_WEIGHT) < HELPER_WEIGHT]

    def left_out_notes(self, which, moving):
        """Report lines naming the deform bones that 'DEFORM' leaves out ('SELECTED' is the user's own choice)."""
        if which != "DEFORM":
            return []
        notes = []
        if self.helpers():
            left_out = "not fitted (they follow their parents)" if moving else "given no group"
            notes.append(f"{left_out}, weighted by less than one vertex's worth: {', '.join(self.helpers())}")
        if heel_pivots(self):
            notes.append(f"not fitted, Rigify's heel pivots (they follow their feet): {', '.join(heel_pivots(self))}")
        return notes

    def fit_flags(self, which):
        """Which bones the user asks to fit: every bone but the helpers ('DEFORM') or the selected ones
        ('SELECTED'). The engine fits a bone only if it is also a deform bone of non-zero length."""
        if which == "DEFORM":
            left_out = set(self.helpers()) | set(heel_pivots(self))
            return [name not in left_out for name in self.names]
        if which == "SELECTED":
            return list(self.selected)
        raise FitError(f"unknown bone choice '{which}'")

    def engine_bones(self, which):
        """The bone list of graphcvt.fit_bones, heads and tails in world space.

        @throws FitError when no bone would be fitted"""
        fit = self.fit_flags(which)
        if not any(f and d for f, d in zip(fit, self.deform)):
            if which == "SELECTED":
                raise FitError("no bones to fit: select deform bones of the armature (or fit all deform bones)")
            raise FitError("no bones to fit: the armature has no deform bones")
        heads = transform_points(self.matrix, self.heads)
        tails = transform_points(self.matrix, self.tails)
        return [{"name": name, "parent": parent, "head": [float(c) for c in head],
                 "tail": [float(c) for c in tail], "connected": bool(connected), "deform": bool(deform),
                 "fit": bool(f)}
                for name, parent, head, tail, connected, deform, f
                in zip(self.names, self.parents, heads, tails, self.connected, self.deform, fit)]

    def local_ends(self, fitted):
        """New heads and tails in armature space from the engine's {name: (head, tail)} in world space.

        @throws FitError for a missing bone, a non-finite end, or a bone Blender would delete as too short"""
        missing = [name for name in self.names if name not in fitted]
        if missing:
            raise FitError(f"the engine returned no position for bone '{missing[0]}'")
        world = np.array([[fitted[name][0], fitted[name][1]] for name in self.names], dtype=np.float64)
        if not np.isfinite(world).all():
            bad = self.names[int(np.argwhere(~np.isfinite(world))[0][0])]
            raise FitError(f"the engine returned a non-finite position for bone '{bad}'")
        inverse = np.linalg.inv(np.asarray(self.matrix, dtype=np.float64))
        heads = transform_points(inverse, world[:, 0])
        tails = transform_points(inverse, world[:, 1])
        lengths = np.linalg.norm(tails - heads, axis=1)
        if (lengths < MIN_BONE_LENGTH).any():
            short = self.names[int(np.argmin(lengths))]
            raise FitError(f"the fit shrank bone '{short}' to zero length")
        return heads, tails
