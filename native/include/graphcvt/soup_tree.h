// A bounding volume hierarchy over the soup's triangles (CGAL AABB tree): which triangles are near a box, and
// the winding number of the soup about a point.
#pragma once

#include <memory>
#include <vector>

#include "graphcvt/clip_plane.h"
#include "graphcvt/types.h"

namespace graphcvt {

class SoupTree {
 public:
  // @param[in] corners  #T*9 triangle corners, outward orientation (Domain::corners)
  explicit SoupTree(const std::vector<double>& corners);
  ~SoupTree();

  // Indices of the triangles not wholly outside one of the half-spaces `planes[0..count)` (a superset of those
  // that meet their intersection): the tree is walked with each node's box tested against every plane.
  void triangles_in_cell(const std::vector<BisectorPlane>& planes, std::size_t count, std::vector<int>& out) const;

  // w(y) = number of times the soup winds around y: the signed count of its triangles that a ray from y crosses
  // (+1 where it leaves through a face, -1 where it enters). 1 inside a closed outward solid, 0 outside, 2 where two
  // pieces overlap. The ray's direction is generic, and a ray that grazes an edge is cast again in another one.
  int winding_number(const Vec3& y) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace graphcvt
