# SPDX-License-Identifier: GPL-3.0-or-later
"""Vertex groups from the segmentation: every vertex goes to its bones, with the weights the engine gives them."""

import numpy as np

from .errors import FitError


# Blender's vertex group names hold 63 bytes (MAX_VGROUP_NAME, UTF-8); a longer one is cut, and then renamed
# '....001' where the cut names clash, so that groups and bones would no longer match by name.
MAX_GROUP_NAME_BYTES = 63


def group_names(bone_names, prefix):
    """@throws FitError for a name Blender would cut"""
    names = [prefix + name for name in bone_names]
    for name in names:
        if len(name.encode("utf-8")) > MAX_GROUP_NAME_BYTES:
            raise FitError(f"vertex group name '{name}' is longer than Blender's {MAX_GROUP_NAME_BYTES} bytes, and "
                           "would not match its bone: shorten the bone's name"
                           + (" or the Group Prefix" if prefix else ""))
    return names


def group_members(groups, weights, bone_names, prefix=""):
    """@param groups  #V by k, per vertex its bones (index into bone_names), -1 for an unused slot; the first slot
                      is the vertex's own bone and is always used (a vector of labels is k = 1)
    @param weights  #V by k, the weight of each slot
    @return [(group name, vertex indices, weights)] for every fitted bone in bone_names' order, empty groups
            included, so that each vertex is in its own bone's group"""
    groups = np.asarray(groups, dtype=np.int64)
    groups = groups.reshape(len(groups), -1)
    weights = np.asarray(weights, dtype=np.float64).reshape(groups.shape)
    used = groups >= 0
    bad = (groups >= len(bone_names)) | (groups < -1) | (~used & (np.arange(groups.shape[1]) == 0))
    if bad.any():
        vertex, slot = np.argwhere(bad)[0]
        raise FitError(f"the engine labelled vertex {int(vertex)} with bone {int(groups[vertex, slot])}, "
                       f"but fitted {len(bone_names)} bones")
    rows, slots = np.nonzero(used)
    bones, values = groups[rows, slots], weights[rows, slots]
    order = np.lexsort((rows, bones))  # by bone, then vertex
    bounds = np.searchsorted(bones[order], np.arange(len(bone_names) + 1))
    return [(name, rows[order[bounds[i]:bounds[i + 1]]], values[order[bounds[i]:bounds[i + 1]]])
            for i, name in enumerate(group_names(bone_names, prefix))]


def same_members(a, b):
    """Whether two objects' members (group_members) write the same weights, as written (to 1/1000)."""
    def written(members):
        return {name: dict(zip(indices.tolist(), np.round(weights, 3).tolist())) for name, indices, weights in members}
    return written(a) == written(b)


def check_shared_data(object_names, data_names, members):
    """Objects that share one mesh share its vertex groups: each writes over the other's (linked duplicates, a left
    and a right shoe from one mesh). Where their members differ, that would leave one of them on the other's bones.

    @throws FitError naming the first two such objects, the mesh and what to do"""
    first = {}
    for name, data, obj_members in zip(object_names, data_names, members):
        if data not in first:
            first[data] = (name, obj_members)
        elif not same_members(first[data][1], obj_members):
            raise FitError(f"meshes '{first[data][0]}' and '{name}' share the mesh data '{data}', which holds one set "
                           f"of vertex groups, but need different ones: make them single user first (Object > "
                           f"Relations > Make Single User > Object & Data)")
