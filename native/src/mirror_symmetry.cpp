#include "graphcvt/mirror_symmetry.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <numeric>
#include <vector>

#include "graphcvt/domain.h"
#include "graphcvt/surface_distance.h"
#include "indexed_point_tree.h"

namespace graphcvt {

namespace {

bool is_separator(char c) { return c == '.' || c == '_' || c == '-' || c == ' '; }

char flipped_side_letter(char c) {
  switch (c) {
    case 'l':
      return 'r';
    case 'r':
      return 'l';
    case 'L':
      return 'R';
    case 'R':
      return 'L';
    default:
      return 0;
  }
}

// "left" in the case style of `word` ("right", "Right" or "RIGHT"), or the other way round.
std::string flipped_side_word(const std::string& word) {
  std::string other = std::tolower(static_cast<unsigned char>(word[0])) == 'r' ? "left" : "right";
  if (std::isupper(static_cast<unsigned char>(word[0]))) other[0] = static_cast<char>(std::toupper(other[0]));
  if (word.size() > 1 && std::isupper(static_cast<unsigned char>(word[1])))
    std::transform(other.begin(), other.end(), other.begin(), [](char c) { return std::toupper(c); });
  return other;
}

bool equal_ignoring_case(const std::string& a, std::size_t at, const std::string& word) {
  if (at + word.size() > a.size()) return false;
  for (std::size_t k = 0; k < word.size(); ++k)
    if (std::tolower(static_cast<unsigned char>(a[at + k])) != word[k]) return false;
  return true;
}

// A plane through the area centroid is where the surface's mirror images meet only to within what its asymmetric
// parts shift that centroid (a small piece beside a character moved it 5e-4 of its size), and vertices matched
// across it to 1e-5 of the diagonal (the mirrored weights) then found none: the offset is taken again as the
// median midpoint of the probes and the vertices nearest their images, over the better-matched half of them.
double midway(const MirrorPlane& plane, const std::vector<Vec3>& probes, const Points& V) {
  std::vector<indexed_points::Point> points;
  std::vector<int> index;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    points.emplace_back(V(i, 0), V(i, 1), V(i, 2)), index.push_back(static_cast<int>(i));
  const indexed_points::Tree tree = indexed_points::tree_of(points, index);
  std::vector<std::pair<double, double>> apart_midpoint;  // (how far the image is from its vertex, their midpoint)
  for (const Vec3& p : probes) {
    const Vec3 image = plane.mirrored(p);
    const indexed_points::NearestSearch search(tree, indexed_points::Point(image.x(), image.y(), image.z()), 1);
    const int j = boost::get<1>(search.begin()->first);
    apart_midpoint.emplace_back(search.begin()->second, 0.5 * (p[plane.axis] + V(j, plane.axis)));
  }
  std::sort(apart_midpoint.begin(), apart_midpoint.end());
  std::vector<double> midpoints;
  for (std::size_t k = 0; k < (apart_midpoint.size() + 1) / 2; ++k) midpoints.push_back(apart_midpoint[k].second);
  std::nth_element(midpoints.begin(), midpoints.begin() + midpoints.size() / 2, midpoints.end());
  return midpoints[midpoints.size() / 2];
}

}  // namespace

std::optional<MirrorPlane> mirror_plane(const Points& V, const Triangles& T, double tolerance, double min_share,
                                        int probes) {
  const SurfaceDistance distance(V, T);
  if (distance.empty()) return std::nullopt;
  return mirror_plane([&](const Vec3& p) { return distance(p) <= tolerance; }, V, T, min_share, probes);
}

std::optional<MirrorPlane> mirror_plane(const std::function<bool(const Vec3&)>& near_surface, const Points& V,
                                        const Triangles& T, double min_share, int probes) {
  if (V.rows() == 0 || T.rows() == 0) return std::nullopt;
  // The probes are vertices of triangles spread by area (met at even steps of the summed lumped areas |t|/3), as
  // the planes' second offset is the area centroid: a small piece dense in vertices, or far off, says little of the
  // surface's symmetry. Probed by vertex count, a copy of the bundled human at a hundredth of its size beside it held
  // half of the probes and switched Mirror off, and Facing then took the human's front-back plane for its
  // left-right one and turned its rig a quarter. Vertices, not points inside triangles: where two mirror images are
  // triangulated apart (a non-planar quad split along either diagonal) a triangle's centroid is off the other's
  // surface, and a low-poly bird had lost its plane so. (Loose vertices, in no face, have no area.)
  std::vector<double> lumped(V.rows(), 0.0);
  Vec3 moment = Vec3::Zero();
  double area = 0;
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const Vec3 a = V.row(T(t, 0)), b = V.row(T(t, 1)), c = V.row(T(t, 2));
    const double at = 0.5 * (b - a).cross(c - a).norm();
    moment += at * (a + b + c) / 3;
    area += at;
    for (int k = 0; k < 3; ++k) lumped[T(t, k)] += at / 3;
  }
  if (!(area > 0)) return std::nullopt;
  std::partial_sum(lumped.begin(), lumped.end(), lumped.begin());
  const int count = std::max(1, probes);
  std::vector<Vec3> probe_points;
  probe_points.reserve(count);
  for (int k = 0; k < count; ++k) {
    const double at = (k + 0.5) / count * lumped.back();
    const Eigen::Index i = std::min<Eigen::Index>(
        V.rows() - 1, std::lower_bound(lumped.begin(), lumped.end(), at) - lumped.begin());
    probe_points.push_back(V.row(i).transpose());
  }
  // Two planes per axis: through the bbox centre, and through the area centroid (which a small piece far off
  // hardly moves).
  const auto [lo, hi] = soup_bounding_box(V, T);
  const Vec3 centroid = moment / area;
  std::optional<MirrorPlane> best;
  double best_share = 0;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double offset : {0.5 * (lo[axis] + hi[axis]), centroid[axis]}) {
      const MirrorPlane plane{axis, offset};
      int matched = 0;
      for (const Vec3& p : probe_points) matched += near_surface(plane.mirrored(p));
      const double share = static_cast<double>(matched) / count;
      if (share >= min_share && share > best_share) best_share = share, best = plane;  // ties: the earlier one
    }
  }
  if (best && best->offset != 0.5 * (lo[best->axis] + hi[best->axis])) best->offset = midway(*best, probe_points, V);
  return best;
}

