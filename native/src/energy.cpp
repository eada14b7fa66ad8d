#include "graphcvt/energy.h"

#include "graphcvt/regularisation.h"

namespace graphcvt {

Energy evaluate_energy(const Domain& domain, const Points& X, const Segments& E, const Samples& samples, double gamma,
                       ClipMethod method, int threads, const Points* rest_shape) {
  Energy result;
  const Points P = sample_positions(X, E, samples);
  result.cells = clipped_cells(domain, P, method, threads);
  result.gradient = Points::Zero(X.rows(), 3);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const CellMoments& cell = result.cells[k];
    result.lloyd += cell.energy;
    // df/dp_k = 2 m_k (p_k - c_k) = 2 (m_k p_k - first moment) (Eq. 7), chained through
    // p_k = lambda_k x_i + (1 - lambda_k) x_j.
    const Vec3 dp = 2.0 * (cell.mass * P.row(k).transpose() - cell.first_moment);
    const int e = samples.edge[k];
    result.gradient.row(E(e, 0)) += samples.lambda[k] * dp.transpose();
    result.gradient.row(E(e, 1)) += (1.0 - samples.lambda[k]) * dp.transpose();
  }
  Points regularisation_gradient = Points::Zero(X.rows(), 3);
  result.regularisation = dirichlet_energy(X, E, regularisation_gradient, rest_shape);
  // Eq. 6: F = G~ + gamma |Omega| R.
  const double weight = gamma * domain.volume;
  result.value = result.lloyd + weight * result.regularisation;
  result.gradient += weight * regularisation_gradient;
  return result;
}

}  // namespace graphcvt
