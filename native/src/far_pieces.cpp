#include "graphcvt/far_pieces.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>
#include <vector>

#include "graphcvt/domain.h"
#include "graphcvt/surface_heat.h"

namespace graphcvt {

namespace {

// The value below which `share` of the total weight lies.
double weighted_quantile(std::vector<std::pair<double, double>> value_weight, double share) {
  std::sort(value_weight.begin(), value_weight.end());
  double total = 0;
  for (const auto& vw : value_weight) total += vw.second;
  double below = 0;
  for (const auto& [value, weight] : value_weight) {
    below += weight;
    if (below >= share * total) return value;
  }
  return value_weight.back().first;
}

struct Box {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  void add(const Vec3& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  void add(const Box& b) { lo = lo.cwiseMin(b.lo), hi = hi.cwiseMax(b.hi); }
  bool meets(const Box& b) const { return (lo.array() <= b.hi.array()).all() && (b.lo.array() <= hi.array()).all(); }
  double diagonal() const { return (hi - lo).norm(); }
};

}  // namespace

std::optional<FarPieces> far_pieces(const Points& V, const Triangles& T, double core_margin, double growth) {
  if (T.rows() == 0) return std::nullopt;
  std::vector<double> area(T.rows());
  std::vector<Vec3> centroid(T.rows());
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const Vec3 a = V.row(T(t, 0)), b = V.row(T(t, 1)), c = V.row(T(t, 2));
    area[t] = 0.5 * (b - a).cross(c - a).norm();
    centroid[t] = (a + b + c) / 3;
  }
  const double total_area = std::accumulate(area.begin(), area.end(), 0.0);
  if (!(total_area > 0)) return std::nullopt;  // the domain names a soup of no area
  Box core;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<std::pair<double, double>> values(T.rows());
    for (Eigen::Index t = 0; t < T.rows(); ++t) values[t] = {centroid[t][axis], area[t]};
    core.lo[axis] = weighted_quantile(values, 0.01);
    core.hi[axis] = weighted_quantile(values, 0.99);
  }
  const Vec3 margin = Vec3::Constant(core_margin * core.diagonal());
  core.lo -= margin, core.hi += margin;

  const std::vector<int> piece = surface_pieces(V, T);
  std::unordered_map<int, Box> boxes;
  std::unordered_map<int, double> areas;
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    Box& box = boxes[piece[T(t, 0)]];
    for (int c = 0; c < 3; ++c) box.add(Vec3(V.row(T(t, c))));
    areas[piece[T(t, 0)]] += area[t];
  }
  FarPieces far;
  Box kept, all;
  int largest = -1;
  for (const auto& [id, box] : boxes) {
    all.add(box);
    if (box.meets(core)) {
      kept.add(box);
      continue;
    }
    ++far.pieces;
    far.area_share += areas[id] / total_area;
    if (largest < 0 || areas[id] > areas[largest]) largest = id;
  }
  if (far.pieces == 0 || !(kept.diagonal() > 0)) return std::nullopt;
  far.box_growth = all.diagonal() / kept.diagonal();
  if (!(far.box_growth > growth)) return std::nullopt;
  for (Eigen::Index t = 0; t < T.rows(); ++t)
    if (!boxes[piece[T(t, 0)]].meets(core)) ++far.triangles;
  far.around = 0.5 * (boxes[largest].lo + boxes[largest].hi);
  return far;
}

}  // namespace graphcvt