std::string flipped_side_name(const std::string& name) {
  std::string base = name, number;
  const std::size_t dot = name.rfind('.');
  if (!name.empty() && std::isdigit(static_cast<unsigned char>(name.back())) && dot != std::string::npos &&
      dot + 1 < name.size() && std::isdigit(static_cast<unsigned char>(name[dot + 1])))
    base = name.substr(0, dot), number = name.substr(dot);
  const std::size_t n = base.size();
  if (n > 1 && is_separator(base[n - 2]) && flipped_side_letter(base[n - 1]))
    return base.substr(0, n - 1) + flipped_side_letter(base[n - 1]) + number;
  if (n > 1 && is_separator(base[1]) && flipped_side_letter(base[0]))
    return flipped_side_letter(base[0]) + base.substr(1) + number;
  if (n > 5) {
    for (const std::string word : {"right", "left"}) {
      for (const std::size_t at : {std::size_t{0}, n - word.size()}) {
        if (equal_ignoring_case(base, at, word))
          return base.substr(0, at) + flipped_side_word(base.substr(at, word.size())) + base.substr(at + word.size()) +
                 number;
      }
    }
  }
  return {};
}

MirrorPairs mirror_pairs(const Points& X, const Segments& E, const MirrorPlane& plane, double tolerance,
                         const MirrorPairs& known, const std::vector<int>& unpaired) {
  const int n = static_cast<int>(X.rows());
  const auto apart = [&](int i, int j) { return (plane.mirrored(X.row(i)) - X.row(j).transpose()).norm(); };
  MirrorPairs pairs;
  std::vector<bool> open(n, true), on_plane(n, false);
  for (const auto& [i, j] : known) {
    if (i == j && apart(i, i) > tolerance) continue;  // a middle bone's joint far from the plane: a prop
    open[i] = open[j] = false;
    if (i == j)
      on_plane[i] = true;
    else
      pairs.emplace_back(i, j);
  }
  for (int i : unpaired) open[i] = false;  // (one in a known pair has been closed by it)
  // Each open joint's nearest mirror image among the open joints (itself included).
  std::vector<int> nearest(n, -1);
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n && open[i]; ++j)
      if (open[j] && apart(i, j) < distance[i]) distance[i] = apart(i, j), nearest[i] = j;
  // A joint's image ends as many bones: a wing tip is not the image of the other wing's fourth joint.
  std::vector<int> valence(n, 0);
  for (Eigen::Index e = 0; e < E.rows(); ++e) ++valence[E(e, 0)], ++valence[E(e, 1)];
  for (int i = 0; i < n; ++i) {
    const int j = nearest[i];
    if (j == i && distance[i] <= tolerance) on_plane[i] = true;
    if (j > i && nearest[j] == i && distance[i] <= tolerance && valence[i] == valence[j]) pairs.emplace_back(i, j);
  }
  // A bone lying across the plane, short enough that both its ends pass for joints on it, would collapse: its ends
  // are each other's image instead.
  std::vector<bool> kept = on_plane;
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    const int a = E(e, 0), b = E(e, 1);
    if (!kept[a] || !kept[b] || a == b) continue;
    Vec3 along = X.row(b) - X.row(a);
    const double length = along.norm();
    along[plane.axis] = 0;
    if (along.norm() < 0.5 * length) kept[a] = kept[b] = false, pairs.emplace_back(std::min(a, b), std::max(a, b));
  }
  for (int i = 0; i < n; ++i)
    if (kept[i]) pairs.emplace_back(i, i);
  return pairs;
}

