#include "graphcvt/joint_caps.h"

#include <algorithm>
#include <unordered_map>

#include "graphcvt/soup_tree.h"
#include "graphcvt/surface_heat.h"

namespace graphcvt {

std::vector<int> joint_cap_owners(const Points& V, const Triangles& T, const std::vector<CapJoint>& joints) {
  std::vector<int> owners(V.rows(), -1);
  double largest = 0;
  for (const CapJoint& joint : joints)
    if (joint.owner >= 0) largest = std::max(largest, joint.largest_cap);
  if (largest <= 0) return owners;

  const std::vector<int> piece = surface_pieces(V, T);
  std::unordered_map<int, std::vector<Eigen::Index>> triangles_of;  // per piece
  for (Eigen::Index t = 0; t < T.rows(); ++t) triangles_of[piece[T(t, 0)]].push_back(t);
  std::unordered_map<int, int> owner_of;
  for (const auto& [p, triangles] : triangles_of) {
    Vec3 lo = V.row(T(triangles[0], 0)), hi = lo;
    std::vector<double> corners;
    corners.reserve(9 * triangles.size());
    for (Eigen::Index t : triangles)
      for (int c = 0; c < 3; ++c) {
        const Vec3 x = V.row(T(t, c));
        lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
        corners.insert(corners.end(), {x.x(), x.y(), x.z()});
      }
    const double size = (hi - lo).norm();
    if (!(size < largest)) continue;
    const SoupTree tree(corners);
    int inside = 0, found = -1;
    for (std::size_t j = 0; j < joints.size() && inside < 2; ++j) {
      const Vec3& x = joints[j].position;
      if ((x.array() < lo.array()).any() || (x.array() > hi.array()).any()) continue;
      if (tree.winding_number(corners, x) != 0) ++inside, found = static_cast<int>(j);
    }
    if (inside == 1 && joints[found].owner >= 0 && size < joints[found].largest_cap) owner_of[p] = joints[found].owner;
  }
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (const auto it = owner_of.find(piece[i]); it != owner_of.end()) owners[i] = it->second;
  return owners;
}

}  // namespace graphcvt
