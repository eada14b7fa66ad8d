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
// Over up to 64 vertices of a piece (surface_pieces) spread over it, s is the median distance to the nearest
// segment of E. A piece with s at most half its bbox diagonal holds a segment (one runs through it, or near) and
// is a host. Another piece is attached when the median distance of those vertices to the nearest vertex of a host
// is less than s / 2 (it lies on a host's surface more than around a segment), and takes the label (`labels`, per
// vertex) most of those nearest host vertices have. One piece, no host, or no segment: all -1.
// @throws std::invalid_argument if `labels` does not have one label per vertex
std::vector<int> attached_piece_labels(const Points& V, const Triangles& T, const Points& X, const Segments& E,
                                       const std::vector<int>& labels);

}  // namespace graphcvt
