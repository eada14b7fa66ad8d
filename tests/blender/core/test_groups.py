# SPDX-License-Identifier: GPL-3.0-or-later

import numpy as np
import pytest

from addon_source import module

groups = module("core.groups")
errors = module("core.errors")


def test_every_vertex_is_in_exactly_one_group_in_bone_order():
    labels = np.array([2, 0, 2, 2, 0], dtype=np.int32)
    members = groups.group_members(labels, np.ones(5), ["spine", "arm", "leg"], prefix="DEF-")
    assert [name for name, _, _ in members] == ["DEF-spine", "DEF-arm", "DEF-leg"]
    np.testing.assert_array_equal(members[0][1], [1, 4])
    assert len(members[1][1]) == 0  # a bone with no vertex on this object still gets its (empty) group
    np.testing.assert_array_equal(members[2][1], [0, 2, 3])
    everyone = np.sort(np.concatenate([indices for _, indices, _ in members]))
    np.testing.assert_array_equal(everyone, np.arange(len(labels)))
    assert all((weights == 1).all() for _, _, weights in members)


def test_weighted_vertices_are_in_each_of_their_bones_groups_with_their_weights():
    bones = np.array([[1, 0, -1], [0, -1, -1], [2, 1, 0]])
    weights = np.array([[0.7, 0.3, 0.0], [1.0, 0.0, 0.0], [0.5, 0.3, 0.2]])
    members = groups.group_members(bones, weights, ["a", "b", "c"])
    by_name = {name: dict(zip(indices.tolist(), values.tolist())) for name, indices, values in members}
    assert by_name == {"a": {0: 0.3, 1: 1.0, 2: 0.2}, "b": {0: 0.7, 2: 0.3}, "c": {2: 0.5}}


def test_labels_outside_the_fitted_bones_are_refused():
    with pytest.raises(errors.FitError, match="vertex 1 with bone 3"):
        groups.group_members(np.array([0, 3]), np.ones(2), ["a", "b"])
    with pytest.raises(errors.FitError, match="vertex 0 with bone -1"):
        groups.group_members(np.array([-1, 0]), np.ones(2), ["a", "b"])
    with pytest.raises(errors.FitError, match="vertex 1 with bone 5"):
        groups.group_members(np.array([[0, -1], [1, 5]]), np.ones((2, 2)), ["a", "b"])


def test_objects_sharing_a_mesh_are_refused_only_where_their_groups_differ():
    left = groups.group_members(np.array([0, 0]), np.ones(2), ["foot.L", "foot.R"])
    right = groups.group_members(np.array([1, 1]), np.ones(2), ["foot.L", "foot.R"])
    nearly_left = groups.group_members(np.array([0, 0]), np.array([1.0, 1.0 - 1e-5]), ["foot.L", "foot.R"])
    groups.check_shared_data(["eye.L", "eye.R"], ["eye", "eye"], [left, nearly_left])  # the same, as written
    groups.check_shared_data(["shoe.L", "shoe.R"], ["shoe.L", "shoe.R"], [left, right])  # two meshes
    with pytest.raises(errors.FitError, match="'shoe.L' and 'shoe.R' share the mesh data 'shoe'.*Make Single User"):
        groups.check_shared_data(["body", "shoe.L", "shoe.R"], ["body", "shoe", "shoe"], [left, left, right])


def test_a_group_name_blender_would_cut_is_refused():
    # Blender cuts vertex group names at 63 bytes and renames clashing cuts '....001': 12 of 13 groups of bones
    # named 59-63 characters, with the prefix DEF-, matched no bone.
    long_name = "b" * 60
    groups.group_members([[0]], [[1.0]], [long_name], "")  # 60 bytes: written as it is
    with pytest.raises(errors.FitError, match="longer than Blender's 63 bytes.*or the Group Prefix"):
        groups.group_members([[0]], [[1.0]], [long_name], "DEF-")
    with pytest.raises(errors.FitError, match="shorten the bone's name$"):
        groups.group_members([[0]], [[1.0]], ["é" * 32], "")  # 64 bytes in UTF-8, 32 characters
