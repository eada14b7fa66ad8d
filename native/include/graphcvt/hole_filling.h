// The holes of a triangle soup closed, so that the soup has an inside everywhere (the winding number, domain.h).
//
// A soup's edges without a matching edge running the other way (by position, as is_closed compares them) always
// chain into closed loops: the boundary of a sum of triangles has as many such edges entering each vertex as
// leaving it. Each loop is triangulated by CGAL's triangulate_hole_polyline (a fan from its first corner where that
// gives nothing, e.g. collinear corners, and for loops of three or of more than 100 corners), oriented to run every
// loop edge the other way. The soup with these triangles added is then closed: a missing triangle comes back as itself,
// a T-junction's crack as a flat sliver, a flipped triangle as itself twice (which, summed with the flipped one, is the
// triangle the right way round), and an open skirt gets a floor.
#pragma once

#include <utility>
#include <vector>

#include "graphcvt/position_ids.h"
#include "graphcvt/types.h"

namespace graphcvt {

struct HoleFill {
  Triangles triangles;  // over the soup's vertex indices
  int holes = 0;        // loops closed
  int edges = 0;        // edges without a match
};

// The soup's directed edges (a, b) without a matching (b, a), as vertex indices, one per missing match; edges whose
// ends share a position are ignored.
std::vector<std::pair<int, int>> unmatched_edges(const Points& V, const Triangles& T);
// The same with the position ids of V given.
std::vector<std::pair<int, int>> unmatched_edges(const std::vector<int>& id, const Triangles& T);

// @param[in] V, T  a valid soup (validate_soup)
HoleFill fill_holes(const Points& V, const Triangles& T);

}  // namespace graphcvt
