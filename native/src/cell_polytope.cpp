#include "graphcvt/cell_polytope.h"

#include <cmath>

namespace graphcvt {

std::vector<BisectorPlane> box_planes(const Vec3& lo, const Vec3& hi) {
  std::vector<BisectorPlane> planes;
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 n = Vec3::Unit(axis);
    planes.push_back(BisectorPlane::through(hi, n));
    planes.push_back(BisectorPlane::through(lo, -n));
  }
  return planes;
}

namespace {

// A square in the plane, counter-clockwise seen from the side its normal points to, large enough to cover the box
// whose centre and diagonal are given.
void plane_square(const BisectorPlane& plane, const Vec3& centre, double diagonal, LabelledPolygon& square) {
  const Vec3 n = plane.normal.normalized();
  const Vec3 on_plane = centre - (plane.side(centre) / plane.normal.norm()) * n;
  const Vec3 u = (std::abs(n[0]) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
  const Vec3 v = n.cross(u);  // u x v = n
  square.clear();
  for (const auto& [a, b] : {std::pair{1, -1}, {1, 1}, {-1, 1}, {-1, -1}})
    square.add(on_plane + diagonal * (a * u + b * v), unlabelled);
}

}  // namespace

void cell_polytope(const std::vector<BisectorPlane>& planes, std::size_t bisector_count, CellPolytope& polytope,
                   LabelledPolygon& scratch, std::vector<double>& sides) {
  const std::size_t box = planes.size() - 6;
  // The box planes pass through its corners: hi on the even ones, lo on the odd ones.
  const Vec3 box_hi(planes[box].midpoint[0], planes[box + 2].midpoint[1], planes[box + 4].midpoint[2]);
  const Vec3 box_lo(planes[box + 1].midpoint[0], planes[box + 3].midpoint[1], planes[box + 5].midpoint[2]);
  const Vec3 centre = 0.5 * (box_lo + box_hi);
  const double diagonal = (box_hi - box_lo).norm();

  polytope.facet_plane.clear();
  std::size_t used = 0;
  for (std::size_t k = 0; k < bisector_count; ++k) {
    if (polytope.facets.size() <= used) polytope.facets.emplace_back();
    LabelledPolygon& facet = polytope.facets[used];
    plane_square(planes[k], centre, diagonal, facet);
    bool empty = false;
    for (std::size_t j = 0; j < planes.size() && !empty; ++j) {
      if (j == k) continue;
      const Clipped result = clip_labelled(facet, planes[j], static_cast<int>(j), scratch, sides);
      if (result == Clipped::emptied) empty = true;
      if (result == Clipped::cut) std::swap(facet, scratch);
    }
    if (empty || facet.vertices.size() < 3) continue;
    polytope.facet_plane.push_back(static_cast<int>(k));
    ++used;
  }
}

}  // namespace graphcvt
