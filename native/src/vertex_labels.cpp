#include "graphcvt/vertex_labels.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <stdexcept>
#include <utility>

namespace graphcvt {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<int, Kernel>;
using DataStructure = CGAL::Triangulation_data_structure_3<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, DataStructure>;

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
  // The nearest sample is the one whose Voronoi cell holds the vertex; walking from the last answer is fast
  // because mesh vertices come in spatially coherent order.
  std::vector<int> labels(V.rows());
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    hint = delaunay.nearest_vertex(Delaunay::Point(V(i, 0), V(i, 1), V(i, 2)), hint->cell());
    labels[i] = hint->info();
  }
  return labels;
}

}  // namespace graphcvt
