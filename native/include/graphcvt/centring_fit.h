// The centring fit: bones drawn into the middle of the mesh's cross-sections while the rig keeps its shape.
//
// Eq. 2 integrates the squared distance to the *segment*; where a point's projection falls inside the segment, that
// distance is lateral. The sampled energy of Eq. 4 measures it to the nearest sample instead, and its along-bone
// part is what pulls thin limbs into the bulk of a body (docs/accuracy.md). This fit keeps the paper's sampled
// cells (section 4) and asks of each sample only that its bone pass through its cell's centroid, with the rig's
// own shape as the prior (rigid_shape.h). It is a Lloyd-style fixed point: with the cells, rotations and scale of
// the current joints X', the new joints minimise the quadratic
//   C(X) = sum_k m_k / |Omega| |P_k (p_k(X) - c_k)|^2 + mu S(X) + eps sum_i |x_i - x'_i|^2,
// P_k = I - (1 - beta) u u^T for the unit direction u of sample k's segment (P_k = I for a sample on a terminal
// joint, which thus reaches into the end of its limb), mu = shape_weight, beta = axial_weight, eps = damping. A
// link's samples outside the mesh (not in FitOptions::labelling) pull nowhere.
#pragma once

#include <functional>
#include <vector>

#include "graphcvt/domain.h"
#include "graphcvt/fit.h"

namespace graphcvt {

// Runs the fixed point from `start` (normalised units: bbox diagonal 1) in rounds of fixed lambdas (re-sampled
// between rounds until the sample counts settle, at most options.max_rounds), each until no joint moves more than
// options.move_tolerance or options.max_iterations is reached; the rest shape is `start`. With options.align (and
// no fixed joint) the graph first moves as a whole, one scale and a translation fitted by the same centring, and the
// rest shape is where it lands (iterations of round 0). `observe(round,
// iteration, C, largest move)` is called after each iteration; returning false cancels (the start is returned).
// Counts rounds and evaluations and adds warnings to `result`. On a closed soup, a free joint left outside the mesh
// is then moved just inside, towards the centroid of its nearest sample's cell: bones end in the body.
// @returns the joints; `samples` ends as those of the returned joints
Points centring_fit(const Domain& domain, const Points& start, const Segments& E, double h, const FitOptions& options,
                    const std::vector<bool>& is_fixed, const std::function<bool(int, int, double, double)>& observe,
                    Samples& samples, FitResult& result);

}  // namespace graphcvt
