// Distance from a point to a triangle soup's surface: a CGAL AABB tree of its triangles, built once.
#pragma once

#include <memory>
#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

class SurfaceDistance {
 public:
  // @param corners  #T*9 triangle corners (Domain::corners); triangles of zero area are left out
  explicit SurfaceDistance(const std::vector<double>& corners);
  SurfaceDistance(const Points& V, const Triangles& T);
  ~SurfaceDistance();
  SurfaceDistance(SurfaceDistance&&) noexcept;

  bool empty() const;
  // The distance from p to the nearest triangle; infinity when there is none.
  double operator()(const Vec3& p) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace graphcvt
