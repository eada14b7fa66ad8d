#include "graphcvt/labelled_polygon.h"

namespace graphcvt {

Clipped clip_labelled(const LabelledPolygon& polygon, const BisectorPlane& plane, int label, LabelledPolygon& out,
                      std::vector<double>& sides) {
  const std::size_t n = polygon.vertices.size();
  sides.resize(n);
  bool any_inside = false, any_outside = false;
  for (std::size_t i = 0; i < n; ++i) {
    sides[i] = plane.side(polygon.vertices[i]);
    (sides[i] <= 0 ? any_inside : any_outside) = true;
  }
  if (!any_outside) return Clipped::unchanged;
  if (!any_inside) return Clipped::emptied;
  out.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const bool i_inside = sides[i] <= 0, j_inside = sides[j] <= 0;
    if (i_inside) out.add(polygon.vertices[i], polygon.edge_plane[i]);
    if (i_inside == j_inside) continue;
    const Vec3 cut = cut_point(polygon.vertices[i], sides[i], polygon.vertices[j], sides[j]);
    // Leaving the half-space, the boundary continues along the plane; coming back, along the input's edge i.
    out.add(cut, i_inside ? label : polygon.edge_plane[i]);
  }
  return Clipped::cut;
}

}  // namespace graphcvt
