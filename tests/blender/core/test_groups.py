# SPDX-License-Identifier: GPL-3.0-or-later

import numpy as np
import pytest

from addon_source import module

groups = module("core.groups")
errors = module("core.errors")


def test_every_vertex_is_in_exactly_one_group_in_bone_order():
    labels = np.array([2, 0, 2, 2, 0], dtype=np.int32)
    members = groups.group_members(labels, ["spine", "arm", "leg"], prefix="DEF-")
    assert [name for name, _ in members] == ["DEF-spine", "DEF-arm", "DEF-leg"]
    np.testing.assert_array_equal(members[0][1], [1, 4])
    assert len(members[1][1]) == 0  # a bone with no vertex on this object still gets its (empty) group
    np.testing.assert_array_equal(members[2][1], [0, 2, 3])
    everyone = np.sort(np.concatenate([indices for _, indices in members]))
    np.testing.assert_array_equal(everyone, np.arange(len(labels)))


def test_labels_outside_the_fitted_bones_are_refused():
    with pytest.raises(errors.FitError, match="vertex 1 with bone 3"):
        groups.group_members(np.array([0, 3]), ["a", "b"])
    with pytest.raises(errors.FitError, match="vertex 0 with bone -1"):
        groups.group_members(np.array([-1, 0]), ["a", "b"])
