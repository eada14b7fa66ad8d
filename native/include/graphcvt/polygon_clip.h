// One step of Sutherland-Hodgman re-entrant clipping (paper section 4.2, Fig. 8): a convex polygon against one
// bisector half-space, shared by the reference and the fast clipper.
#pragma once

#include <vector>

#include "graphcvt/clip_plane.h"

namespace graphcvt {

enum class PlaneSide { inside, outside, crossing };

// Signed sides of the polygon's corners and whether it lies wholly on one side (s <= 0 is inside).
PlaneSide classify_polygon(const std::vector<Vec3>& polygon, const BisectorPlane& plane, std::vector<double>& sides);

// Clips a crossing polygon: `clipped` receives the kept part, in the same orientation. The cut runs from `exit`
// (where the boundary leaves the half-space) to `entry` (where it comes back); the cap that closes the cell walks
// it the other way, entry to exit, so that its fan (midpoint, entry, exit) faces out of the kept side.
void clip_polygon(const std::vector<Vec3>& polygon, const std::vector<double>& sides, std::vector<Vec3>& clipped,
                  Vec3& entry, Vec3& exit);

}  // namespace graphcvt
