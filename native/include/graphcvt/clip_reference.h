// The paper's literal clipped cell (section 4.2): the whole soup clipped by one bisector half-space after the
// other (Sutherland-Hodgman, triangle by triangle), the cut closed by a fan after each plane.
// Kept as the reference that the fast path is tested and benchmarked against.
#pragma once

#include <vector>

#include "graphcvt/cell_moments.h"
#include "graphcvt/clip_plane.h"
#include "graphcvt/domain.h"

namespace graphcvt {

// Moments of Vor(p) ∩ Omega, with the cell given by its bisector planes, nearest first.
CellMoments clip_cell_reference(const Domain& domain, const Vec3& p, const std::vector<BisectorPlane>& planes);

}  // namespace graphcvt
