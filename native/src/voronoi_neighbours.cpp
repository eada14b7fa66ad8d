#include "graphcvt/voronoi_neighbours.h"

#include <algorithm>
#include <array>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "delaunay.h"

namespace graphcvt {

namespace {

using delaunay::Delaunay;
using delaunay::Kernel;

// Groups exactly coincident points into sites; CGAL would silently keep only one of them.
void group_coincident_points(const Points& P, VoronoiNeighbours& voronoi) {
  std::map<std::array<double, 3>, int> site_at;
  voronoi.site_of_point.resize(P.rows());
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    if (!P.row(i).allFinite())
      throw std::invalid_argument("point " + std::to_string(i) + " has a non-finite coordinate");
    const auto [it, is_new] =
        site_at.insert({{P(i, 0), P(i, 1), P(i, 2)}, static_cast<int>(voronoi.site_point.size())});
    if (is_new) {
      voronoi.site_point.push_back(static_cast<int>(i));
      voronoi.site_multiplicity.push_back(0);
    }
    voronoi.site_of_point[i] = it->second;
    ++voronoi.site_multiplicity[it->second];
  }
}

}  // namespace

VoronoiNeighbours voronoi_neighbours(const Points& P) {
  VoronoiNeighbours voronoi;
  group_coincident_points(P, voronoi);
  const int site_count = static_cast<int>(voronoi.site_point.size());

  std::vector<std::pair<Kernel::Point_3, int>> sites;
  sites.reserve(site_count);
  for (int s = 0; s < site_count; ++s) {
    const auto p = P.row(voronoi.site_point[s]);
    sites.emplace_back(Kernel::Point_3(p[0], p[1], p[2]), s);
  }
  const Delaunay delaunay(sites.begin(), sites.end());

  voronoi.site_neighbours.assign(site_count, {});
  std::vector<Delaunay::Vertex_handle> adjacent;
  for (auto v = delaunay.finite_vertices_begin(); v != delaunay.finite_vertices_end(); ++v) {
    adjacent.clear();
    delaunay.finite_adjacent_vertices(v, std::back_inserter(adjacent));
    const int s = v->info();
    const Vec3 p = P.row(voronoi.site_point[s]);
    auto& neighbours = voronoi.site_neighbours[s];
    for (const auto& a : adjacent) neighbours.push_back(a->info());
    // Nearest bisector first: it cuts away the most, so later planes see fewer triangles (section 4.2).
    auto distance = [&](int t) { return (Vec3(P.row(voronoi.site_point[t])) - p).squaredNorm(); };
    std::sort(neighbours.begin(), neighbours.end(), [&](int a, int b) {
      const double da = distance(a), db = distance(b);
      return da < db || (da == db && a < b);
    });
  }
  return voronoi;
}

}  // namespace graphcvt
