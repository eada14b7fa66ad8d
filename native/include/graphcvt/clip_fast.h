// The fast clipped cell: each triangle runs through the planes nearest first and is dropped at the first plane it
// is wholly outside; its cut on each plane it crosses is recorded; then each plane's cap (a fan over its recorded
// cuts) runs through the later planes the same way. Equal to clip_cell_reference (same caps, same fan apexes).
#pragma once

#include <vector>

#include "graphcvt/cell_moments.h"
#include "graphcvt/clip_plane.h"
#include "graphcvt/domain.h"

namespace graphcvt {

// Working memory of one thread, reused across cells so the inner loop does not allocate.
struct FastClipScratch {
  std::vector<std::vector<Vec3>> cap_segments;  // per plane: cut segments, two points each (entry, exit)
  std::vector<Vec3> polygon, clipped;
  std::vector<double> sides;
};

CellMoments clip_cell_fast(const Domain& domain, const Vec3& p, const std::vector<BisectorPlane>& planes,
                           FastClipScratch& scratch);

}  // namespace graphcvt
