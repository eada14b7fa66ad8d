// Dirichlet regularisation of the graph (paper section 3.4, Eq. 5) and its gradient (section 4.3).
#pragma once

#include "graphcvt/types.h"

namespace graphcvt {

// R(X) = sum over joints of valence > 1 of |x_i - mean of N(x_i)|^2 (Eq. 5); adds dR/dX to grad.
// With a rest shape X0, the Laplacian is measured from the rest shape's: |d_i(X) - d_i(X0)|^2 with
// d_i(X) = x_i - mean of N(x_i), so that a template keeps the angles at its joints; a straight, evenly spaced
// template has d_i(X0) = 0 and gives Eq. 5 itself.
double dirichlet_energy(const Points& X, const Segments& E, Points& grad, const Points* rest = nullptr);

}  // namespace graphcvt
