// Bisector half-spaces of a Voronoi cell and the cut of an edge by one of them.
#pragma once

#include "graphcvt/types.h"

namespace graphcvt {

// The half-space of points nearer to p than to q: s(x) = n.x - d <= 0 with n = q - p, d = n.(p + q)/2.
// The non-positive side is what is kept.
struct BisectorPlane {
  Vec3 normal;
  double offset;
  Vec3 midpoint;  // (p + q)/2, on the plane: the apex of the cap fan

  BisectorPlane(const Vec3& p, const Vec3& q)
      : normal(q - p), offset(normal.dot(0.5 * (p + q))), midpoint(0.5 * (p + q)) {}
  // The plane through `point` keeping the side opposite to `normal`.
  static BisectorPlane through(const Vec3& point, const Vec3& normal) { return {point - normal, point + normal}; }
  double side(const Vec3& x) const { return normal.dot(x) - offset; }
};

// The point where edge (a, b) crosses the plane, given s_a = side(a), s_b = side(b) of opposite signs.
// Computed from the endpoints in lexicographic order so that the two triangles sharing an edge get bit-identical
// points whichever way they walk it.
inline Vec3 cut_point(const Vec3& a, double sa, const Vec3& b, double sb) {
  const bool a_first = a[0] < b[0] || (a[0] == b[0] && (a[1] < b[1] || (a[1] == b[1] && a[2] < b[2])));
  if (!a_first) return cut_point(b, sb, a, sa);
  const double t = sa / (sa - sb);
  return a + t * (b - a);
}

}  // namespace graphcvt
