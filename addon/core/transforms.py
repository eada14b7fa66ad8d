# SPDX-License-Identifier: GPL-3.0-or-later
"""Affine 4x4 matrices applied to point arrays."""

import numpy as np


def transform_points(matrix, points):
    """@param matrix 4x4 affine (row-major, as numpy.array(mathutils.Matrix) gives it)
    @param points #P by 3
    @return #P by 3 float64, matrix applied to each point"""
    matrix = np.asarray(matrix, dtype=np.float64)
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    return points @ matrix[:3, :3].T + matrix[:3, 3]


def flips_orientation(matrix):
    """A matrix with negative determinant (a mirror) turns a triangle's winding inside out."""
    return np.linalg.det(np.asarray(matrix, dtype=np.float64)[:3, :3]) < 0
