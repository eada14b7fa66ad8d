// The objective F(X) = G~(X) + gamma |Omega| R(X) (Eq. 6) and its gradient, for fixed sample lambdas.
#pragma once

#include <vector>

#include "graphcvt/cell_moments.h"
#include "graphcvt/clipped_cells.h"
#include "graphcvt/domain.h"
#include "graphcvt/sampling.h"

namespace graphcvt {

struct Energy {
  double value = 0;                // F
  double lloyd = 0;                // G~ = sum_k f(p_k) (Definition 2)
  double regularisation = 0;       // R (Eq. 5), before the factor gamma |Omega|
  Points gradient;                 // #X by 3: dF/dX
  std::vector<CellMoments> cells;  // one per sample
};

// F and dF/dX: dG~/dx_i = 2 sum_k m_k (p_k - c_k) lambda_k, dG~/dx_j with 1 - lambda_k (section 4.3),
// plus gamma |Omega| dR/dX, R measured from rest_shape if given (regularisation.h). In the caller's units.
Energy evaluate_energy(const Domain& domain, const Points& X, const Segments& E, const Samples& samples, double gamma,
                       ClipMethod method = ClipMethod::fast, int threads = 0, const Points* rest_shape = nullptr);

}  // namespace graphcvt
