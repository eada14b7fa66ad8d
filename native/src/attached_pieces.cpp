#include "graphcvt/attached_pieces.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_incremental_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <boost/iterator/zip_iterator.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "graphcvt/surface_heat.h"

namespace graphcvt {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using PointAndVertex = boost::tuple<Point, int>;
using Traits = CGAL::Search_traits_adapter<PointAndVertex, CGAL::Nth_of_tuple_property_map<0, PointAndVertex>,
                                           CGAL::Search_traits_3<Kernel>>;
using NearestFirst = CGAL::Orthogonal_incremental_neighbor_search<Traits>;
using Tree = NearestFirst::Tree;

constexpr int samples_per_piece = 64;
// Vertices visited, nearest first, before a search gives up: a vertex deep in a large piece has no other piece
// near it, which is all the tests below ask.
constexpr int search_limit = 256;

struct Piece {
  std::vector<int> vertices, sampled;  // sampled: up to samples_per_piece of them, spread over the list
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  bool attached = false;
};

double median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

double distance_to_segments(const Vec3& p, const Points& X, const Segments& E) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    const Vec3 a = X.row(E(e, 0)), u = X.row(E(e, 1)) - X.row(E(e, 0));
    const double t = u.squaredNorm() > 0 ? std::clamp((p - a).dot(u) / u.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - a - t * u).norm());
  }
  return best;
}

// The nearest vertex to vertex i whose piece `counts` accepts: (distance, vertex), or (inf, -1) if none is among
// the search_limit nearest.
template <class Counts>
std::pair<double, int> nearest_accepted(const Tree& tree, const Points& V, int i, const Counts& counts) {
  NearestFirst search(tree, Point(V(i, 0), V(i, 1), V(i, 2)));
  int visited = 0;
  for (auto it = search.begin(); it != search.end() && visited < search_limit; ++it, ++visited)
    if (const int j = boost::get<1>(it->first); counts(j)) return {std::sqrt(it->second), j};
  return {std::numeric_limits<double>::infinity(), -1};
}

}  // namespace

std::vector<int> attached_piece_labels(const Points& V, const Triangles& T, const Points& X, const Segments& E,
                                       const std::vector<int>& labels) {
  if (labels.size() != static_cast<std::size_t>(V.rows()))
    throw std::invalid_argument("attached pieces: " + std::to_string(labels.size()) + " labels for " +
                                std::to_string(V.rows()) + " vertices");
  std::vector<int> result(V.rows(), -1);
  if (E.rows() == 0) return result;
  const std::vector<int> piece_of = surface_pieces(V, T);
  std::map<int, std::size_t> index;
  std::vector<Piece> pieces;
  std::vector<int> piece(V.rows());  // per vertex, its index into `pieces`
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const auto [it, added] = index.emplace(piece_of[i], pieces.size());
    if (added) pieces.emplace_back();
    piece[i] = static_cast<int>(it->second);
    Piece& p = pieces[it->second];
    p.vertices.push_back(static_cast<int>(i));
    p.lo = p.lo.cwiseMin(V.row(i).transpose()), p.hi = p.hi.cwiseMax(V.row(i).transpose());
  }
  if (pieces.size() < 2) return result;
  for (Piece& p : pieces) {
    const std::size_t n = p.vertices.size(), step = (n + samples_per_piece - 1) / samples_per_piece;
    for (std::size_t k = 0; k < n; k += step) p.sampled.push_back(p.vertices[k]);
  }
  std::vector<Point> points;
  std::vector<int> ids(V.rows());
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    points.emplace_back(V(i, 0), V(i, 1), V(i, 2)), ids[i] = static_cast<int>(i);
  const Tree tree(boost::make_zip_iterator(boost::make_tuple(points.begin(), ids.begin())),
                  boost::make_zip_iterator(boost::make_tuple(points.end(), ids.end())));

  for (std::size_t p = 0; p < pieces.size(); ++p) {
    std::vector<double> to_segments, to_others;
    for (int i : pieces[p].sampled) to_segments.push_back(distance_to_segments(V.row(i).transpose(), X, E));
    const double segment = median(to_segments);
    if (!(segment > 0.5 * (pieces[p].hi - pieces[p].lo).norm())) continue;  // a segment runs through it
    for (int i : pieces[p].sampled)
      to_others.push_back(nearest_accepted(tree, V, i, [&](int j) { return piece[j] != static_cast<int>(p); }).first);
    pieces[p].attached = median(to_others) < 0.5 * segment;
  }
  for (const Piece& p : pieces) {
    if (!p.attached) continue;
    std::map<int, int> votes;
    for (int i : p.sampled) {
      const int host = nearest_accepted(tree, V, i, [&](int j) { return !pieces[piece[j]].attached; }).second;
      if (host >= 0 && labels[host] >= 0) ++votes[labels[host]];
    }
    if (votes.empty()) continue;
    const int label = std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) {
                        return a.second < b.second;
                      })->first;
    for (int i : p.vertices) result[i] = label;
  }
  return result;
}

}  // namespace graphcvt
