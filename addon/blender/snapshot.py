# SPDX-License-Identifier: GPL-3.0-or-later
"""What a fit may change, recorded before it writes, so that a failure while writing leaves the scene as it was:
bones (head, tail, roll), vertex groups and their weights, modifiers, parents, and the parent inverse of the
objects parented to a bone (scene_write.keep_in_world)."""

from collections import defaultdict

from .modes import editing
from .scene_write import bone_children


class MeshState:
    def __init__(self, obj):
        self.obj = obj
        self.groups = [(group.name, group.lock_weight) for group in obj.vertex_groups]
        self.active_group = obj.vertex_groups.active_index
        self.weights = [defaultdict(list) for _ in self.groups]  # per group: weight -> vertex indices
        for vertex in obj.data.vertices:
            for element in vertex.groups:
                self.weights[element.group][element.weight].append(vertex.index)
        self.modifiers = [modifier.name for modifier in obj.modifiers]
        self.parent = (obj.parent, obj.parent_type, obj.parent_bone, obj.matrix_parent_inverse.copy(),
                       obj.matrix_basis.copy())

    def restore(self):
        obj = self.obj
        for modifier in [m for m in obj.modifiers if m.name not in self.modifiers]:
            obj.modifiers.remove(modifier)
        parent, parent_type, parent_bone, parent_inverse, basis = self.parent
        obj.parent = parent
        obj.parent_type = parent_type
        obj.parent_bone = parent_bone
        obj.matrix_parent_inverse = parent_inverse
        obj.matrix_basis = basis
        obj.vertex_groups.clear()
        for (name, lock), weights in zip(self.groups, self.weights):
            group = obj.vertex_groups.new(name=name)
            for weight, indices in weights.items():
                group.add(indices, weight, 'REPLACE')
            group.lock_weight = lock
        if self.groups:
            obj.vertex_groups.active_index = self.active_group


class Snapshot:
    def __init__(self, armature, meshes):
        self.armature = armature
        self.meshes = [MeshState(obj) for obj in meshes]
        self.bone_children = [(obj, obj.matrix_parent_inverse.copy()) for obj in bone_children(armature)]
        self.bones = None  # filled by scene_write.write_rest_pose(record=...) inside its edit session

    def record_bones(self, bones):
        self.bones = bones

    def restore(self, context):
        for obj, parent_inverse in self.bone_children:
            obj.matrix_parent_inverse = parent_inverse
        for state in self.meshes:
            state.restore()
        if self.bones is not None:
            with editing(context, self.armature) as edit_bones:
                for name, head, tail, roll in self.bones:
                    bone = edit_bones[name]
                    bone.head = head
                    bone.tail = tail
                    bone.roll = roll
