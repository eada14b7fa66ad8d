// Clipped Voronoi cells: exact volumes, analytic slabs, and the fast path against the paper's reference.
#include <gtest/gtest.h>

#include <cmath>

#include "graphcvt/clipped_cells.h"
#include "graphcvt/domain.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

double total_mass(const std::vector<CellMoments>& cells) {
  double m = 0;
  for (const auto& c : cells) m += c.mass;
  return m;
}

struct NamedMesh {
  std::string name;
  Mesh mesh;
};

std::vector<NamedMesh> closed_meshes() {
  return {
      {"cube", box(Vec3(-1, -1, -1), Vec3(1, 1, 1))},
      {"convex_polyhedron", convex_polyhedron(60, 7)},
      {"torus", torus(1.0, 0.35, 24, 12)},
      {"l_solid", l_solid()},
      {"two_disjoint_solids", merged(box(Vec3(0, 0, 0), Vec3(1, 1, 1)), torus(0.6, 0.2, 16, 8))},
      {"unshared_soup", unshared(l_solid())},
  };
}

TEST(cells, exact_volumes_of_the_test_solids) {
  EXPECT_NEAR(prepare_domain(box(Vec3(-1, -1, -1), Vec3(1, 1, 1)).V, box(Vec3(-1, -1, -1), Vec3(1, 1, 1)).T).volume,
              8.0, 1e-12);
  EXPECT_NEAR(prepare_domain(l_solid().V, l_solid().T).volume, 3.0, 1e-12);
  const Mesh soup = unshared(l_solid());
  EXPECT_NEAR(prepare_domain(soup.V, soup.T).volume, 3.0, 1e-12);
}

TEST(cells, masses_sum_to_the_volume_on_closed_meshes) {
  for (const auto& [name, mesh] : closed_meshes()) {
    const Domain domain = prepare_domain(mesh.V, mesh.T, true);
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const Points P = random_points(40, domain.bbox_min, domain.bbox_max, seed);
      for (ClipMethod method : {ClipMethod::fast, ClipMethod::pipeline, ClipMethod::reference}) {
        const double mass = total_mass(clipped_cells(domain, P, method));
        EXPECT_NEAR(mass, domain.volume, 1e-9 * domain.volume) << name << " seed " << seed;
      }
    }
  }
}

// Points on the box's x axis: the cells are the slabs between consecutive midpoints (a collinear site set, so
// CGAL's triangulation has dimension 1).
TEST(cells, points_on_a_line_in_a_box_give_analytic_slabs) {
  const double L = 4;
  const Mesh mesh = box(Vec3(0, 0, 0), Vec3(L, 1, 1));
  const Domain domain = prepare_domain(mesh.V, mesh.T, true);
  const std::vector<double> x = {0.3, 0.9, 1.0, 2.2, 3.7};
  Points P(x.size(), 3);
  for (std::size_t i = 0; i < x.size(); ++i) P.row(i) << x[i], 0.5, 0.5;
  for (ClipMethod method : {ClipMethod::fast, ClipMethod::reference}) {
    const std::vector<CellMoments> cells = clipped_cells(domain, P, method);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double a = i == 0 ? 0 : 0.5 * (x[i - 1] + x[i]);
      const double b = i + 1 == x.size() ? L : 0.5 * (x[i] + x[i + 1]);
      const double mass = b - a;
      // integral of (x - p)^2 along the slab plus (b - a) times the second moment of the unit square about its centre.
      const double energy = (std::pow(b - x[i], 3) - std::pow(a - x[i], 3)) / 3 + (b - a) * (2.0 / 12.0);
      EXPECT_NEAR(cells[i].mass, mass, 1e-12);
      EXPECT_NEAR(cells[i].first_moment[0] / cells[i].mass, 0.5 * (a + b), 1e-12);
      EXPECT_NEAR(cells[i].first_moment[1] / cells[i].mass, 0.5, 1e-12);
      EXPECT_NEAR(cells[i].first_moment[2] / cells[i].mass, 0.5, 1e-12);
      EXPECT_NEAR(cells[i].energy, energy, 1e-12);
    }
  }
}

void expect_fast_equals_reference(const Mesh& mesh, const Points& P, const std::string& what,
                                  const CellCuts& cuts = {}) {
  const Domain domain = prepare_domain(mesh.V, mesh.T, true);
  const std::vector<CellMoments> reference = clipped_cells(domain, P, ClipMethod::reference, 0, cuts);
  for (ClipMethod method : {ClipMethod::fast, ClipMethod::pipeline}) {
    const std::vector<CellMoments> fast = clipped_cells(domain, P, method, 0, cuts);
    const double diagonal = domain.bbox_diagonal();
    // Relative to the whole: a cell's mass against |Omega|, its moment against |Omega| diag, its energy against
    // |Omega| diag^2 (a nearly empty cell has no meaningful relative error of its own).
    for (Eigen::Index k = 0; k < P.rows(); ++k) {
      EXPECT_NEAR(fast[k].mass, reference[k].mass, 1e-9 * domain.volume) << what << " sample " << k;
      EXPECT_LE((fast[k].first_moment - reference[k].first_moment).norm(), 1e-9 * domain.volume * diagonal) << what;
      EXPECT_NEAR(fast[k].energy, reference[k].energy, 1e-9 * domain.volume * diagonal * diagonal) << what;
      if (reference[k].mass > 1e-3 * domain.volume)
        EXPECT_NEAR(fast[k].mass / reference[k].mass, 1.0, 1e-9) << what << " sample " << k;
    }
  }
}

