#include "graphcvt/rigid_shape.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace graphcvt {

namespace {

// The rotation closest to the cross-covariance S = sum (x_j - x_i)(x0_j - x0_i)^T (Procrustes, det = +1).
Eigen::Matrix3d procrustes_rotation(const Eigen::Matrix3d& S) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  if ((U * svd.matrixV().transpose()).determinant() < 0) U.col(2) *= -1;
  return U * svd.matrixV().transpose();
}

}  // namespace

RigidShapeFrame best_frame(const Points& X, const Points& rest, const std::vector<std::vector<int>>& neighbours,
                           double local_scale) {
  RigidShapeFrame frame;
  frame.rotation.resize(neighbours.size(), Eigen::Matrix3d::Identity());
  // Scales by least squares: s = sum (x_j - x_i).R_i(x0_j - x0_i) / sum |x0_j - x0_i|^2, over all rings or one.
  std::vector<double> ring_along(neighbours.size(), 0), ring_rest(neighbours.size(), 0);
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    const std::vector<int>& ring = neighbours[i];
    if (ring.size() == 1) {
      const Vec3 now = X.row(ring[0]) - X.row(i), before = rest.row(ring[0]) - rest.row(i);
      frame.rotation[i] = Eigen::Quaterniond::FromTwoVectors(before, now).toRotationMatrix();
    } else if (ring.size() > 1) {
      Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
      for (int j : ring) S += (X.row(j) - X.row(i)).transpose() * (rest.row(j) - rest.row(i));
      frame.rotation[i] = procrustes_rotation(S);
    }
    for (int j : ring) {
      const Vec3 before = rest.row(j) - rest.row(i);
      ring_along[i] += (X.row(j) - X.row(i)).dot(frame.rotation[i] * before);
      ring_rest[i] += before.squaredNorm();
    }
  }
  double along = 0, rest_length2 = 0;
  for (std::size_t i = 0; i < neighbours.size(); ++i) along += ring_along[i], rest_length2 += ring_rest[i];
  if (rest_length2 > 0 && along > 0) frame.graph_scale = along / rest_length2;
  frame.scale.assign(neighbours.size(), frame.graph_scale);
  for (std::size_t i = 0; i < neighbours.size(); ++i)
    if (ring_rest[i] > 0 && ring_along[i] > 0)
      frame.scale[i] = (1 - local_scale) * frame.graph_scale + local_scale * ring_along[i] / ring_rest[i];
  return frame;
}

double rigid_shape_energy(const Points& X, const Points& rest, const std::vector<std::vector<int>>& neighbours,
                          const RigidShapeFrame& frame) {
  double sum = 0;
  int terms = 0;
  for (std::size_t i = 0; i < neighbours.size(); ++i)
    for (int j : neighbours[i]) {
      const Vec3 residual = (X.row(j) - X.row(i)).transpose() -
                            frame.scale[i] * frame.rotation[i] * (rest.row(j) - rest.row(i)).transpose();
      sum += residual.squaredNorm();
      ++terms;
    }
  return terms > 0 ? sum / terms : 0;
}

}  // namespace graphcvt
