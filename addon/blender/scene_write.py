# SPDX-License-Identifier: GPL-3.0-or-later
"""Writing a fit into the scene: the armature's new rest pose, vertex groups, the Armature modifier and the
parent. Everything written here was computed and checked before (pipeline.apply)."""

import numpy as np

from .modes import editing


def bone_children(armature):
    """The objects parented to one of the armature's bones (a prop in a hand, a mesh that follows one bone)."""
    return [obj for obj in armature.children if obj.parent_type == 'BONE']


def keep_in_world(context, worlds):
    """Put each object back where it was in the world ([(obj, matrix_world)]) by its parent inverse, its own
    transform kept: a bone's child follows the bone's rest pose, and the fit moves bones into meshes that stay."""
    context.view_layer.update()
    for obj, world in worlds:
        basis = obj.matrix_basis.copy()
        obj.matrix_parent_inverse = obj.matrix_parent_inverse @ basis @ obj.matrix_world.inverted() @ world @ \
            basis.inverted()


def write_rest_pose(context, armature, names, heads, tails, record=None):
    """Set each edit bone's head and tail (armature space) and turn its roll so that its Z axis stays as close
    as possible to the old one. Names, parents, connection flags, constraints, custom properties, collections
    and Rigify settings are not touched.

    Objects parented to a bone stay where they are in the world.

    @param record called with [(name, head, tail, roll)] of the bones as they were, before any is changed"""
    worlds = [(obj, obj.matrix_world.copy()) for obj in bone_children(armature)]
    with editing(context, armature) as edit_bones:
        bones = [edit_bones[name] for name in names]
        if record is not None:
            record([(bone.name, bone.head.copy(), bone.tail.copy(), bone.roll) for bone in bones])
        z_axes = [bone.z_axis.copy() for bone in bones]
        # Setting a connected bone's head also sets its parent's tail (and the other way round); the engine
        # gives both the same joint, so the order does not matter. Rolls last, once every end is final.
        for bone, head, tail in zip(bones, heads, tails):
            bone.head = [float(c) for c in head]
            bone.tail = [float(c) for c in tail]
        for bone, z_axis in zip(bones, z_axes):
            bone.align_roll(z_axis)
    keep_in_world(context, worlds)


def write_vertex_groups(obj, members, keep_other_groups):
    """@param members [(group name, vertex indices, weights)]: each vertex in its own bone's group at least.
    Groups of those names are emptied and refilled (their index and lock stay), groups of other names are kept
    or removed. Weights are written to 1/1000, one call per distinct value."""
    names = {name for name, _, _ in members}
    groups = obj.vertex_groups
    if not keep_other_groups:
        for group in [group for group in groups if group.name not in names]:
            groups.remove(group)
    everyone = list(range(len(obj.data.vertices)))
    for name, indices, weights in members:
        group = groups.get(name)
        if group is None:
            group = groups.new(name=name)
        else:
            group.remove(everyone)
        rounded = np.round(weights, 3)
        for value in np.unique(rounded):
            group.add(indices[rounded == value].tolist(), float(value), 'REPLACE')


def follows_armature(obj, armature):
    """Parented with 'ARMATURE' (the old way to deform) or to one of its bones: already follows the rig."""
    return obj.parent == armature and obj.parent_type in {'ARMATURE', 'BONE'}


def bind(obj, armature):
    """An Armature modifier on the armature (unless one is there), and the armature as parent, keeping the
    object where it is in the world."""
    if follows_armature(obj, armature):
        return
    if not any(modifier.type == 'ARMATURE' and modifier.object == armature for modifier in obj.modifiers):
        # modifiers.new puts a deform modifier before the generative ones, as the Add Modifier menu does.
        modifier = obj.modifiers.new(name=armature.name, type='ARMATURE')
        modifier.object = armature
    if obj.parent != armature:
        world = obj.matrix_world.copy()
        obj.parent = armature
        obj.parent_type = 'OBJECT'
        obj.matrix_parent_inverse = armature.matrix_world.inverted()
        obj.matrix_world = world
