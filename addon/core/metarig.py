# SPDX-License-Identifier: GPL-3.0-or-later
"""What a fit writes on a Rigify metarig. Its bones are not the deform bones of the rig it generates (DEF-..., the
upper arms and legs split into two segments each): groups named for them, or meshes bound to the metarig, deform
nothing once the rig is generated. So on a metarig the fit writes the bones alone, unless Group Prefix names the
groups, and never binds; the generated rig is then weighted with Move Bones off."""

from dataclasses import replace

from .errors import FitError

# Rigify's leg rig (rigify/rigs/limbs/leg.py, find_org_bones) takes the foot's first child that is unconnected,
# has no children and starts no rig of its own as the heel's pivot marker (heel.02): a foot-roll pivot laid across
# the back of the foot on the floor, not a bone that deforms. Fitted, it would be centred in the heel.
RIGIFY_LEG = "limbs.leg"


def metarig_options(name, bones, options):
    """@param bones core.bones.ArmatureBones of the armature named `name`
    @return (the options to use, notes for the report)
    @throws FitError when only groups are asked of a metarig"""
    if not bones.is_metarig():
        return options, []
    if not options.move_bones:
        raise FitError(f"'{name}' is a Rigify metarig: generate its rig, then weight the meshes to that rig "
                       f"(Move Bones off)")
    notes = []
    if options.write_groups and not options.group_prefix:
        notes.append("Rigify metarig: no vertex groups written (its bones do not deform); generate the rig, then "
                     "fit the generated rig with Move Bones off to weight the meshes to its DEF- bones")
        options = replace(options, write_groups=False)
    if options.bind:
        notes.append("Rigify metarig: the meshes were not bound to it (bind the rig it generates)")
        options = replace(options, bind=False)
    return options, notes


def heel_pivots(bones):
    """A Rigify metarig's heel pivot markers (RIGIFY_LEG), which 'DEFORM' leaves out: they follow their foot.

    @param bones core.bones.ArmatureBones"""
    children = {name: [] for name in bones.names}
    for name, parent in zip(bones.names, bones.parents):
        if parent is not None:
            children[parent].append(name)
    connected = dict(zip(bones.names, bones.connected))
    found = []
    for base, kind in bones.rigify_types.items():
        if kind != RIGIFY_LEG or base not in children:
            continue
        chain = [base]  # thigh, shin, foot: the base and its single connected children (Rigify's chain)
        while len(chain) < 3:
            following = [child for child in children[chain[-1]] if connected[child]]
            if len(following) != 1:
                break
            chain.append(following[0])
        if len(chain) == 3:
            found += [child for child in children[chain[2]] if not connected[child] and not children[child]
                      and child not in bones.rigify_types][:1]
    return found
