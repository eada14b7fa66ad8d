#include "graphcvt/regularisation.h"

#include <vector>

#include "graphcvt/graph.h"

namespace graphcvt {

namespace {

// d_i(X) = x_i - mean of N(x_i).
Vec3 laplacian(const Points& X, Eigen::Index i, const std::vector<int>& ring) {
  Vec3 mean = Vec3::Zero();
  for (int j : ring) mean += X.row(j).transpose();
  return X.row(i).transpose() - mean / static_cast<double>(ring.size());
}

}  // namespace

double dirichlet_energy(const Points& X, const Segments& E, Points& grad, const Points* rest) {
  const std::vector<std::vector<int>> neighbours = joint_neighbours(static_cast<int>(X.rows()), E);
  double energy = 0;
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const std::vector<int>& ring = neighbours[i];
    if (ring.size() <= 1) continue;  // Eq. 5 sums over joints of valence > 1
    // r_i = d_i(X) - d_i(X0); dR/dx_i gets 2 r_i and each neighbour x_j gets -2 r_i / nu(x_i) (section 4.3).
    Vec3 r = laplacian(X, i, ring);
    if (rest) r -= laplacian(*rest, i, ring);
    energy += r.squaredNorm();
    grad.row(i) += 2.0 * r.transpose();
    for (int j : ring) grad.row(j) -= (2.0 / static_cast<double>(ring.size())) * r.transpose();
  }
  return energy;
}

}  // namespace graphcvt
