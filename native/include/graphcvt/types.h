// Shared array types of the graphcvt library.
//
// Every array that crosses the library boundary is a row-major Eigen matrix so that numpy arrays map onto it
// without copies (pybind11) and rows read as points, triangles or segments.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace graphcvt {

using Vec3 = Eigen::Vector3d;

// #P by 3 list of points (mesh vertices, graph joints, samples).
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

// #T by 3 list of vertex indices, one triangle per row, counter-clockwise seen from outside.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

// #E by 2 list of joint indices, one segment per row.
using Segments = Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor>;

}  // namespace graphcvt
