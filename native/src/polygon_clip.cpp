#include "graphcvt/polygon_clip.h"

namespace graphcvt {

PlaneSide classify_polygon(const std::vector<Vec3>& polygon, const BisectorPlane& plane, std::vector<double>& sides) {
  sides.resize(polygon.size());
  bool any_inside = false, any_outside = false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    sides[i] = plane.side(polygon[i]);
    (sides[i] <= 0 ? any_inside : any_outside) = true;
  }
  if (!any_outside) return PlaneSide::inside;
  if (!any_inside) return PlaneSide::outside;
  return PlaneSide::crossing;
}

void clip_polygon(const std::vector<Vec3>& polygon, const std::vector<double>& sides, std::vector<Vec3>& clipped,
                  Vec3& entry, Vec3& exit) {
  clipped.clear();
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const bool i_inside = sides[i] <= 0, j_inside = sides[j] <= 0;
    if (i_inside) clipped.push_back(polygon[i]);
    if (i_inside == j_inside) continue;
    const Vec3 cut = cut_point(polygon[i], sides[i], polygon[j], sides[j]);
    clipped.push_back(cut);
    (i_inside ? exit : entry) = cut;
  }
}

}  // namespace graphcvt
