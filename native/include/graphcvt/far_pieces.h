// Pieces of a soup far from the rest of it: a stray island of vertices, a prop left in the selection. The fit sizes
// everything by the soup's bounding box (its units, the sampling interval, the cells' reach, Align First's and the
// mirror plane's tests), and a piece a hundredth of a character's size a few sizes away made that box many times the
// character's: the fit ended 80% of the diagonal off at 0.6 diagonals, 1366% at 10, with no word of why (a review,
// session 17). So a fit that moves joints refuses such a soup, naming where the pieces are.
#pragma once

#include <optional>

#include "graphcvt/types.h"

namespace graphcvt {

struct FarPieces {
  int pieces = 0;            // connected pieces (by shared positions, surface_pieces) that lie far
  int triangles = 0;         // their triangles
  double area_share = 0;     // their share of the soup's area
  double box_growth = 1;     // the soup's bbox diagonal over that of the soup without them
  Vec3 around;               // the middle of the largest of them, by area
};

// The core of the soup is the box between the 1% and 99% area-weighted quantiles of its triangles' centroids along
// each axis, grown by `core_margin` of its diagonal on every side. A piece whose bbox misses that box is far.
// Returned where the far pieces make the soup's bbox diagonal more than `growth` times what it is without them; else
// none. (The bundled human beside a copy of itself at a hundredth of its size, fitted with the add-on's options: its
// joints moved by a mean 0.3%, 0.7%, 2.0% and 3.1% of its diagonal with the copy 0.1, 0.2, 0.3 and 0.4 of it away.)
std::optional<FarPieces> far_pieces(const Points& V, const Triangles& T, double core_margin = 0.25,
                                    double growth = 1.1);

}  // namespace graphcvt
