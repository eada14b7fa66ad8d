// A graph of joints and segments (paper section 3.2), validated, with its one-ring structure.
#pragma once

#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

// Checks joints (finite) and segments (indices in range, no self-loop, no zero-length segment, no duplicate).
// @throws std::invalid_argument naming the first problem found
void validate_graph(const Points& X, const Segments& E);

// N(x_i) of Eq. 5: the joints sharing a segment with joint i, in segment order.
std::vector<std::vector<int>> joint_neighbours(int joint_count, const Segments& E);

}  // namespace graphcvt
