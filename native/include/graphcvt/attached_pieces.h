// Attached pieces (docs/math.md, "Attached pieces"): eyes, brows and buttons are often pieces of the soup of their
// own, which hold no bone and sit on another piece's surface; their artist gives each wholly to the bone of the
// surface under it. The heat labels such a piece by its own nearest bones, and where two bones are about as near,
// a joint moved by a fraction of a percent of the diagonal flips the whole piece (the Snake's eyes, 556 of its 815
// vertices, go from its Mouth bone to its Head: docs/accuracy.md).
#pragma once

#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

// Per vertex of V, the label its piece takes from the surface under it, or -1 where its piece is not attached.
// A piece (surface_pieces) is attached when, over up to 64 of its vertices, the median distance to the nearest
// vertex of another piece (among the 256 nearest vertices; farther counts as none) is less than half the median
// distance to the nearest segment of E, and that distance is more than half the piece's bbox diagonal (the segment
// runs outside the piece). It takes the label (`labels`, per vertex) most of those vertices' nearest vertices on
// the pieces that are not attached have. One piece, or no segment: all -1.
// @throws std::invalid_argument if `labels` does not have one label per vertex
std::vector<int> attached_piece_labels(const Points& V, const Triangles& T, const Points& X, const Segments& E,
                                       const std::vector<int>& labels);

}  // namespace graphcvt
