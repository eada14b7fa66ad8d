#include "graphcvt/domain.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "graphcvt/soup_tree.h"

namespace graphcvt {

double signed_volume(const Points& V, const Triangles& T) {
  double six_volume = 0;
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const Vec3 a = V.row(T(t, 0)), b = V.row(T(t, 1)), c = V.row(T(t, 2));
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

bool is_closed(const Points& V, const Triangles& T) {
  // One id per distinct position: sort the vertices lexicographically and number the runs of equal rows.
  std::vector<int> order(V.rows());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return V(a, 0) < V(b, 0) ||
           (V(a, 0) == V(b, 0) && (V(a, 1) < V(b, 1) || (V(a, 1) == V(b, 1) && V(a, 2) < V(b, 2))));
  });
  std::vector<int> id(V.rows());
  int next = -1;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i == 0 || V.row(order[i]) != V.row(order[i - 1])) ++next;
    id[order[i]] = next;
  }
  // Each directed edge as (smaller id, larger id) with +1 or -1 for its direction; every group must sum to 0.
  std::vector<std::pair<std::pair<int, int>, int>> edges;
  edges.reserve(3 * T.rows());
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (int c = 0; c < 3; ++c) {
      const int a = id[T(t, c)], b = id[T(t, (c + 1) % 3)];
      if (a != b) edges.push_back({{std::min(a, b), std::max(a, b)}, a < b ? 1 : -1});
    }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    int balance = 0;
    std::size_t j = i;
    for (; j < edges.size() && edges[j].first == edges[i].first; ++j) balance += edges[j].second;
    if (balance != 0) return false;
    i = j;
  }
  return true;
}

void validate_soup(const Points& V, const Triangles& T) {
  if (V.rows() == 0) throw std::invalid_argument("mesh has no vertices");
  if (T.rows() == 0) throw std::invalid_argument("mesh has no triangles");
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (!V.row(i).allFinite())
      throw std::invalid_argument("mesh vertex " + std::to_string(i) + " has a non-finite coordinate");
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (int c = 0; c < 3; ++c)
      if (T(t, c) < 0 || T(t, c) >= V.rows())
        throw std::invalid_argument("mesh triangle " + std::to_string(t) + " has vertex index " +
                                    std::to_string(T(t, c)) + " out of range [0, " + std::to_string(V.rows()) + ")");
}

std::pair<Vec3, Vec3> soup_bounding_box(const Points& V, const Triangles& T) {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    for (int c = 0; c < 3; ++c) {
      lo = lo.cwiseMin(V.row(T(t, c)).transpose());
      hi = hi.cwiseMax(V.row(T(t, c)).transpose());
    }
  return {lo, hi};
}

Domain prepare_domain(const Points& V, const Triangles& T, bool with_tree) {
  validate_soup(V, T);
  Domain domain;
  std::tie(domain.bbox_min, domain.bbox_max) = soup_bounding_box(V, T);
  const double diagonal = domain.bbox_diagonal();
  const double volume = signed_volume(V, T);
  if (!(std::abs(volume) > 1e-9 * diagonal * diagonal * diagonal))
    throw std::invalid_argument("mesh encloses no volume (signed volume " + std::to_string(volume) +
                                "): it must be a closed surface, or a soup of closed pieces");
  domain.flipped = volume < 0;
  domain.volume = std::abs(volume);
  if (domain.flipped) domain.warnings.push_back("mesh faces inward (negative volume); its triangles were flipped");

  // Flipping swaps two corners, which reverses every triangle's orientation.
  const int second = domain.flipped ? 2 : 1, third = domain.flipped ? 1 : 2;
  domain.corners.resize(static_cast<std::size_t>(T.rows()) * 9);
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const int corner_vertex[3] = {T(t, 0), T(t, second), T(t, third)};
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) domain.corners[t * 9 + c * 3 + k] = V(corner_vertex[c], k);
  }
  if (!with_tree) return domain;
  domain.indexed = true;
  domain.closed = is_closed(V, T);
  if (domain.closed) domain.tree = std::make_shared<const SoupTree>(domain.corners);
  return domain;
}

}  // namespace graphcvt
