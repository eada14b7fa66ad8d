# SPDX-License-Identifier: GPL-3.0-or-later

import numpy as np
import pytest

from addon_source import module

soup = module("core.soup")
errors = module("core.errors")

TETRA_V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
TETRA_T = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], dtype=np.int32)  # outward


def signed_volume(V, T):
    a, b, c = V[T[:, 0]], V[T[:, 1]], V[T[:, 2]]
    return np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6


def translate(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def test_parts_are_concatenated_in_world_space_with_offsets():
    parts = [soup.MeshPart("a", TETRA_V, TETRA_T, translate(0, 0, 0)),
             soup.MeshPart("b", TETRA_V, TETRA_T, translate(5, 0, 0))]
    s = soup.build_soup(parts)
    assert s.V.shape == (8, 3) and s.V.dtype == np.float64
    assert s.T.shape == (8, 3) and s.T.dtype == np.int32
    np.testing.assert_array_equal(s.V[4:], TETRA_V + [5, 0, 0])
    np.testing.assert_array_equal(s.T[4:], TETRA_T + 4)
    assert s.label_slices == [slice(0, 4), slice(4, 8)]
    assert signed_volume(s.V, s.T) == pytest.approx(2 / 6)


def test_a_mirroring_matrix_keeps_the_triangles_facing_out():
    mirror = np.diag([-1.0, 1, 1, 1])
    s = soup.build_soup([soup.MeshPart("m", TETRA_V, TETRA_T, mirror)])
    assert signed_volume(s.V, s.T) == pytest.approx(1 / 6)


def test_own_vertices_of_a_changed_mesh_come_after_all_triangle_vertices():
    own = np.array([[0.1, 0.1, 0.1], [0.2, 0.1, 0.1]])
    parts = [soup.MeshPart("changed", TETRA_V, TETRA_T, translate(1, 0, 0), own_vertices=own),
             soup.MeshPart("plain", TETRA_V, TETRA_T, np.eye(4))]
    s = soup.build_soup(parts)
    assert len(s.V) == 10 and s.T.max() == 7  # the own vertices are in no triangle
    assert s.label_slices == [slice(8, 10), slice(4, 8)]
    np.testing.assert_allclose(s.V[8:], own + [1, 0, 0])
    labels = np.arange(10)
    first, second = s.labels_of(labels)
    np.testing.assert_array_equal(first, [8, 9])
    np.testing.assert_array_equal(second, [4, 5, 6, 7])


def test_labels_of_the_wrong_length_are_refused():
    s = soup.build_soup([soup.MeshPart("a", TETRA_V, TETRA_T, np.eye(4))])
    with pytest.raises(errors.FitError, match="3 vertex labels for 4 vertices"):
        s.labels_of(np.zeros(3, dtype=np.int32))


def test_no_parts_and_a_part_without_faces_are_named():
    with pytest.raises(errors.FitError, match="no mesh selected"):
        soup.build_soup([])
    empty = soup.MeshPart("Points", TETRA_V, np.zeros((0, 3), dtype=np.int32), np.eye(4))
    with pytest.raises(errors.FitError, match="mesh 'Points' has no faces"):
        soup.build_soup([soup.MeshPart("a", TETRA_V, TETRA_T, np.eye(4)), empty])


def test_non_finite_vertices_are_named():
    bad = TETRA_V.copy()
    bad[2, 1] = np.nan
    with pytest.raises(errors.FitError, match="mesh 'Bad' has vertices that are not finite"):
        soup.build_soup([soup.MeshPart("Bad", bad, TETRA_T, np.eye(4))])


def test_a_vertex_at_blenders_stand_in_for_infinity_is_named():
    bad = TETRA_V.astype(np.float64).copy()
    bad[3, 0] = np.finfo(np.float32).max  # how Blender stores an infinite coordinate
    with pytest.raises(errors.FitError,
                       match="mesh 'Bad': vertex 3 is at 3.4e\\+38, Blender's stand-in for an infinite"):
        soup.build_soup([soup.MeshPart("Bad", bad, TETRA_T, np.eye(4))])
    bad[3, 0] = 1e30  # far, but a number: left to the engine, which names a stray vertex
    soup.build_soup([soup.MeshPart("Bad", bad, TETRA_T, np.eye(4))])
    loose = np.vstack([TETRA_V, [[np.finfo(np.float32).max, 0, 0]]])  # in no face: no part of the surface
    soup.build_soup([soup.MeshPart("Loose", loose, TETRA_T, np.eye(4))])


def test_the_face_vertices_leave_out_a_vertex_in_no_face():
    V = np.vstack([TETRA_V, [[1e6, 1e6, 1e6]]])  # a loose vertex, as Blender meshes keep them
    s = soup.build_soup([soup.MeshPart("a", V, TETRA_T, translate(0, 0, 0))])
    assert len(s.V) == 5
    np.testing.assert_array_equal(s.face_vertices(), TETRA_V)
