# SPDX-License-Identifier: GPL-3.0-or-later
"""The fit options as Blender properties, defined once for the operator and the panel's scene settings."""

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, StringProperty

from ..core.options import FitOptions

_defaults = FitOptions()


def fit_properties():
    """Annotations for a class that holds the options of core.options.FitOptions (same names)."""
    return {
        "model": EnumProperty(
            name="Method", default=_defaults.model,
            items=(("CENTRING", "Centre, Keep Shape",
                    "Centre the bones in the mesh's cross-sections; the armature keeps its proportions and may turn "
                    "at its joints"),
                   ("PAPER", "CVT Energy",
                    "Minimise the paper's segment CVT energy with its regularisation (Gamma, Keep Rig Shape)"))),
        "pose_weight": FloatProperty(
            name="Keep Pose", default=_defaults.pose_weight, min=0.0, soft_max=10.0, step=10, precision=2,
            description="How firmly the armature keeps its pose as a whole: 0 lets its limbs turn to meet the mesh "
                        "(a template such as a metarig); 1 for a rig that already stands as the character does"),
        "align": BoolProperty(
            name="Align First", default=_defaults.align,
            description="First move the armature as a whole (one scale and a translation, or axis scales for CVT "
                        "Energy) to fit the meshes: for an armature that starts far off or at the wrong size"),
        "gamma": FloatProperty(
            name="Gamma", default=_defaults.gamma, min=0.0, soft_max=0.2, step=0.1, precision=3,
            description="Weight of the regularisation that keeps each joint near the mean of its neighbours"),
        "keep_shape": BoolProperty(
            name="Keep Rig Shape", default=_defaults.keep_shape,
            description="Regularise towards the armature's own angles at its joints instead of straightening "
                        "its chains"),
        "sampling": FloatProperty(
            name="Sampling", default=_defaults.sampling, min=0.001, max=0.5, step=0.1, precision=3,
            description="Distance between samples along the bones, as a fraction of the meshes' bounding box "
                        "diagonal"),
        "bones": EnumProperty(
            name="Bones", default=_defaults.bones,
            items=(("DEFORM", "Deform Bones", "Fit every deform bone"),
                   ("SELECTED", "Selected Bones",
                    "Fit the selected deform bones; the others follow their nearest fitted parent"))),
        "write_groups": BoolProperty(
            name="Vertex Groups", default=_defaults.write_groups,
            description="Give each fitted bone a vertex group of the vertices it moves"),
        "smooth_weights": BoolProperty(
            name="Smooth Weights", default=_defaults.smooth_weights,
            description="Blend up to four bones per vertex with the bone heat's weights, as Automatic Weights "
                        "does; off: each vertex wholly to its own bone (weight 1.0)"),
        "segmentation": EnumProperty(
            name="Groups From", default=_defaults.segmentation,
            items=(("AUTOMATIC", "Automatic",
                    "Bone Heat up to 150,000 vertices, Nearest Sample above (where bone heat's solver needs "
                    "gigabytes)"),
                   ("HEAT", "Bone Heat",
                    "Each vertex to the bone whose heat, diffused over the surface, is largest there (as Automatic "
                    "Weights, but every vertex gets a bone, on any soup)"),
                   ("CELLS", "Nearest Sample",
                    "Each vertex to the bone of its nearest sample: the fit's own Voronoi cells, faster on huge "
                    "meshes"))),
        "group_prefix": StringProperty(
            name="Group Prefix", default=_defaults.group_prefix,
            description='Put this before each group name, e.g. "DEF-" for a Rigify metarig that will be '
                        "generated"),
        "bind": BoolProperty(
            name="Bind", default=_defaults.bind,
            description="Add an Armature modifier and parent the meshes to the armature"),
        "keep_other_groups": BoolProperty(
            name="Keep Other Groups", default=_defaults.keep_other_groups,
            description="Keep vertex groups whose names are not fitted bones"),
    }


class CVTFitSettings(bpy.types.PropertyGroup):
    """The panel's options, kept with the scene."""
    __annotations__ = fit_properties()


_GROUP_OPTIONS = {"smooth_weights", "segmentation", "group_prefix", "keep_other_groups"}  # only mean something when groups are written
_PAPER_OPTIONS = {"gamma", "keep_shape"}  # only mean something for the paper's energy
_CENTRING_OPTIONS = {"pose_weight"}  # only for the centring fit


def draw_options(layout, owner):
    layout.use_property_split = True
    layout.use_property_decorate = False
    for name in FitOptions.names():
        row = layout.row()
        row.prop(owner, name)
        row.enabled = (owner.write_groups or name not in _GROUP_OPTIONS) and \
            (owner.model == 'PAPER' or name not in _PAPER_OPTIONS) and \
            (owner.model == 'CENTRING' or name not in _CENTRING_OPTIONS)
