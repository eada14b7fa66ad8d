# SPDX-License-Identifier: GPL-3.0-or-later
"""core.metarig: what a fit leaves out and writes on a Rigify metarig."""

import numpy as np
import pytest

from addon_source import module

bones_module = module("core.bones")
errors = module("core.errors")
metarig = module("core.metarig")
options = module("core.options")


def leg(rigify_types, heel_children=False):
    """A Rigify-like leg: thigh -> shin -> foot -> toe (connected) and the heel, an unconnected child of the foot."""
    names = ["thigh", "shin", "foot", "toe", "heel"] + (["spur"] if heel_children else [])
    parents = [None, "thigh", "shin", "foot", "foot"] + (["heel"] if heel_children else [])
    count = len(names)
    return bones_module.ArmatureBones(
        names=names, parents=parents, heads=np.zeros((count, 3)), tails=np.ones((count, 3)),
        connected=[False, True, True, True, False] + ([False] if heel_children else []), deform=[True] * count,
        selected=[True] * count, matrix=np.eye(4), rigify_types=rigify_types)


def test_deform_leaves_out_rigify_heel_pivots_of_leg_rigs_only():
    """Rigify's leg rig takes the foot's unconnected leaf child as its heel pivot (rigify/rigs/limbs/leg.py): the
    defaults leave it out, the user's selection does not; another rig type, a heel with children of its own, or an
    armature that is no metarig has none."""
    armature = leg({"thigh": "limbs.leg"})
    assert armature.is_metarig() and metarig.heel_pivots(armature) == ["heel"]
    assert [b["fit"] for b in armature.engine_bones("DEFORM")] == [True, True, True, True, False]
    assert all(b["fit"] for b in armature.engine_bones("SELECTED"))
    assert metarig.heel_pivots(leg({"thigh": "limbs.paw"})) == []
    assert metarig.heel_pivots(leg({"thigh": "limbs.leg"}, heel_children=True)) == []
    plain = leg({})
    assert not plain.is_metarig() and metarig.heel_pivots(plain) == []
    assert all(b["fit"] for b in plain.engine_bones("DEFORM"))


def test_on_a_metarig_only_the_bones_are_written_unless_the_groups_are_named():
    armature, plain = leg({"thigh": "limbs.leg"}), leg({})
    defaults = options.FitOptions()
    used, notes = metarig.metarig_options("metarig", armature, defaults)
    assert (used.write_groups, used.bind, used.move_bones) == (False, False, True) and len(notes) == 2
    used, notes = metarig.metarig_options("metarig", armature, options.FitOptions(group_prefix="DEF-", bind=False))
    assert used.write_groups and used.group_prefix == "DEF-" and not used.bind and notes == []
    assert metarig.metarig_options("rig", plain, defaults) == (defaults, [])
    with pytest.raises(errors.FitError, match="'metarig' is a Rigify metarig: generate its rig"):
        metarig.metarig_options("metarig", armature, options.FitOptions(move_bones=False))


def test_the_report_names_the_heel_pivots_left_out():
    assert leg({"thigh": "limbs.leg"}).left_out_notes("DEFORM", True) == \
        ["not fitted, Rigify's heel pivots (they follow their feet): heel"]
