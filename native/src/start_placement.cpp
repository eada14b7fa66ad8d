#include "graphcvt/start_placement.h"

namespace graphcvt {

StartPlacement start_placement(const Points& X, const Vec3& lo, const Vec3& hi) {
  const Vec3 joints_lo = X.colwise().minCoeff().transpose(), joints_hi = X.colwise().maxCoeff().transpose();
  const Vec3 gap = (joints_lo - hi).cwiseMax(lo - joints_hi).cwiseMax(0.0);
  const double diagonal = (hi - lo).norm();
  return {gap.norm() / diagonal, (joints_hi - joints_lo).norm() / diagonal};
}

Points placed_on_box(const Points& X, const Vec3& lo, const Vec3& hi) {
  const Vec3 joints_lo = X.colwise().minCoeff().transpose(), joints_hi = X.colwise().maxCoeff().transpose();
  const double joints_diagonal = (joints_hi - joints_lo).norm();
  const double scale = joints_diagonal > 0 ? (hi - lo).norm() / joints_diagonal : 1.0;
  return ((X.rowwise() - (0.5 * (joints_lo + joints_hi)).transpose()) * scale).rowwise() +
         (0.5 * (lo + hi)).transpose();
}

}  // namespace graphcvt
