#include "test_meshes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>

#include "graphcvt/mesh_io.h"

namespace graphcvt::testing {

Mesh from_lists(const std::vector<Vec3>& vertices, const std::vector<Eigen::Vector3i>& triangles) {
  Mesh mesh;
  mesh.V.resize(vertices.size(), 3);
  mesh.T.resize(triangles.size(), 3);
  for (std::size_t i = 0; i < vertices.size(); ++i) mesh.V.row(i) = vertices[i].transpose();
  for (std::size_t t = 0; t < triangles.size(); ++t) mesh.T.row(t) = triangles[t].transpose();
  return mesh;
}

Mesh box(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]);
  // Outward quads (counter-clockwise seen from outside), split in two.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<Eigen::Vector3i> t;
  for (const auto& q : quads) {
    t.emplace_back(q[0], q[1], q[2]);
    t.emplace_back(q[0], q[2], q[3]);
  }
  return from_lists(v, t);
}

Mesh tessellated_box(const Vec3& lo, const Vec3& hi, int n) {
  std::map<std::array<int, 3>, int> index;  // grid point (i, j, k) on the surface -> vertex
  std::vector<Vec3> v;
  const auto vertex = [&](std::array<int, 3> g) {
    const auto [it, added] = index.emplace(g, static_cast<int>(v.size()));
    if (added) v.push_back(lo + (hi - lo).cwiseProduct(Vec3(g[0], g[1], g[2]) / n));
    return it->second;
  };
  std::vector<Eigen::Vector3i> t;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;  // e_u x e_w = e_axis
    for (int side : {0, n}) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          std::array<int, 4> q;
          for (int c = 0; c < 4; ++c) {
            std::array<int, 3> g;
            g[axis] = side;
            g[u] = i + (c == 1 || c == 2);
            g[w] = j + (c >= 2);
            q[c] = vertex(g);
          }
          if (side == 0) std::swap(q[1], q[3]);  // the face at lo looks along -e_axis
          t.emplace_back(q[0], q[1], q[2]);
          t.emplace_back(q[0], q[2], q[3]);
        }
      }
    }
  }
  return from_lists(v, t);
}

Mesh extruded_star_polygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& centre, double z0,
                           double z1) {
  const int n = static_cast<int>(polygon.size());
  std::vector<Vec3> v;
  for (const auto& p : polygon) v.emplace_back(p[0], p[1], z0);
  for (const auto& p : polygon) v.emplace_back(p[0], p[1], z1);
  v.emplace_back(centre[0], centre[1], z0);
  v.emplace_back(centre[0], centre[1], z1);
  const int bottom = 2 * n, top = 2 * n + 1;
  std::vector<Eigen::Vector3i> t;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    t.emplace_back(bottom, j, i);       // bottom faces -z
    t.emplace_back(top, n + i, n + j);  // top faces +z
    t.emplace_back(i, j, n + j);        // side
    t.emplace_back(i, n + j, n + i);
  }
  return from_lists(v, t);
}

Mesh l_solid() { return extruded_star_polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, {0.5, 0.5}, 0, 1); }

Mesh y_solid(double length, double width) {
  std::vector<Eigen::Vector2d> polygon;
  const double half = 0.5 * width;
  for (int arm = 0; arm < 3; ++arm) {
    const double a = M_PI / 2 + arm * 2 * M_PI / 3;
    const Eigen::Vector2d d(std::cos(a), std::sin(a)), n(d[1], -d[0]);
    // Counter-clockwise: the hub corner on the arm's right, out along its right side to the tip, across the tip;
    // the left side leads back to the next arm's hub corner.
    polygon.push_back(half / std::tan(M_PI / 3) * d + half * n);
    polygon.push_back(length * d + half * n);
    polygon.push_back(length * d - half * n);
  }
  return extruded_star_polygon(polygon, {0, 0}, 0, width);
}

Mesh torus(double R, double r, int n, int m) {
  std::vector<Vec3> v;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, w = 2 * M_PI * j / m;
      v.emplace_back((R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w));
    }
  std::vector<Eigen::Vector3i> t;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const int a = i * m + j, b = ((i + 1) % n) * m + j, c = ((i + 1) % n) * m + (j + 1) % m, d = i * m + (j + 1) % m;
      t.emplace_back(a, b, c);
      t.emplace_back(a, c, d);
    }
  return from_lists(v, t);
}

Mesh convex_polyhedron(int point_count, unsigned seed) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<Kernel::Point_3> points;
  for (int i = 0; i < point_count; ++i) points.emplace_back(normal(rng), normal(rng), 0.5 * normal(rng));
  SurfaceMesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  std::vector<Vec3> v;
  for (auto vertex : hull.vertices()) {
    const auto& p = hull.point(vertex);
    v.emplace_back(p.x(), p.y(), p.z());
  }
  std::vector<Eigen::Vector3i> t;
  for (auto face : hull.faces()) {
    std::vector<int> corner;
    for (auto vertex : hull.vertices_around_face(hull.halfedge(face))) corner.push_back(static_cast<int>(vertex.idx()));
    t.emplace_back(corner[0], corner[1], corner[2]);
  }
  return from_lists(v, t);
}

