# SPDX-License-Identifier: GPL-3.0-or-later
"""The fit options as Blender properties, defined once for the operator and the panel's scene settings."""

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, StringProperty

from ..core.options import FitOptions

_defaults = FitOptions()


_METHODS = (
    ("CENTRING", "Centre, Keep Shape",
     "Centre the bones in the mesh's cross-sections; the armature keeps its proportions and may turn at its joints"),
    ("PAPER", "CVT Energy",
     "Minimise the paper's segment CVT energy with its regularisation (Gamma, Keep Rig Shape)"))
_BONE_CHOICES = (
    ("DEFORM", "Deform Bones", "Fit every deform bone but helpers, which follow their parents: an FBX leaf bone "
                               "('..._end'), and where the meshes are already weighted to the armature, a bone "
                               "whose group holds less than one vertex's worth"),
    ("SELECTED", "Selected Bones", "Fit the selected bones; the other deform bones stay where they are (but the "
                                   "ends they share with selected ones) and are weighted with them"))
_ALIGN_CHOICES = (
    ("AUTO", "Auto", "An armature clearly off the meshes (under 0.6 or over 1.6 times their size, or its middle a "
                     "quarter of their size from theirs, as one added at the origin at its own size) is first "
                     "placed on their bounding box; one that faces across them is aligned; one placed on the "
                     "character stays as it is"),
    ("ON", "On", "Always"),
    ("OFF", "Off", "Never: an armature more than a mesh size away, or over ten times the meshes' size, is refused"))
_KEEP_POSE_CHOICES = (
    ("AUTO", "Auto", "Hold the pose of an armature the meshes are already bound and weighted to (it was made for "
                     "them, and Align First's Auto then moves it into them as a whole first); let a template's limbs "
                     "turn"),
    ("ON", "On", "Hold the pose: for a rig that already stands as the character does"),
    ("OFF", "Off", "Let the limbs turn into the character's pose: for a template in another pose"))
_SEGMENTATIONS = (
    ("AUTOMATIC", "Automatic",
     "Bone Heat up to 150,000 vertices, Nearest Sample above (where bone heat's solver needs gigabytes)"),
    ("HEAT", "Bone Heat",
     "Each vertex to the bone whose heat, diffused over the surface, is largest there (as Automatic Weights, but "
     "every vertex gets a bone, on any soup)"),
    ("CELLS", "Nearest Sample",
     "Each vertex to the bone of its nearest sample: the fit's own Voronoi cells, faster on huge meshes"))

# FitOptions field -> (property type, label, settings); the default always comes from core.options.FitOptions.
_OPTIONS = {
    "move_bones": (BoolProperty, "Move Bones", dict(
        description="Fit the bones into the meshes. Off: keep them where they are and only weight the meshes to "
                    "them, in place of Automatic Weights (e.g. for the rig Rigify generated from a fitted "
                    "metarig)")),
    "model": (EnumProperty, "Method", dict(items=_METHODS)),
    "keep_pose": (EnumProperty, "Keep Pose", dict(
        items=_KEEP_POSE_CHOICES,
        description="Centre, Keep Shape: hold the armature's pose as a whole (Pose Weight), or let its limbs turn "
                    "to meet the meshes (a template such as a metarig)")),
    "pose_weight": (FloatProperty, "Pose Weight", dict(
        min=0.0, soft_max=10.0, step=10, precision=2,
        description="How firmly Keep Pose holds the armature's pose as a whole")),
    "align": (EnumProperty, "Align First", dict(
        items=_ALIGN_CHOICES,
        description="First move the armature as a whole (one scale and a translation, or axis scales for CVT "
                    "Energy) to fit the meshes: for an armature that starts far off or at the wrong size. One "
                    "whose left-right axis is the meshes' front-back axis is first turned a quarter about Z, "
                    "its toes to where the feet point")),
    "mirror": (BoolProperty, "Mirror", dict(
        description="Where the meshes are their own mirror image across the x, y or z plane through their middle, "
                    "make the fitted armature symmetric too: each bone and its other side (Arm.L and Arm.R) "
                    "averaged, bones on the middle put onto it")),
    "cell_reach": (FloatProperty, "Cell Reach", dict(
        min=0.0, soft_max=0.1, step=0.1, precision=3,
        description="Centre, Keep Shape: how far across each bone its part of the body reaches, as a fraction of "
                    "the meshes' size: each bone is centred in its own limb, not drawn into the body beyond it. "
                    "0 uses whole cells")),
    "gamma": (FloatProperty, "Gamma", dict(
        min=0.0, soft_max=0.2, step=0.1, precision=3,
        description="Weight of the regularisation that keeps each joint near the mean of its neighbours")),
    "keep_shape": (BoolProperty, "Keep Rig Shape", dict(
        description="Regularise towards the armature's own angles at its joints instead of straightening its "
                    "chains")),
    "sampling": (FloatProperty, "Sampling", dict(
        min=0.001, max=0.5, step=0.1, precision=3,
        description="Distance between samples along the bones, as a fraction of the meshes' bounding box "
                    "diagonal")),
    "bones": (EnumProperty, "Bones", dict(items=_BONE_CHOICES)),
    "write_groups": (BoolProperty, "Vertex Groups", dict(
        description="Give each fitted bone a vertex group of the vertices it moves")),
    "smooth_weights": (BoolProperty, "Smooth Weights", dict(
        description="Blend up to four bones per vertex with the bone heat's weights, as Automatic Weights does; "
                    "off: each vertex wholly to its own bone (weight 1.0)")),
    "segmentation": (EnumProperty, "Groups From", dict(items=_SEGMENTATIONS)),
    "group_prefix": (StringProperty, "Group Prefix", dict(
        description='Put this before each group name, e.g. "DEF-" for a Rigify metarig that will be generated')),
    "bind": (BoolProperty, "Bind", dict(
        description="Add an Armature modifier and parent the meshes to the armature")),
    "keep_other_groups": (BoolProperty, "Keep Other Groups", dict(
        description="Keep vertex groups whose names are not fitted bones")),
}


def fit_properties():
    """Annotations for a class that holds the options of core.options.FitOptions (same names)."""
    return {field: kind(name=label, default=getattr(_defaults, field), **settings)
            for field, (kind, label, settings) in _OPTIONS.items()}


class CVTFitSettings(bpy.types.PropertyGroup):
    """The panel's options, kept with the scene."""
    __annotations__ = fit_properties()


# The options that only mean something when groups are written, for the paper's energy, for the centring fit, when
# the bones move
_GROUP_OPTIONS = {"smooth_weights", "segmentation", "group_prefix", "keep_other_groups"}
_PAPER_OPTIONS = {"gamma", "keep_shape"}
_CENTRING_OPTIONS = {"keep_pose", "pose_weight", "cell_reach"}
_MOVING_OPTIONS = {"model", "keep_pose", "pose_weight", "align", "mirror", "cell_reach", "gamma", "keep_shape"}


def draw_options(layout, owner):
    layout.use_property_split = True
    layout.use_property_decorate = False
    for name in FitOptions.names():
        row = layout.row()
        row.prop(owner, name)
        row.enabled = (owner.write_groups or name not in _GROUP_OPTIONS) and \
            (owner.move_bones or name not in _MOVING_OPTIONS) and \
            (owner.model == 'PAPER' or name not in _PAPER_OPTIONS) and \
            (owner.model == 'CENTRING' or name not in _CENTRING_OPTIONS) and \
            (owner.keep_pose != 'OFF' or name != "pose_weight")
