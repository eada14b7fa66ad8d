// Convex polygons whose edges remember the plane that made them: Sutherland-Hodgman clipping (section 4.2) that
// keeps, for every edge, the index of the bisector plane it lies on (or `unlabelled` for an edge of the input).
#pragma once

#include <vector>

#include "graphcvt/clip_plane.h"

namespace graphcvt {

constexpr int unlabelled = -1;

struct LabelledPolygon {
  std::vector<Vec3> vertices;
  std::vector<int> edge_plane;  // edge i runs from vertex i to vertex i+1 (cyclically)

  void clear() {
    vertices.clear();
    edge_plane.clear();
  }
  void add(const Vec3& v, int plane_of_next_edge) {
    vertices.push_back(v);
    edge_plane.push_back(plane_of_next_edge);
  }
};

enum class Clipped { unchanged, emptied, cut };

// Clips `polygon` by plane `label` (s <= 0 kept) into `out`; the new edge along the plane gets `label`. Returns
// `unchanged` (wholly inside: out is not written), `emptied` (wholly outside) or `cut`.
Clipped clip_labelled(const LabelledPolygon& polygon, const BisectorPlane& plane, int label, LabelledPolygon& out,
                      std::vector<double>& sides);

}  // namespace graphcvt
