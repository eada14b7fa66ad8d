// The clipped cell from the triangles near it only: Vor(p) ∩ Omega for a closed soup, at a cost that grows with
// the triangles the cell touches instead of the whole soup.
//
// The boundary of Vor(p) ∩ Omega is (soup ∩ cell) ∪ (cell facets ∩ Omega). The first part is the soup's
// triangles that meet the cell's box (found with the soup's tree) clipped by the cell's planes. The second part is,
// on each facet, the region where the soup's winding number w is not zero, weighted by w: its boundary is the cuts
// of those triangles on the facet plus the pieces of the facet's edges where w != 0. w is known on the enclosing
// box (0), or from one ray (SoupTree::winding_number), and changes by one at every point where a cut meets a facet
// edge. Everything is integrated as oriented tetrahedra from p (section 4.3). For a closed soup this is the cell
// of the whole-soup clipper (tested to 1e-9), which sees the same w implicitly through the closed loops of its
// caps.
#pragma once

#include <vector>

#include "graphcvt/cell_moments.h"
#include "graphcvt/cell_polytope.h"
#include "graphcvt/domain.h"

namespace graphcvt {

struct LocalClipScratch {
  struct Crossing {
    Vec3 point;
    int step;  // +1 where a cut leaves the facet's inside region onto the edge, -1 where one starts
  };
  std::vector<BisectorPlane> planes;  // the cell's planes, then the box's
  CellPolytope polytope;
  LabelledPolygon polygon, clipped;
  std::vector<double> sides;
  std::vector<std::vector<Vec3>> cuts;           // per plane: (entry, exit) pairs of the cap
  std::vector<std::vector<Crossing>> crossings;  // per plane
  std::vector<std::vector<int>> vertex_winding;  // per facet, per vertex
  std::vector<std::vector<std::vector<std::pair<double, int>>>> edge_steps;  // per facet, per edge: (t, step)
};

CellMoments clip_cell_local(const Domain& domain, const Vec3& p, const std::vector<BisectorPlane>& planes,
                            LocalClipScratch& scratch);

}  // namespace graphcvt
