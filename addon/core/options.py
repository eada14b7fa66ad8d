# SPDX-License-Identifier: GPL-3.0-or-later
"""The user's choices for one fit, with their defaults (the operator, the panel and batch.py share them)."""

from dataclasses import dataclass, fields

BONE_CHOICES = ("DEFORM", "SELECTED")
MODEL_CHOICES = ("CENTRING", "PAPER")  # graphcvt.fit_bones' model, upper case as Blender enums are
KEEP_POSE_CHOICES = ("AUTO", "ON", "OFF")
MAX_ROUNDS = 8            # re-sampling rounds (paper 4.1), fit_bones' default
MAX_ITERATIONS = 200      # L-BFGS iterations per round, fit_bones' default


@dataclass
class FitOptions:
    move_bones: bool = True        # fit the bones; off: keep them and only write the vertex groups (weights only)
    model: str = "CENTRING"        # CENTRING: centre the bones, keep the rig's shape; PAPER: the paper's energy
    keep_pose: str = "AUTO"        # CENTRING: ON holds the armature's pose as a whole (by pose_weight), OFF lets its
                                   # limbs turn; AUTO holds it where the meshes are weighted to it (core.weighted_rig)
    pose_weight: float = 1.0       # CENTRING: how firmly Keep Pose holds the pose (the centring fit's nu)
    align: str = "AUTO"            # first move the armature as a whole into the meshes: ON, OFF, or AUTO where it
                                   # stands clearly off them (core.auto_align)
    mirror: bool = True            # make the fit symmetric where the meshes are their own mirror image
    cell_reach: float = 0.03       # CENTRING: cut each bone's cells to this far across it (fraction of the size;
                                   # 0: whole cells)
    gamma: float = 0.02            # PAPER: regularisation weight (paper Eq. 6)
    keep_shape: bool = False       # regularise towards the rig's own joint angles (keep_rest_shape, docs/math.md)
    sampling: float = 0.02         # sampling interval h as a fraction of the bbox diagonal (paper 4.1)
    bones: str = "DEFORM"          # DEFORM: every deform bone; SELECTED: the selected deform bones
    write_groups: bool = True      # one vertex group per fitted bone
    smooth_weights: bool = True    # the heat's weights (up to four bones per vertex); off: 1.0 for its own bone
    segmentation: str = "AUTOMATIC"  # HEAT: bone heat over the surface; CELLS: the bone of the nearest sample;
                                     # AUTOMATIC: heat up to 150k vertices, CELLS above
    group_prefix: str = ""         # "DEF-" for a Rigify metarig that will be generated
    bind: bool = True              # Armature modifier + parent
    keep_other_groups: bool = True  # groups whose names are not fitted bones' stay

    @classmethod
    def names(cls):
        return tuple(field.name for field in fields(cls))

    @classmethod
    def from_object(cls, owner):
        """Read the options from anything with attributes of the same names (an operator, a PropertyGroup)."""
        return cls(**{name: getattr(owner, name) for name in cls.names()})

    def held_pose_weight(self):
        """The centring fit's pose weight: pose_weight where Keep Pose is ON, else 0 (AUTO must be chosen first:
        core.weighted_rig)."""
        if self.keep_pose not in KEEP_POSE_CHOICES:
            raise ValueError(f"Keep Pose must be one of {', '.join(KEEP_POSE_CHOICES)}, not {self.keep_pose!r}")
        if self.keep_pose == "AUTO":
            raise ValueError("Keep Pose's Auto is chosen with the scene (core.weighted_rig) before the fit")
        return float(self.pose_weight) if self.keep_pose == "ON" else 0.0

    def engine_arguments(self):
        """Keyword arguments of graphcvt.fit_bones that these options set (align is chosen with the scene:
        core.auto_align)."""
        return {"move_joints": bool(self.move_bones), "model": self.model.lower(),
                "segmentation": self.segmentation.lower(), "pose_weight": self.held_pose_weight(),
                "mirror": bool(self.mirror), "cell_reach": float(self.cell_reach), "gamma": float(self.gamma),
                "keep_rest_shape": bool(self.keep_shape), "h": None, "h_fraction": float(self.sampling),
                "max_rounds": MAX_ROUNDS, "max_iterations": MAX_ITERATIONS}
