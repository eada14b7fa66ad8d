// Which vertices of a soup are one: the same position, or one within rounding of it.
//
// Exports leave copies of a vertex (along UV seams, split normals, one piece per material) a few units in the last
// place apart, not equal: the bundled character's FBX has eight such pairs on one sole, 6e-11 to 6e-9 of the
// diagonal apart, where the next-closest distinct vertices are 3e-4 apart. Taken as distinct they open cracks that
// change the heat's weights on that foot alone (0.1 against the other foot), and whether such a pair is equal
// changes when the object's transform is applied in another order.
#pragma once

#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

// Vertices closer than this fraction of the soup's bounding-box diagonal (soup_bounding_box: the box of the vertices
// its triangles use) have the same position; so, transitively, do their neighbours within it.
constexpr double weld_fraction = 1e-6;

// One id per position: rows of V within weld_fraction of the diagonal of the soup (V, T) of each other (transitively)
// share an id. A vertex of no triangle is welded too, but does not size the box: a stray one far off would otherwise
// weld a whole character into one point. Ids are 0, 1, ..., numbered in the lexicographic order of each position's
// first vertex.
std::vector<int> position_ids(const Points& V, const Triangles& T);

}  // namespace graphcvt
