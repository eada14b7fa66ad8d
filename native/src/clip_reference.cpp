#include "graphcvt/clip_reference.h"

#include <array>

#include "graphcvt/polygon_clip.h"

namespace graphcvt {

namespace {

using Triangle = std::array<Vec3, 3>;

std::vector<Triangle> soup_triangles(const Domain& domain) {
  std::vector<Triangle> soup(domain.triangle_count());
  for (std::size_t t = 0; t < soup.size(); ++t)
    for (int c = 0; c < 3; ++c) soup[t][c] = Eigen::Map<const Vec3>(&domain.corners[t * 9 + c * 3]);
  return soup;
}

// Clips every triangle of the soup by one half-space, then closes the cut with a fan from the plane's midpoint
// over the cut segments (Fig. 8-C); where the cut is not convex the fan overlaps itself and the overlaps cancel
// by orientation (Fig. 8-E).
std::vector<Triangle> clip_soup(const std::vector<Triangle>& soup, const BisectorPlane& plane) {
  std::vector<Triangle> kept;
  std::vector<Triangle> cap;
  std::vector<Vec3> polygon(3), clipped;
  std::vector<double> sides;
  for (const Triangle& triangle : soup) {
    polygon.assign(triangle.begin(), triangle.end());
    const PlaneSide side = classify_polygon(polygon, plane, sides);
    if (side == PlaneSide::outside) continue;
    if (side == PlaneSide::inside) {
      kept.push_back(triangle);
      continue;
    }
    Vec3 entry, exit;
    clip_polygon(polygon, sides, clipped, entry, exit);
    for (std::size_t i = 1; i + 1 < clipped.size(); ++i) kept.push_back({clipped[0], clipped[i], clipped[i + 1]});
    cap.push_back({plane.midpoint, entry, exit});
  }
  kept.insert(kept.end(), cap.begin(), cap.end());
  return kept;
}

}  // namespace

CellMoments clip_cell_reference(const Domain& domain, const Vec3& p, const std::vector<BisectorPlane>& planes) {
  std::vector<Triangle> soup = soup_triangles(domain);
  for (const BisectorPlane& plane : planes) soup = clip_soup(soup, plane);
  // The cell is the union of oriented tetrahedra (p, q1, q2, q3) over its boundary triangles (section 4.2).
  CellMoments moments;
  for (const Triangle& t : soup) moments.add_tetrahedron(p, t[0], t[1], t[2]);
  return moments;
}

}  // namespace graphcvt
