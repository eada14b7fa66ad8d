# SPDX-License-Identifier: GPL-3.0-or-later
"""Auto's choices for an armature the meshes are already bound and weighted to. Such a rig was made for these
meshes: it stands as the character does, only not where or at the size the meshes now are (the mesh edited, the rig
moved). Keep Pose's Auto then holds its pose as a whole, and Align First's Auto moves it into them as a whole first.
A template (a metarig, another character's rig) is not bound to them, even where their groups bear its bones' names
(a copy of the rig with its arms lowered, held in its pose, ended 8.2% of the diagonal off instead of 1.7%): its
limbs may turn, and it is placed only where it stands clearly off them (core.auto_align).

Measured (docs/accuracy.md, "The add-on's defaults"): the 76 characters' own rigs, scaled by 0.85 and jittered,
end at 2.42% of the diagonal with their limbs free to turn and no Align First, and at 1.86% held and aligned. In
Blender (the Chick, the Horse and Male_Casual, their rigs scaled by 0.8 and moved by 5% of the diagonal, their FBX
leaf bones, pole targets and roots following): 2.39%, 5.06% and 1.60% against 0.30%, 1.65% and 0.58%."""

from dataclasses import replace

from .errors import FitError
from .options import KEEP_POSE_CHOICES


def weighted_rig_options(name, bones, options):
    """@param bones core.bones.ArmatureBones of the armature named `name`, options core.options.FitOptions
    @return (the options with Keep Pose's Auto chosen, notes for the report, and where Align First's Auto takes
            Align First (after any placement of its own, core.auto_align) the report's note for it, else None)
    @throws FitError for a Keep Pose that is none of KEEP_POSE_CHOICES"""
    if options.keep_pose not in KEEP_POSE_CHOICES:
        raise FitError(f"Keep Pose must be one of {', '.join(KEEP_POSE_CHOICES)}, not {options.keep_pose!r}")
    # Only the centring fit holds a pose, and with weight 0 it holds nothing.
    held = (options.move_bones and options.model == "CENTRING" and options.pose_weight > 0 and bones.bound
            and bones.weighted())
    notes = []
    if options.keep_pose == "AUTO":
        options = replace(options, keep_pose="ON" if held else "OFF")
        if held:
            notes.append(f"Keep Pose (Auto): the meshes are bound and weighted to '{name}', so it stands as the "
                         f"character does: its pose was held as a whole")
    # Selected Bones keeps the others where they are, and a rig with fixed joints is not moved as a whole
    align_note = None
    if held and options.keep_pose == "ON" and options.align == "AUTO" and options.bones == "DEFORM":
        align_note = (f"Align First (Auto): the meshes are bound and weighted to '{name}': it was moved into them as "
                      f"a whole first")
    return options, notes, align_note