Mesh merged(const Mesh& a, const Mesh& b) {
  Mesh mesh;
  mesh.V.resize(a.V.rows() + b.V.rows(), 3);
  mesh.V << a.V, b.V;
  mesh.T.resize(a.T.rows() + b.T.rows(), 3);
  mesh.T << a.T, (b.T.array() + static_cast<int>(a.V.rows())).matrix();
  return mesh;
}

Mesh unshared(const Mesh& mesh) {
  Mesh soup;
  soup.V.resize(mesh.T.rows() * 3, 3);
  soup.T.resize(mesh.T.rows(), 3);
  for (Eigen::Index t = 0; t < mesh.T.rows(); ++t)
    for (int c = 0; c < 3; ++c) {
      soup.V.row(3 * t + c) = mesh.V.row(mesh.T(t, c));
      soup.T(t, c) = static_cast<int>(3 * t + c);
    }
  return soup;
}

Mesh inward(const Mesh& mesh) {
  Mesh turned = mesh;
  turned.T.col(1).swap(turned.T.col(2));
  return turned;
}

Mesh with_t_junctions(const Mesh& mesh) {
  std::vector<Vec3> v;
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) v.push_back(mesh.V.row(i).transpose());
  std::vector<Eigen::Vector3i> t;
  for (Eigen::Index f = 0; f < mesh.T.rows(); ++f) {
    const int a = mesh.T(f, 0), b = mesh.T(f, 1), c = mesh.T(f, 2);
    if (f % 2) {
      t.emplace_back(a, b, c);
      continue;
    }
    const int ab = static_cast<int>(v.size()), bc = ab + 1, ca = ab + 2;
    v.push_back(0.5 * (v[a] + v[b]));
    v.push_back(0.5 * (v[b] + v[c]));
    v.push_back(0.5 * (v[c] + v[a]));
    t.emplace_back(a, ab, ca);
    t.emplace_back(ab, b, bc);
    t.emplace_back(ca, bc, c);
    t.emplace_back(ab, bc, ca);
  }
  return from_lists(v, t);
}

Mesh with_skinny_triangles(const Mesh& mesh) {
  std::vector<Vec3> v;
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) v.push_back(mesh.V.row(i).transpose());
  std::vector<Eigen::Vector3i> t;
  for (Eigen::Index f = 0; f < mesh.T.rows(); ++f) {
    const int a = mesh.T(f, 0), b = mesh.T(f, 1), c = mesh.T(f, 2);
    // A point 1e-4 of the way from edge ab's midpoint towards c: two slivers and one nearly whole triangle.
    const int s = static_cast<int>(v.size());
    v.push_back(0.5 * (v[a] + v[b]) + 1e-4 * (v[c] - 0.5 * (v[a] + v[b])));
    t.emplace_back(a, b, s);
    t.emplace_back(b, c, s);
    t.emplace_back(c, a, s);
  }
  return from_lists(v, t);
}

Mesh with_holes(const Mesh& mesh, int k) {
  Mesh holed;
  holed.V = mesh.V;
  std::vector<Eigen::Vector3i> kept;
  for (Eigen::Index f = 0; f < mesh.T.rows(); ++f)
    if (f % k != 0) kept.push_back(mesh.T.row(f).transpose());
  holed.T.resize(kept.size(), 3);
  for (std::size_t f = 0; f < kept.size(); ++f) holed.T.row(f) = kept[f].transpose();
  return holed;
}

Segments chain(int joint_count) {
  Segments E(joint_count - 1, 2);
  for (int j = 0; j + 1 < joint_count; ++j) E.row(j) << j, j + 1;
  return E;
}

Points random_points(int count, const Vec3& lo, const Vec3& hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  Points P(count, 3);
  for (int i = 0; i < count; ++i)
    for (int k = 0; k < 3; ++k) P(i, k) = lo[k] + unit(rng) * (hi[k] - lo[k]);
  return P;
}

std::string data_dir() {
  std::filesystem::path dir;
  if (const char* env = std::getenv("GRAPHCVT_DATA_DIR"))
    dir = env;
  else
    dir = std::filesystem::path(GRAPHCVT_SOURCE_DIR) / ".." / "shared" / "data" / "quaternius";
  return std::filesystem::is_directory(dir) ? dir.string() : std::string();
}

Mesh character_mesh(const std::string& name) {
  const MeshFile file = read_mesh(data_dir() + "/" + name + ".obj");
  return {file.V, file.T};
}

}  // namespace graphcvt::testing
