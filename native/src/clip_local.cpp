#include "graphcvt/clip_local.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>

#include "graphcvt/soup_tree.h"

namespace graphcvt {

namespace {

using Scratch = LocalClipScratch;

// Clips triangle t by the bisector planes it may cross (it is inside the others); integrates what survives and records
// its cuts and their ends on facet edges. The kept polygon walks a cut exit -> entry; the cap walks it entry -> exit
// (clip_plane.h).
void clip_triangle(const Domain& domain, std::size_t t, const Vec3& p, const int* planes_to_clip, int plane_count,
                   Scratch& s, CellMoments& moments) {
  const double* c = &domain.corners[9 * t];
  s.polygon.clear();
  for (int k = 0; k < 3; ++k) s.polygon.add(Eigen::Map<const Vec3>(c + 3 * k), unlabelled);
  for (int i = 0; i < plane_count; ++i) {
    const int k = planes_to_clip[i];
    const Clipped result = clip_labelled(s.polygon, s.planes[k], k, s.clipped, s.sides);
    if (result == Clipped::emptied) return;
    if (result == Clipped::cut) std::swap(s.polygon, s.clipped);
  }
  const std::vector<Vec3>& v = s.polygon.vertices;
  const std::vector<int>& label = s.polygon.edge_plane;
  const std::size_t n = v.size();
  for (std::size_t i = 1; i + 1 < n; ++i) moments.add_tetrahedron(p, v[0], v[i], v[i + 1]);
  for (std::size_t i = 0; i < n; ++i) {
    const int k = label[i];
    if (k == unlabelled) continue;
    const std::size_t next = (i + 1) % n, previous = (i + n - 1) % n;
    const Vec3& exit = v[i];
    const Vec3& entry = v[next];
    s.cuts[k].push_back(entry);
    s.cuts[k].push_back(exit);
    // Walking facet k's edge counter-clockwise: past a cap's exit the region is inside, past its entry outside.
    if (label[previous] != unlabelled) s.crossings[k].push_back({exit, +1});
    if (label[next] != unlabelled) s.crossings[k].push_back({entry, -1});
  }
}

// The crossings of facet f put on the facet edges they lie on, as (parameter along the edge, step), sorted. The
// edge is found by position, not by the plane labels: where several planes meet in one line (cocircular samples),
// rounding decides which of them bounds a facet there, and labels from two clippings need not agree.
void crossings_on_edges(std::size_t f, Scratch& s) {
  const LabelledPolygon& facet = s.polytope.facets[f];
  const std::size_t n = facet.vertices.size();
  auto& edges = s.edge_steps[f];
  edges.resize(n);
  for (auto& e : edges) e.clear();
  for (const auto& c : s.crossings[s.polytope.facet_plane[f]]) {
    std::size_t best = 0;
    double best_distance = INFINITY, best_t = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& u = facet.vertices[i];
      const Vec3 d = facet.vertices[(i + 1) % n] - u;
      const double length2 = d.squaredNorm();
      const double t = length2 > 0 ? std::clamp((c.point - u).dot(d) / length2, 0.0, 1.0) : 0.0;
      const double distance = (u + t * d - c.point).squaredNorm();
      if (distance < best_distance) best = i, best_distance = distance, best_t = t;
    }
    edges[best].emplace_back(best_t, c.step);
  }
  for (auto& e : edges) std::sort(e.begin(), e.end());
}

// w at every vertex of every facet: 0 where a facet meets the box, else from one ray, carried around each facet by
// the crossings and from facet to facet through shared vertices (matched by position).
void facet_windings(const Domain& domain, std::size_t bisector_count, Scratch& s) {
  const std::size_t facet_count = s.polytope.facet_plane.size();
  const double tolerance2 = std::pow(1e-9 * domain.bbox_diagonal(), 2);
  thread_local std::vector<std::pair<Vec3, int>> known;
  known.clear();
  auto find = [&](const Vec3& v) -> const int* {
    for (const auto& [point, w] : known)
      if ((point - v).squaredNorm() <= tolerance2) return &w;
    return nullptr;
  };
  auto is_box = [&](int plane) { return plane >= static_cast<int>(bisector_count); };
  std::vector<bool> walked(facet_count, false);
  std::size_t remaining = facet_count;
  while (remaining > 0) {
    bool progress = false;
    for (std::size_t f = 0; f < facet_count; ++f) {
      if (walked[f]) continue;
      const LabelledPolygon& facet = s.polytope.facets[f];
      const std::size_t n = facet.vertices.size();
      std::vector<int>& w = s.vertex_winding[f];
      w.assign(n, 0);
      std::size_t start = n;
      for (std::size_t i = 0; i < n && start == n; ++i)
        if (is_box(facet.edge_plane[i]) || is_box(facet.edge_plane[(i + n - 1) % n])) start = i;  // w = 0
      for (std::size_t i = 0; i < n && start == n; ++i)
        if (const int* known_w = find(facet.vertices[i])) start = i, w[i] = *known_w;
      if (start == n) continue;
      for (std::size_t step = 0; step + 1 < n; ++step) {
        const std::size_t i = (start + step) % n, j = (i + 1) % n;
        w[j] = w[i];
        for (const auto& [t, d] : s.edge_steps[f][i]) w[j] += d;
      }
      for (std::size_t i = 0; i < n; ++i)
        if (!find(facet.vertices[i])) known.emplace_back(facet.vertices[i], w[i]);
      walked[f] = true;
      --remaining;
      progress = true;
    }
    if (!progress) {
      // A cell inside the box whose facets reach no known vertex: ask the soup once.
      for (std::size_t f = 0; f < facet_count; ++f)
        if (!walked[f]) {
          const Vec3& v = s.polytope.facets[f].vertices[0];
          known.emplace_back(v, domain.tree->winding_number(domain.corners, v));
          break;
        }
    }
  }
}

// The facets' part: on each, the cap cuts and the edge pieces where w != 0, as a fan from the facet's first vertex.
void integrate_facets(const Vec3& p, Scratch& s, CellMoments& moments) {
  for (std::size_t f = 0; f < s.polytope.facet_plane.size(); ++f) {
    const LabelledPolygon& facet = s.polytope.facets[f];
    const Vec3& apex = facet.vertices[0];
    const std::vector<Vec3>& cuts = s.cuts[s.polytope.facet_plane[f]];
    for (std::size_t c = 0; c + 1 < cuts.size(); c += 2) moments.add_tetrahedron(p, apex, cuts[c], cuts[c + 1]);
    const std::size_t n = facet.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& u = facet.vertices[i];
      const Vec3& v = facet.vertices[(i + 1) % n];
      int w = s.vertex_winding[f][i];
      Vec3 from = u;
      for (const auto& [t, d] : s.edge_steps[f][i]) {
        const Vec3 to = u + t * (v - u);
        if (w != 0) moments.add_tetrahedron(p, apex, from, to, w);
        w += d;
        from = to;
      }
      if (w != 0) moments.add_tetrahedron(p, apex, from, v, w);
    }
  }
}

}  // namespace

