# SPDX-License-Identifier: GPL-3.0-or-later
"""Vertex groups from the segmentation: every vertex goes to its bones, with the weights the engine gives them."""

import numpy as np

from .errors import FitError


def group_names(bone_names, prefix):
    return [prefix + name for name in bone_names]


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
