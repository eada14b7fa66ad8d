// The domain Omega: the inside of a triangle soup, prepared once for clipping.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

class SoupTree;

// A triangle soup made ready for clipping: validated, holes closed (hole_filling.h), faces turned outward, triangles
// flattened to corner coordinates (9 doubles per triangle) so that the clippers read them without indirection.
struct Domain {
  std::vector<double> corners;  // a0 a1 a2 b0 b1 b2 c0 c1 c2 per triangle, outward: the soup's, then its holes' fill
  double volume = 0;            // |Omega| = sum det(a,b,c)/6, positive
  bool flipped = false;         // the input faced inward and was turned outward
  Vec3 bbox_min, bbox_max;      // bounding box of the vertices that triangles use
  std::vector<std::string> warnings;
  bool indexed = false;                  // prepared with_tree: `closed` and `tree` are set
  bool closed = false;                   // every edge (by position) is matched by one running the other way
  std::shared_ptr<const SoupTree> tree;  // the triangles' bounding volume hierarchy (closed soups only)

  std::size_t triangle_count() const { return corners.size() / 9; }
  double bbox_diagonal() const { return (bbox_max - bbox_min).norm(); }
};

// Checks the soup (finite coordinates, indices in range, at least one triangle), closes its holes (fill_holes; a
// warning counts them) and computes |Omega|.
// A soup whose signed volume is negative faces inward: it is flipped and a warning says so. A soup that encloses
// about no volume (|vol| <= 1e-9 diag^3) is refused. Degenerate triangles are kept: they add nothing.
// @param[in] V  #V by 3 vertex positions
// @param[in] T  #T by 3 vertex indices
// @throws std::invalid_argument naming the problem
// @param[in] with_tree  also check closedness and build the tree that the fast (local) clipper needs; only
//                       the pipeline and reference methods can do without
Domain prepare_domain(const Points& V, const Triangles& T, bool with_tree = true);

// Checks the soup: at least one vertex and one triangle, finite coordinates, indices in range.
// @throws std::invalid_argument naming the problem
void validate_soup(const Points& V, const Triangles& T);

// Bounding box of the vertices that triangles use; the soup must be valid.
std::pair<Vec3, Vec3> soup_bounding_box(const Points& V, const Triangles& T);

// The signed volume sum det(a,b,c)/6 of a soup (positive for outward faces); no validation.
double signed_volume(const Points& V, const Triangles& T);

// Whether the soup is closed and consistently oriented: vertices at the same position are one vertex, and every
// edge a -> b has as many triangles running b -> a. Degenerate edges (a = b) are ignored.
bool is_closed(const Points& V, const Triangles& T);

}  // namespace graphcvt
