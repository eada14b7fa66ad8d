# SPDX-License-Identifier: GPL-3.0-or-later
"""Vertex groups from the segmentation: every vertex goes to the bone whose Voronoi cells hold it."""

import numpy as np

from .errors import FitError


def group_names(bone_names, prefix):
    return [prefix + name for name in bone_names]


def group_members(labels, bone_names, prefix=""):
    """@param labels #V, index into bone_names for each vertex of one object
    @return [(group name, vertex indices)] for every fitted bone in bone_names' order, empty groups included,
            so that each vertex is in exactly one group"""
    labels = np.asarray(labels, dtype=np.int64)
    bad = (labels < 0) | (labels >= len(bone_names))
    if bad.any():
        raise FitError(f"the engine labelled vertex {int(np.argmax(bad))} with bone {int(labels[bad][0])}, "
                       f"but fitted {len(bone_names)} bones")
    order = np.argsort(labels, kind="stable")
    bounds = np.searchsorted(labels[order], np.arange(len(bone_names) + 1))
    return [(name, order[bounds[i]:bounds[i + 1]])
            for i, name in enumerate(group_names(bone_names, prefix))]
