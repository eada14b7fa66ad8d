#include "graphcvt/mirrored_weights.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "graphcvt/domain.h"
#include "indexed_point_tree.h"
#include "top_weights.h"

namespace graphcvt {

namespace {

constexpr double vertex_tolerance = 1e-5;  // of the diagonal: a vertex's image found among the vertices

double distance_to_image(const std::pair<Vec3, Vec3>& bone, const std::pair<Vec3, Vec3>& other,
                         const MirrorPlane& plane) {
  return std::max((other.first - plane.mirrored(bone.first)).norm(),
                  (other.second - plane.mirrored(bone.second)).norm());
}

}  // namespace

std::vector<int> group_mates(const std::vector<std::string>& names, const std::vector<std::pair<Vec3, Vec3>>& bones,
                             const MirrorPlane& plane, double tolerance) {
  std::vector<int> nearest(names.size(), -1);
  for (std::size_t g = 0; g < names.size(); ++g) {
    double best = tolerance;
    for (std::size_t h = 0; h < names.size(); ++h)
      if (const double off = distance_to_image(bones[g], bones[h], plane); off <= best)
        best = off, nearest[g] = static_cast<int>(h);
  }
  std::vector<int> mate(names.size(), -1);
  for (std::size_t g = 0; g < names.size(); ++g) {
    const std::string other = flipped_side_name(names[g]);
    if (const auto it = std::find(names.begin(), names.end(), other); !other.empty() && it != names.end()) {
      const int h = static_cast<int>(it - names.begin());
      if (distance_to_image(bones[g], bones[h], plane) <= tolerance) mate[g] = h;
    } else if (nearest[g] >= 0 && nearest[nearest[g]] == static_cast<int>(g)) {
      mate[g] = nearest[g];
    }
  }
  return mate;
}

bool mirror_weights(const Points& V, const Triangles& T, const MirrorPlane& plane, const std::vector<int>& mate,
                    VertexWeights& weights) {
  if (V.rows() == 0) return true;
  for (Eigen::Index i = 0; i < weights.segment.rows(); ++i)
    for (int k = 0; k < weights_per_vertex; ++k)
      if (const int g = weights.segment(i, k); g >= 0 && (g >= static_cast<int>(mate.size()) || mate[g] < 0))
        return false;
  const auto [lo, hi] = soup_bounding_box(V, T);
  const double diagonal = (hi - lo).norm();

  std::vector<indexed_points::Point> points;
  std::vector<int> index(V.rows());
  points.reserve(V.rows());
  for (Eigen::Index i = 0; i < V.rows(); ++i) points.emplace_back(V(i, 0), V(i, 1), V(i, 2)), index[i] = i;
  const indexed_points::Tree tree = indexed_points::tree_of(points, index);

  TopWeights mean(static_cast<int>(V.rows()));
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const Vec3 image = plane.mirrored(V.row(i).transpose());
    const indexed_points::NearestSearch search(tree, indexed_points::Point(image.x(), image.y(), image.z()), 1);
    const auto& [nearest, squared_distance] = *search.begin();
    const int j = boost::get<1>(nearest);
    const bool mirrored = squared_distance <= std::pow(vertex_tolerance * diagonal, 2);
    std::map<int, double> sum;  // by group, in order: the smaller group first among equal weights
    for (int k = 0; k < weights_per_vertex; ++k) {
      if (weights.segment(i, k) >= 0)
        sum[weights.segment(i, k)] += mirrored ? 0.5 * weights.weight(i, k) : weights.weight(i, k);
      if (mirrored && weights.segment(j, k) >= 0) sum[mate[weights.segment(j, k)]] += 0.5 * weights.weight(j, k);
    }
    for (const auto& [group, weight] : sum) mean.offer(static_cast<int>(i), group, weight);
  }
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    mean.write(static_cast<int>(i), weights.segment.row(i), weights.weight.row(i));
  return true;
}

}  // namespace graphcvt
