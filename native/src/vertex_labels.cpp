#include "graphcvt/vertex_labels.h"

#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <numeric>
#include <stdexcept>
#include <utility>

#include "delaunay.h"

namespace graphcvt {

namespace {

using delaunay::Delaunay;
using delaunay::Kernel;

}  // namespace

std::vector<int> nearest_sample(const Points& V, const Points& samples) {
  if (samples.rows() == 0) throw std::invalid_argument("no samples to label vertices with");
  // Inserted one by one in index order, so that of coincident samples the first keeps its vertex.
  Delaunay delaunay;
  Delaunay::Vertex_handle hint;
  for (Eigen::Index k = 0; k < samples.rows(); ++k) {
    const Delaunay::Point p(samples(k, 0), samples(k, 1), samples(k, 2));
    const std::size_t before = delaunay.number_of_vertices();
    hint = delaunay.insert(p, hint);
    if (delaunay.number_of_vertices() > before) hint->info() = static_cast<int>(k);
  }
  // The nearest sample is the one whose Voronoi cell holds the vertex. Visiting the vertices along a space-filling
  // curve (CGAL's spatial sort) keeps each walk from the last answer short, whatever the mesh's own order.
  std::vector<Delaunay::Point> points;
  points.reserve(V.rows());
  for (Eigen::Index i = 0; i < V.rows(); ++i) points.emplace_back(V(i, 0), V(i, 1), V(i, 2));
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  using Traits = CGAL::Spatial_sort_traits_adapter_3<Kernel, CGAL::Pointer_property_map<Delaunay::Point>::const_type>;
  const std::vector<Delaunay::Point>& const_points = points;
  CGAL::spatial_sort(order.begin(), order.end(), Traits(CGAL::make_property_map(const_points)));
  std::vector<int> labels(V.rows());
  for (std::size_t i : order) {
    hint = delaunay.nearest_vertex(points[i], hint->cell());
    labels[i] = hint->info();
  }
  return labels;
}

}  // namespace graphcvt