Points symmetrised(const Points& X, const MirrorPairs& pairs, const MirrorPlane& plane,
                   const std::vector<bool>& fixed) {
  const int n = static_cast<int>(X.rows());
  std::vector<std::vector<int>> tied(n);
  for (const auto& [i, j] : pairs) tied[i].push_back(j), tied[j].push_back(i);
  std::vector<int> side(n, -1);
  Points Y = X;
  for (int root = 0; root < n; ++root) {
    if (side[root] >= 0 || tied[root].empty()) continue;
    // The group of joints tied to root, breadth first, each given a side (a pair flips it).
    std::vector<int> group{root};
    side[root] = 0;
    bool on_plane = false, held = false;
    for (std::size_t k = 0; k < group.size(); ++k) {
      const int i = group[k];
      held = held || (i < static_cast<int>(fixed.size()) && fixed[i]);
      for (int j : tied[i]) {
        if (side[j] < 0) side[j] = 1 - side[i], group.push_back(j);
        on_plane = on_plane || side[j] == side[i];  // tied to its own side, or to itself
      }
    }
    if (held) continue;
    if (on_plane) {
      for (int i : group) Y(i, plane.axis) = plane.offset;
      continue;
    }
    // Each side moves rigidly, keeping its joints' offsets (a link), until the sides' means are mirror images.
    Vec3 mean[2] = {Vec3::Zero(), Vec3::Zero()};
    int count[2] = {0, 0};
    for (int i : group) mean[side[i]] += Vec3(X.row(i)), ++count[side[i]];
    for (int s : {0, 1}) mean[s] /= count[s];
    const Vec3 p = (count[0] * mean[0] + count[1] * plane.mirrored(mean[1])) / (count[0] + count[1]);
    const Vec3 shift[2] = {p - mean[0], plane.mirrored(p) - mean[1]};
    for (int i : group) {
      if (count[side[i]] == 1)
        Y.row(i) = side[i] == 0 ? p : plane.mirrored(p);  // exactly, not by the shift
      else
        Y.row(i) += shift[side[i]].transpose();
    }
  }
  return Y;
}

}  // namespace graphcvt