CellMoments clip_cell_local(const Domain& domain, const Vec3& p, const std::vector<BisectorPlane>& planes,
                            LocalClipScratch& s) {
  const std::size_t m = planes.size();
  CellMoments moments;
  if (m == 0) {  // the only site: its cell is all of space
    for (std::size_t t = 0; t < domain.triangle_count(); ++t) {
      const double* c = &domain.corners[9 * t];
      moments.add_tetrahedron(p, Eigen::Map<const Vec3>(c), Eigen::Map<const Vec3>(c + 3),
                              Eigen::Map<const Vec3>(c + 6));
    }
    return moments;
  }
  s.planes = planes;
  const Vec3 margin = Vec3::Constant(0.01 * domain.bbox_diagonal());
  for (const BisectorPlane& face : box_planes(domain.bbox_min - margin, domain.bbox_max + margin))
    s.planes.push_back(face);
  cell_polytope(s.planes, m, s.polytope, s.clipped, s.sides);
  if (s.cuts.size() < m) {
    s.cuts.resize(m);
    s.crossings.resize(m);
  }
  for (std::size_t k = 0; k < m; ++k) {
    s.cuts[k].clear();
    s.crossings[k].clear();
  }
  if (s.polytope.facet_plane.empty()) {
    // No plane crosses the box: the cell holds all of it, or none.
    bool holds_box = true;
    const Vec3 centre = 0.5 * (domain.bbox_min + domain.bbox_max);
    for (std::size_t k = 0; k < m && holds_box; ++k) holds_box = planes[k].side(centre) <= 0;
    if (holds_box) return clip_cell_local(domain, p, {}, s);
    return moments;
  }
  // Nodes of the tree wholly inside the cell add their moment sums; the triangles of those crossing it are clipped.
  domain.tree->visit_cell(s.planes, m, p, moments, [&](int t, const int* planes_to_clip, int plane_count) {
    clip_triangle(domain, static_cast<std::size_t>(t), p, planes_to_clip, plane_count, s, moments);
  });
  const std::size_t facet_count = s.polytope.facet_plane.size();
  if (s.edge_steps.size() < facet_count) s.edge_steps.resize(facet_count);
  if (s.vertex_winding.size() < facet_count) s.vertex_winding.resize(facet_count);
  for (std::size_t f = 0; f < facet_count; ++f) crossings_on_edges(f, s);
  facet_windings(domain, m, s);
  integrate_facets(p, s, moments);
  return moments;
}

}  // namespace graphcvt