TEST(cells, fast_path_equals_reference_on_random_points) {
  for (const auto& [name, mesh] : closed_meshes()) {
    const Domain domain = prepare_domain(mesh.V, mesh.T, true);
    expect_fast_equals_reference(mesh, random_points(30, domain.bbox_min, domain.bbox_max, 11), name);
  }
  const Mesh open = with_holes(torus(1.0, 0.35, 24, 12), 7);
  expect_fast_equals_reference(open, random_points(30, Vec3(-1.4, -1.4, -0.4), Vec3(1.4, 1.4, 0.4), 5), "holes");
}

TEST(cells, fast_path_equals_reference_on_real_characters) {
  if (data_dir().empty()) GTEST_SKIP() << "shared character data not found";
  for (const std::string name : {"Animated_Men_Characters_-_Feb_2019__Male_Casual", "Animal_Pack_Vol.2_-_Jul_2017__Cat",
                                 "Animated_Robot_-_Oct_2018__Robot"}) {
    const Mesh mesh = character_mesh(name);
    const Domain domain = prepare_domain(mesh.V, mesh.T, true);
    expect_fast_equals_reference(mesh, random_points(25, domain.bbox_min, domain.bbox_max, 3), name);
  }
}

TEST(cells, coincident_points_share_their_cell) {
  const Mesh mesh = box(Vec3(0, 0, 0), Vec3(2, 1, 1));
  const Domain domain = prepare_domain(mesh.V, mesh.T, true);
  Points P(3, 3);
  P << 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 1.5, 0.5, 0.5;
  const std::vector<CellMoments> cells = clipped_cells(domain, P, ClipMethod::fast);
  EXPECT_NEAR(cells[0].mass, 0.5, 1e-12);
  EXPECT_NEAR(cells[1].mass, 0.5, 1e-12);
  EXPECT_NEAR(cells[2].mass, 1.0, 1e-12);
}

TEST(cells, coplanar_points_give_prism_cells) {
  const Mesh mesh = box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const Domain domain = prepare_domain(mesh.V, mesh.T, true);
  // Four points in the plane z = 0.5 at the centres of the four quarter squares: each cell is a quarter prism.
  Points P(4, 3);
  P << 0.25, 0.25, 0.5, 0.75, 0.25, 0.5, 0.25, 0.75, 0.5, 0.75, 0.75, 0.5;
  for (ClipMethod method : {ClipMethod::fast, ClipMethod::reference})
    for (const CellMoments& cell : clipped_cells(domain, P, method)) EXPECT_NEAR(cell.mass, 0.25, 1e-12);
}

TEST(cells, cells_cut_to_a_cube_or_a_prism_about_their_point_are_exact_and_the_same_by_every_method) {
  const Mesh mesh = l_solid();
  const Domain domain = prepare_domain(mesh.V, mesh.T, true);
  Points P(2, 3);
  P << 0.5, 0.5, 0.5, 0.1, 1.5, 0.5;  // one deep inside, one 0.1 from the face x = 0
  for (ClipMethod method : {ClipMethod::fast, ClipMethod::pipeline, ClipMethod::reference}) {
    const std::vector<CellMoments> cells = clipped_cells(domain, P, method, 1, CellCuts{{0.2, 0.2}, Points()});
    EXPECT_NEAR(cells[0].mass, 0.4 * 0.4 * 0.4, 1e-12);
    EXPECT_TRUE(cells[0].centroid_or(Vec3::Zero()).isApprox(Vec3(0.5, 0.5, 0.5), 1e-12));
    EXPECT_NEAR(cells[1].mass, 0.3 * 0.4 * 0.4, 1e-12);  // x in [0, 0.3]
    EXPECT_NEAR(cells[1].centroid_or(Vec3::Zero()).x(), 0.15, 1e-12);
  }
  // Across an axis: the square prism about the line through the point. In the cube [-1, 1]^3, along x: 2 x 0.4 x 0.4.
  const Mesh cube = box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const Domain cube_domain = prepare_domain(cube.V, cube.T, true);
  Points centre(1, 3), along_x(1, 3);
  centre << 0, 0.5, 0;
  along_x << 1, 0, 0;
  for (ClipMethod method : {ClipMethod::fast, ClipMethod::pipeline, ClipMethod::reference}) {
    const CellMoments cell = clipped_cells(cube_domain, centre, method, 1, CellCuts{{0.2}, along_x})[0];
    EXPECT_NEAR(cell.mass, 2 * 0.4 * 0.4, 1e-12);
    EXPECT_TRUE(cell.centroid_or(Vec3::Zero()).isApprox(Vec3(0, 0.5, 0), 1e-12));
  }
  for (const auto& [name, solid] : closed_meshes()) {
    const Domain solid_domain = prepare_domain(solid.V, solid.T, true);
    const Points P = random_points(30, solid_domain.bbox_min, solid_domain.bbox_max, 11);
    const std::vector<double> reach(30, 0.15);
    expect_fast_equals_reference(solid, P, name + " (cubes, reach 0.15)", CellCuts{reach, Points()});
    const Points axes = random_points(30, Vec3::Constant(-1), Vec3::Constant(1), 4).rowwise().normalized();
    expect_fast_equals_reference(solid, P, name + " (prisms, reach 0.15)", CellCuts{reach, axes});
  }
}

