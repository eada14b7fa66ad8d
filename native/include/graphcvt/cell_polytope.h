// The facets of a Voronoi cell bounded by a box: Vor(p) ∩ B as convex polygons, one per bisector plane.
#pragma once

#include <vector>

#include "graphcvt/labelled_polygon.h"

namespace graphcvt {

// Facet k is plane k's part of the boundary of Vor(p) ∩ B: counter-clockwise seen from outside the cell, each edge
// labelled with the plane of the neighbouring facet (bisector planes 0..m-1, box planes m..m+5).
struct CellPolytope {
  std::vector<int> facet_plane;         // the facets that exist; facets[i] for i < facet_plane.size()
  std::vector<LabelledPolygon> facets;  // kept across cells for their memory
  Vec3 lo, hi;                          // bounding box of the polytope
};

// The six planes of the box [lo, hi], outward normals, to be labelled m..m+5 after the cell's m planes.
std::vector<BisectorPlane> box_planes(const Vec3& lo, const Vec3& hi);

// @param[in] planes  the cell's bisector planes followed by the box's six planes
void cell_polytope(const std::vector<BisectorPlane>& planes, std::size_t bisector_count, CellPolytope& polytope,
                   LabelledPolygon& scratch, std::vector<double>& sides);

}  // namespace graphcvt
