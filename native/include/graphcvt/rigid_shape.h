// The rig's own shape as a prior: as-rigid-as-possible on the graph (Sorkine & Alexa 2007). Each joint's one-ring
// may turn by its own rotation R_i and grow by a scale s_i, so that the energy
//   S(X) = 1/#terms * sum over joints i, over j in N(x_i) of |(x_j - x_i) - s_i R_i (x0_j - x0_i)|^2
// is zero for any similarity of the rest shape X0 and grows as joint angles and the rig's proportions change.
// s_i = (1 - a) s + a s_i', between the one scale s that fits the whole graph best (a = 0: proportions kept) and the
// one that fits the ring alone (a = 1: each ring sized on its own); a = local_scale.
#pragma once

#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

struct RigidShapeFrame {
  std::vector<Eigen::Matrix3d> rotation;  // R_i per joint
  std::vector<double> scale;              // s_i per joint
  double graph_scale = 1;                 // s
};

// The local step: the R_i that minimise S for fixed X (Procrustes per one-ring; a joint with one neighbour takes
// the smallest rotation from its rest segment to its current one), then s, s_i' and s_i by least squares.
// @param local_scale  a in [0, 1]
RigidShapeFrame best_frame(const Points& X, const Points& rest, const std::vector<std::vector<int>>& neighbours,
                           double local_scale = 0);

// S(X) for a fixed frame.
double rigid_shape_energy(const Points& X, const Points& rest, const std::vector<std::vector<int>>& neighbours,
                          const RigidShapeFrame& frame);

}  // namespace graphcvt