TEST(cells, only_the_wanted_cells_are_clipped_and_they_are_the_same_cells) {
  const Mesh mesh = torus(1.0, 0.35, 24, 12);
  const Domain domain = prepare_domain(mesh.V, mesh.T, true);
  Points P = random_points(40, domain.bbox_min, domain.bbox_max, 5);
  P.row(7) = P.row(3);  // coincident points share their cell: wanting one of them gives its share
  std::vector<bool> wanted(40, false);
  for (int k : {0, 3, 8, 39}) wanted[k] = true;
  const CellCuts cuts{std::vector<double>(40, 0.3), Points()};
  for (ClipMethod method : {ClipMethod::fast, ClipMethod::pipeline}) {
    const std::vector<CellMoments> all = clipped_cells(domain, P, method, 1, cuts);
    const std::vector<CellMoments> some = clipped_cells(domain, P, method, 2, cuts, wanted);
    for (Eigen::Index k = 0; k < P.rows(); ++k) {
      const bool computed = wanted[k] || k == 7;  // 7 is 3's site
      EXPECT_EQ(some[k].mass, computed ? all[k].mass : 0.0) << k;
      EXPECT_EQ(some[k].first_moment, computed ? all[k].first_moment : Vec3::Zero()) << k;
    }
  }
  EXPECT_THROW(clipped_cells(domain, P, ClipMethod::fast, 1, {}, std::vector<bool>(3, true)), std::invalid_argument);
}

TEST(cells, single_point_cell_is_the_whole_domain) {
  const Mesh mesh = l_solid();
  const Domain domain = prepare_domain(mesh.V, mesh.T, true);
  Points P(1, 3);
  P << 5, 5, 5;
  const std::vector<CellMoments> cells = clipped_cells(domain, P, ClipMethod::fast);
  EXPECT_NEAR(cells[0].mass, 3.0, 1e-12);
}

TEST(cells, two_points_far_off_split_the_volume_to_precision_and_farther_ones_are_refused) {
  // Two points at +-d along x, each the other's image: each cell is half of the L solid's volume (3), by every
  // method. At d = 1e15 the tetrahedra from the points lost their digits (masses 0.376 and 0.383 of a box's 0.72),
  // at 1e20 the masses went negative: such points are refused, naming the point.
  const Mesh mesh = l_solid();
  const Domain domain = prepare_domain(mesh.V, mesh.T, true);
  const Vec3 centre = 0.5 * (domain.bbox_min + domain.bbox_max);
  for (const double d : {1e3, 1e5}) {
    Points P(2, 3);
    P << (centre - Vec3(d, 0, 0)).transpose(), (centre + Vec3(d, 0, 0)).transpose();
    for (const ClipMethod method : {ClipMethod::fast, ClipMethod::reference}) {
      const std::vector<CellMoments> cells = clipped_cells(domain, P, method);
      EXPECT_NEAR(cells[0].mass + cells[1].mass, 3.0, 1e-6) << d;
      EXPECT_TRUE(std::isfinite(cells[0].energy) && std::isfinite(cells[1].energy)) << d;
    }
  }
  Points far(2, 3);
  far << (centre - Vec3(1e15, 0, 0)).transpose(), (centre + Vec3(1e15, 0, 0)).transpose();
  try {
    clipped_cells(domain, far, ClipMethod::fast);
    ADD_FAILURE() << "points 1e15 off were taken";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("point 0 lies"), std::string::npos) << error.what();
  }
}

TEST(cells, results_identical_for_one_and_two_threads) {
  const Mesh mesh = torus(1.0, 0.35, 24, 12);
  const Domain domain = prepare_domain(mesh.V, mesh.T, true);
  const Points P = random_points(50, domain.bbox_min, domain.bbox_max, 9);
  const std::vector<CellMoments> one = clipped_cells(domain, P, ClipMethod::fast, 1);
  const std::vector<CellMoments> two = clipped_cells(domain, P, ClipMethod::fast, 2);
  for (Eigen::Index k = 0; k < P.rows(); ++k) {
    EXPECT_EQ(one[k].mass, two[k].mass);
    EXPECT_EQ(one[k].first_moment, two[k].first_moment);
    EXPECT_EQ(one[k].energy, two[k].energy);
  }
}

}  // namespace
}  // namespace graphcvt::testing
