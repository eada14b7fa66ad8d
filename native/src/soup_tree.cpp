#include "graphcvt/soup_tree.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>

namespace graphcvt {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = Kernel::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Kernel::Point_3 point(const Vec3& v) { return {v[0], v[1], v[2]}; }

// Directions with no special relation to axis-aligned or symmetric meshes.
constexpr std::array<std::array<double, 3>, 4> ray_directions = {
    {{0.5741, 0.3612, 0.7349}, {-0.4127, 0.8533, 0.3187}, {0.2219, -0.6470, 0.7295}, {-0.8061, -0.3313, -0.4903}}};

}  // namespace

struct SoupTree::Tree {
  std::vector<Triangle> triangles;
  ::graphcvt::Tree tree;
};

SoupTree::SoupTree(const std::vector<double>& corners) : tree_(std::make_unique<Tree>()) {
  const std::size_t count = corners.size() / 9;
  tree_->triangles.reserve(count);
  for (std::size_t t = 0; t < count; ++t) {
    const double* c = &corners[9 * t];
    tree_->triangles.emplace_back(Kernel::Point_3(c[0], c[1], c[2]), Kernel::Point_3(c[3], c[4], c[5]),
                                  Kernel::Point_3(c[6], c[7], c[8]));
  }
  tree_->tree.insert(tree_->triangles.begin(), tree_->triangles.end());
  tree_->tree.build();
}

SoupTree::~SoupTree() = default;

namespace {

struct CellQuery {
  const std::vector<BisectorPlane>& planes;
  std::size_t count;
};

// Traversal traits for CGAL's AABB_tree::traversal: prune a node whose box lies wholly outside one plane.
class CollectInCell {
 public:
  CollectInCell(Iterator first, std::vector<int>& out) : first_(first), out_(out) {}
  bool go_further() const { return true; }
  template <typename Node>
  bool do_intersect(const CellQuery& q, const Node& node) const {
    const CGAL::Bbox_3& b = node.bbox();
    for (std::size_t k = 0; k < q.count; ++k) {
      // The box corner lowest along the plane's normal: if even it is outside, all of the box is.
      const Vec3& n = q.planes[k].normal;
      const double lowest = (n[0] > 0 ? n[0] * b.xmin() : n[0] * b.xmax()) +
                            (n[1] > 0 ? n[1] * b.ymin() : n[1] * b.ymax()) +
                            (n[2] > 0 ? n[2] * b.zmin() : n[2] * b.zmax());
      if (lowest > q.planes[k].offset) return false;
    }
    return true;
  }
  void intersection(const CellQuery& q, const Primitive& primitive) {
    const Triangle& t = *primitive.id();
    for (std::size_t k = 0; k < q.count; ++k) {
      bool outside = true;
      for (int c = 0; c < 3 && outside; ++c) outside = q.planes[k].side(Vec3(t[c].x(), t[c].y(), t[c].z())) > 0;
      if (outside) return;
    }
    out_.push_back(static_cast<int>(primitive.id() - first_));
  }

 private:
  Iterator first_;
  std::vector<int>& out_;
};

}  // namespace

void SoupTree::triangles_in_cell(const std::vector<BisectorPlane>& planes, std::size_t count,
                                 std::vector<int>& out) const {
  out.clear();
  CollectInCell collect(tree_->triangles.begin(), out);
  tree_->tree.traversal(CellQuery{planes, count}, collect);
  std::sort(out.begin(), out.end());  // the soup's order, so that sums do not depend on the tree's
}

int SoupTree::winding_number(const Vec3& y) const {
  std::vector<Primitive::Id> hits;
  for (const auto& d : ray_directions) {
    hits.clear();
    const Kernel::Ray_3 ray(point(y), Kernel::Vector_3(d[0], d[1], d[2]));
    tree_->tree.all_intersected_primitives(ray, std::back_inserter(hits));
    int winding = 0;
    bool grazing = false;
    for (const auto& id : hits) {
      const Triangle& t = *id;
      // The ray crosses the triangle's interior iff it passes strictly on one side of each edge: all three
      // orientations of (y, y + d, edge) agree; a zero means it grazes an edge or a corner.
      const Kernel::Point_3 far = point(y + Vec3(d[0], d[1], d[2]));
      int sides[3];
      for (int e = 0; e < 3; ++e) sides[e] = CGAL::orientation(point(y), far, t[e], t[(e + 1) % 3]);
      if (sides[0] == 0 || sides[1] == 0 || sides[2] == 0) {
        grazing = true;
        break;
      }
      if (sides[0] != sides[1] || sides[1] != sides[2]) continue;  // a degenerate (flat) triangle
      const double along = CGAL::cross_product(t[1] - t[0], t[2] - t[0]) * Kernel::Vector_3(d[0], d[1], d[2]);
      if (along != 0) winding += along > 0 ? 1 : -1;
    }
    if (!grazing) return winding;
  }
  return 0;  // every direction grazed an edge: y lies on the soup itself, where w is not defined
}

}  // namespace graphcvt
