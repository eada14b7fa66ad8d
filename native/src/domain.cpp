#include "graphcvt/domain.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "graphcvt/hole_filling.h"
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

bool is_closed(const Points& V, const Triangles& T) { return unmatched_edges(V, T).empty(); }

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

namespace {

// For a soup that encloses no volume: the one vertex of its triangles far beyond all the others, named, where there
// is one (Blender stores an infinite coordinate as 3.4e38, and one stray vertex at 1e30 made the soup's box so large
// that a whole body was "no volume"); else empty.
std::string stray_vertex_note(const Points& V, const Triangles& T) {
  std::vector<Eigen::Index> used(T.data(), T.data() + T.size());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  Vec3 middle;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> values;
    for (Eigen::Index i : used) values.push_back(V(i, axis));
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    middle[axis] = values[values.size() / 2];
  }
  std::vector<double> distances;
  for (Eigen::Index i : used) distances.push_back((V.row(i).transpose() - middle).norm());
  const auto farthest = std::max_element(distances.begin(), distances.end());
  std::vector<double> sorted = distances;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double typical = sorted[sorted.size() / 2];
  if (!(*farthest > 1000 * typical)) return "";  // (most may coincide to rounding beside a vertex at 1e30)
  return "; vertex " + std::to_string(used[farthest - distances.begin()]) +
         " lies over 1000 times as far from the middle of the others as most of them: a stray vertex?";
}

}  // namespace

Domain prepare_domain(const Points& V, const Triangles& soup, bool with_tree) {
  validate_soup(V, soup);
  Domain domain;
  std::tie(domain.bbox_min, domain.bbox_max) = soup_bounding_box(V, soup);
  // The soup's holes closed (hole_filling.h): Omega is then the inside of a closed soup, whatever the method.
  const HoleFill fill = fill_holes(V, soup);
  Triangles T(soup.rows() + fill.triangles.rows(), 3);
  T << soup, fill.triangles;
  if (fill.holes > 0)
    domain.warnings.push_back("mesh has " + std::to_string(fill.holes) + (fill.holes == 1 ? " hole" : " holes") + " (" +
                              std::to_string(fill.edges) +
                              " edges without a matching edge the other way); they were closed for its inside");
  const double diagonal = domain.bbox_diagonal();
  const double volume = signed_volume(V, T);
  if (!(std::abs(volume) > 1e-9 * diagonal * diagonal * diagonal)) {
    char text[64];  // as a share of the bbox diagonal cubed: pieces far apart have a tiny one
    std::snprintf(text, sizeof text, "%.3g", volume / (diagonal * diagonal * diagonal));
    throw std::invalid_argument("mesh encloses no volume (signed volume " + std::string(text) +
                                " of its bounding box's diagonal cubed; at least 1e-09 is needed): it must be a "
                                "closed surface, or a soup of closed pieces not far apart" +
                                stray_vertex_note(V, soup));
  }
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
  domain.closed = fill.holes == 0 || is_closed(V, T);  // closed by construction; checked again where it was filled
  if (domain.closed) domain.tree = std::make_shared<const SoupTree>(domain.corners);
  return domain;
}

}  // namespace graphcvt
