#include "graphcvt/clip_local.h"

#include <algorithm>
#include <array>
#include <climits>
#include <map>

#include "graphcvt/soup_tree.h"

namespace graphcvt {

namespace {

using Scratch = LocalClipScratch;

// Clips triangle t by every bisector plane; integrates what survives and records its cuts and their ends on facet
// edges. The kept polygon walks a cut exit -> entry; the cap walks it entry -> exit (clip_plane.h).
void clip_triangle(const Domain& domain, std::size_t t, const Vec3& p, std::size_t bisector_count, Scratch& s,
                   CellMoments& moments) {
  const double* c = &domain.corners[9 * t];
  s.polygon.clear();
  for (int k = 0; k < 3; ++k) s.polygon.add(Eigen::Map<const Vec3>(c + 3 * k), unlabelled);
  for (std::size_t k = 0; k < bisector_count; ++k) {
    const Clipped result = clip_labelled(s.polygon, s.planes[k], static_cast<int>(k), s.clipped, s.sides);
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
    if (label[previous] != unlabelled) s.crossings[k].push_back({label[previous], exit, +1});
    if (label[next] != unlabelled) s.crossings[k].push_back({label[next], entry, -1});
  }
}

// The parameter of each crossing on the edge u -> v of `neighbour`, sorted along the edge.
void crossings_on_edge(const std::vector<Scratch::Crossing>& crossings, int neighbour, const Vec3& u, const Vec3& v,
                       std::vector<std::pair<double, int>>& out) {
  out.clear();
  const Vec3 d = v - u;
  const double length2 = d.squaredNorm();
  for (const auto& c : crossings)
    if (c.neighbour == neighbour) out.emplace_back(length2 > 0 ? (c.point - u).dot(d) / length2 : 0.0, c.step);
  std::sort(out.begin(), out.end());
}

using VertexKey = std::array<int, 3>;

VertexKey vertex_key(int plane, const LabelledPolygon& facet, std::size_t i) {
  const std::size_t n = facet.vertices.size();
  VertexKey key{plane, facet.edge_plane[(i + n - 1) % n], facet.edge_plane[i]};
  std::sort(key.begin(), key.end());
  return key;
}

// w at every vertex of every facet: 0 on the box, else from one ray, carried around each facet by the crossings.
void facet_windings(const Domain& domain, std::size_t bisector_count, Scratch& s) {
  const std::size_t facet_count = s.polytope.facet_plane.size();
  s.vertex_winding.resize(std::max(s.vertex_winding.size(), facet_count));
  std::map<VertexKey, int> known;
  std::vector<bool> walked(facet_count, false);
  std::vector<std::pair<double, int>> steps;
  auto is_box = [&](int plane) { return plane >= static_cast<int>(bisector_count); };
  for (std::size_t f = 0; f < facet_count; ++f) {
    const LabelledPolygon& facet = s.polytope.facets[f];
    for (std::size_t i = 0; i < facet.vertices.size(); ++i) {
      const VertexKey key = vertex_key(s.polytope.facet_plane[f], facet, i);
      if (is_box(key[2])) known[key] = 0;
    }
  }
  std::size_t remaining = facet_count;
  while (remaining > 0) {
    bool progress = false;
    for (std::size_t f = 0; f < facet_count; ++f) {
      if (walked[f]) continue;
      const LabelledPolygon& facet = s.polytope.facets[f];
      const int plane = s.polytope.facet_plane[f];
      const std::size_t n = facet.vertices.size();
      std::size_t start = n;
      for (std::size_t i = 0; i < n && start == n; ++i)
        if (known.count(vertex_key(plane, facet, i))) start = i;
      if (start == n) continue;
      std::vector<int>& w = s.vertex_winding[f];
      w.assign(n, 0);
      w[start] = known[vertex_key(plane, facet, start)];
      for (std::size_t step = 0; step + 1 < n; ++step) {
        const std::size_t i = (start + step) % n, j = (i + 1) % n;
        int next = w[i];
        if (!is_box(facet.edge_plane[i])) {
          crossings_on_edge(s.crossings[plane], facet.edge_plane[i], facet.vertices[i], facet.vertices[j], steps);
          for (const auto& [t, d] : steps) next += d;
        }
        w[j] = next;
        known.emplace(vertex_key(plane, facet, j), next);
      }
      walked[f] = true;
      --remaining;
      progress = true;
    }
    if (!progress) {
      // A cell inside the box that no facet vertex of a walked facet reaches: ask the soup once.
      for (std::size_t f = 0; f < facet_count; ++f)
        if (!walked[f]) {
          const LabelledPolygon& facet = s.polytope.facets[f];
          known[vertex_key(s.polytope.facet_plane[f], facet, 0)] =
              domain.tree->winding_number(domain.corners, facet.vertices[0]);
          break;
        }
    }
  }
}

// The facets' part: on each, the cap cuts and the edge pieces where w != 0, as a fan from the facet's first vertex.
void integrate_facets(const Vec3& p, std::size_t bisector_count, Scratch& s, CellMoments& moments) {
  std::vector<std::pair<double, int>> steps;
  for (std::size_t f = 0; f < s.polytope.facet_plane.size(); ++f) {
    const LabelledPolygon& facet = s.polytope.facets[f];
    const int plane = s.polytope.facet_plane[f];
    const Vec3& apex = facet.vertices[0];
    const std::vector<Vec3>& cuts = s.cuts[plane];
    for (std::size_t c = 0; c + 1 < cuts.size(); c += 2) moments.add_tetrahedron(p, apex, cuts[c], cuts[c + 1]);
    const std::size_t n = facet.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      const int neighbour = facet.edge_plane[i];
      if (neighbour >= static_cast<int>(bisector_count)) continue;  // on the box, outside the soup: w = 0
      const Vec3& u = facet.vertices[i];
      const Vec3& v = facet.vertices[(i + 1) % n];
      crossings_on_edge(s.crossings[plane], neighbour, u, v, steps);
      int w = s.vertex_winding[f][i];
      Vec3 from = u;
      for (const auto& [t, d] : steps) {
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
  domain.tree->visit_cell(s.planes, m, p, moments,
                          [&](int t) { clip_triangle(domain, static_cast<std::size_t>(t), p, m, s, moments); });
  facet_windings(domain, m, s);
  integrate_facets(p, m, s, moments);
  return moments;
}

}  // namespace graphcvt
