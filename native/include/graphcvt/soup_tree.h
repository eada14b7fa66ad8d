// A bounding volume hierarchy over the soup's triangles whose nodes carry moment sums: the 20 numbers that give,
// for any apex p, the mass, first moment and Lloyd energy of the oriented tetrahedra (p, a, b, c) over all of a
// node's triangles (section 4.3) in O(1). A cell then pays for the triangles its boundary crosses, not for all.
#pragma once

#include <vector>

#include "graphcvt/cell_moments.h"
#include "graphcvt/clip_plane.h"
#include "graphcvt/types.h"

namespace graphcvt {

// Sums over a set of triangles (a, b, c) of D = det(a, b, c), N = a x b + b x c + c x a, s = a + b + c and
// A = |a|^2 + |b|^2 + |c|^2 + a.b + b.c + c.a. With V = (D - p.N)/6 the tetrahedron (p, a, b, c) has
// mass V, first moment V (p + s)/4 and energy V/10 (A - 4 p.s + 6 |p|^2), so the set's moments are
// mass = (sum D - p.sum N)/6, first = ((sum D - p.sum N) p + sum D s - M p)/24 with M = sum s N^T,
// energy = (sum DA - 4 p.sum Ds + 6|p|^2 sum D - p.sum AN + 4 p^T M p - 6|p|^2 p.sum N)/60.
struct MomentSums {
  double D = 0, DA = 0;
  Vec3 N = Vec3::Zero(), Ds = Vec3::Zero(), AN = Vec3::Zero();
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();

  void add_triangle(const Vec3& a, const Vec3& b, const Vec3& c);
  void add(const MomentSums& other);
  // Adds the moments of the tetrahedra from apex p over the summed triangles.
  void add_to(const Vec3& p, CellMoments& moments) const;
};

class SoupTree {
 public:
  // @param[in,out] corners  #T*9 triangle corners, outward orientation (Domain::corners), reordered so that each
  // node's triangles are contiguous (a cell's triangles are then read from memory in runs, not scattered); the
  // queries take the same array again, so that the tree holds no reference into the Domain that owns both.
  explicit SoupTree(std::vector<double>& corners);

  // For the cell of p bounded by planes[0..count): adds the moments of every node wholly inside it and calls
  // `crossing(t, planes_to_clip, n)` for each triangle of the nodes that cross some of its planes, with the indices
  // of those planes (nearest first; the triangle is inside the others). Nodes wholly outside one plane are skipped.
  template <typename Crossing>
  void visit_cell(const std::vector<BisectorPlane>& planes, std::size_t count, const Vec3& p, CellMoments& inside,
                  Crossing&& crossing) const;

  // w(y) = number of times the soup winds around y: the signed count of its triangles that a ray from y crosses
  // (+1 where it leaves through a face, -1 where it enters). 1 inside a closed outward solid, 0 outside, 2 where two
  // pieces overlap. The ray's direction is generic, and a ray that grazes an edge is cast again in another one.
  int winding_number(const std::vector<double>& corners, const Vec3& y) const;

  // Whether some triangle (of non-zero area) lies within `distance` of y: Mirror's test, on the tree that is
  // already there (a second tree over a million triangles, CGAL's, took 70 MB more).
  bool near(const std::vector<double>& corners, const Vec3& y, double distance) const;
  // The nearest point of the triangles (of non-zero area) to y; y itself if there is none.
  Vec3 closest_point(const std::vector<double>& corners, const Vec3& y) const;

 private:
  struct Node {
    Vec3 lo, hi;
    int left = -1, right = -1;  // children, or -1 for a leaf
    int begin = 0, end = 0;     // range of triangles in the reordered corners
    MomentSums sums;
  };
  int build(const std::vector<double>& corners, int begin, int end);
  // Calls `triangle(t)` (a CGAL Triangle_3) for each triangle of non-zero area in the leaves whose box lies within
  // sqrt(reach) of y, which the call may lower; it stops where `triangle` returns true.
  template <typename Triangle>
  void triangles_within(const std::vector<double>& corners, const Vec3& y, double& reach, Triangle&& triangle) const;
  // Appends to `active` the planes among active[first, first + size) that the node's box straddles; false if the
  // box is wholly outside one of them.
  static bool straddled_planes(const Node& node, const std::vector<BisectorPlane>& planes, std::vector<int>& active,
                               int first, int size);

  std::vector<int> order_;  // while building: triangle indices, grouped by node
  std::vector<Node> nodes_;
};

template <typename Crossing>
void SoupTree::visit_cell(const std::vector<BisectorPlane>& planes, std::size_t count, const Vec3& p,
                          CellMoments& inside, Crossing&& crossing) const {
  // Each stacked node carries the planes its parent straddles (a range of `active`): the others hold the parent's
  // box, and so the node's, wholly inside, and need no test further down.
  struct Entry {
    int node, first, size;
  };
  thread_local std::vector<int> active;
  thread_local std::vector<Entry> stack;
  active.resize(count);
  for (std::size_t k = 0; k < count; ++k) active[k] = static_cast<int>(k);
  stack.assign(1, Entry{0, 0, static_cast<int>(count)});
  while (!stack.empty()) {
    const Entry entry = stack.back();
    stack.pop_back();
    const Node& node = nodes_[entry.node];
    const int first = static_cast<int>(active.size());
    if (!straddled_planes(node, planes, active, entry.first, entry.size)) continue;  // wholly outside one plane
    const int size = static_cast<int>(active.size()) - first;
    if (size == 0) {
      node.sums.add_to(p, inside);
    } else if (node.left < 0) {
      for (int i = node.begin; i < node.end; ++i) crossing(i, &active[first], size);
    } else {
      stack.push_back({node.right, first, size});
      stack.push_back({node.left, first, size});
    }
  }
}

}  // namespace graphcvt
