#include "graphcvt/surface_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <limits>

namespace graphcvt {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using TriangleList = std::vector<Kernel::Triangle_3>;
using AABBTree =
    CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, TriangleList::const_iterator>>>;

Kernel::Point_3 point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

struct SurfaceDistance::Tree {
  TriangleList triangles;
  AABBTree tree;

  void add(const Vec3& a, const Vec3& b, const Vec3& c) {
    if ((b - a).cross(c - a).squaredNorm() > 0) triangles.emplace_back(point(a), point(b), point(c));
  }
  void build() {
    tree.insert(triangles.begin(), triangles.end());
    if (!triangles.empty()) tree.accelerate_distance_queries();
  }
};

SurfaceDistance::SurfaceDistance(const std::vector<double>& corners) : tree_(std::make_unique<Tree>()) {
  for (std::size_t t = 0; t + 9 <= corners.size(); t += 9)
    tree_->add(Vec3(&corners[t]), Vec3(&corners[t + 3]), Vec3(&corners[t + 6]));
  tree_->build();
}

SurfaceDistance::SurfaceDistance(const Points& V, const Triangles& T) : tree_(std::make_unique<Tree>()) {
  for (Eigen::Index t = 0; t < T.rows(); ++t) tree_->add(V.row(T(t, 0)), V.row(T(t, 1)), V.row(T(t, 2)));
  tree_->build();
}

SurfaceDistance::~SurfaceDistance() = default;
SurfaceDistance::SurfaceDistance(SurfaceDistance&&) noexcept = default;

bool SurfaceDistance::empty() const { return tree_->triangles.empty(); }

double SurfaceDistance::operator()(const Vec3& p) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  return std::sqrt(tree_->tree.squared_distance(point(p)));
}

}  // namespace graphcvt
