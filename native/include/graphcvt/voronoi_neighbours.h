// Voronoi neighbours of a point set, from CGAL's 3D Delaunay triangulation (paper section 4.2).
#pragma once

#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

// The Voronoi structure of points P. Coincident points share one site; each site's cell is bounded by the
// bisector planes of its Delaunay neighbours. Works in any affine dimension of P (0 to 3).
struct VoronoiNeighbours {
  std::vector<int> site_of_point;                 // #P: the site that point i coincides with
  std::vector<int> site_point;                    // #sites: one point index per site (its representative)
  std::vector<int> site_multiplicity;             // #sites: how many points coincide at the site
  std::vector<std::vector<int>> site_neighbours;  // #sites: neighbouring sites, nearest first
};

// @throws std::invalid_argument if a point is not finite
VoronoiNeighbours voronoi_neighbours(const Points& P);

}  // namespace graphcvt
