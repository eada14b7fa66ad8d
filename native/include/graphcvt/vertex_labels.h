// Segmentation: each mesh vertex goes to the sample whose Voronoi cell holds it.
#pragma once

#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

// Index of the nearest sample for every row of V; of coincident samples, the first. No samples: an error.
std::vector<int> nearest_sample(const Points& V, const Points& samples);

}  // namespace graphcvt
