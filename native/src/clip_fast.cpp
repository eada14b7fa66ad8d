#include "graphcvt/clip_fast.h"

#include "graphcvt/polygon_clip.h"

namespace graphcvt {

namespace {

// Runs a polygon lying inside planes [0, first) through planes first..m-1: dropped at the first plane it is wholly
// outside, cut where it crosses (the cut recorded for that plane's cap), integrated if anything survives.
void clip_and_integrate(std::vector<Vec3>& polygon, std::size_t first, const Vec3& p,
                        const std::vector<BisectorPlane>& planes, FastClipScratch& scratch, CellMoments& moments) {
  for (std::size_t k = first; k < planes.size(); ++k) {
    const PlaneSide side = classify_polygon(polygon, planes[k], scratch.sides);
    if (side == PlaneSide::inside) continue;
    if (side == PlaneSide::outside) return;
    Vec3 entry, exit;
    clip_polygon(polygon, scratch.sides, scratch.clipped, entry, exit);
    polygon.swap(scratch.clipped);
    scratch.cap_segments[k].push_back(entry);
    scratch.cap_segments[k].push_back(exit);
  }
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
    moments.add_tetrahedron(p, polygon[0], polygon[i], polygon[i + 1]);
}

}  // namespace

CellMoments clip_cell_fast(const Domain& domain, const Vec3& p, const std::vector<BisectorPlane>& planes,
                           FastClipScratch& scratch) {
  if (scratch.cap_segments.size() < planes.size()) scratch.cap_segments.resize(planes.size());
  for (std::size_t k = 0; k < planes.size(); ++k) scratch.cap_segments[k].clear();

  CellMoments moments;
  const double* corner = domain.corners.data();
  for (std::size_t t = 0; t < domain.triangle_count(); ++t, corner += 9) {
    const Eigen::Map<const Vec3> a(corner), b(corner + 3), c(corner + 6);
    // Most triangles are wholly outside the nearest planes, and many wholly inside the rest: those need no polygon.
    std::size_t k = 0;
    bool dropped = false;
    for (; k < planes.size(); ++k) {
      const double sa = planes[k].side(a), sb = planes[k].side(b), sc = planes[k].side(c);
      if (sa > 0 && sb > 0 && sc > 0) {
        dropped = true;
        break;
      }
      if (sa > 0 || sb > 0 || sc > 0) break;  // crossing plane k
    }
    if (dropped) continue;
    if (k == planes.size()) {
      moments.add_tetrahedron(p, a, b, c);
      continue;
    }
    scratch.polygon.assign({a, b, c});
    clip_and_integrate(scratch.polygon, k, p, planes, scratch, moments);
  }
  // The cap of plane k is the fan (midpoint_k, entry, exit) over its cuts; it lies inside planes 0..k, and its own
  // cuts by later planes feed their caps, as the whole-soup clipper's caps are clipped by the planes after them.
  for (std::size_t k = 0; k < planes.size(); ++k) {
    const std::vector<Vec3>& cuts = scratch.cap_segments[k];
    for (std::size_t s = 0; s + 1 < cuts.size(); s += 2) {
      scratch.polygon.assign({planes[k].midpoint, cuts[s], cuts[s + 1]});
      clip_and_integrate(scratch.polygon, k + 1, p, planes, scratch, moments);
    }
  }
  return moments;
}

}  // namespace graphcvt
