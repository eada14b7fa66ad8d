// The local clipper's parts: closedness, winding numbers, and the whole against the reference and the pipeline.
#include <gtest/gtest.h>

#include "graphcvt/clipped_cells.h"
#include "graphcvt/domain.h"
#include "graphcvt/mesh_io.h"
#include "graphcvt/soup_tree.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

TEST(local_clip, closed_soups_are_recognised) {
  const Mesh cube = box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  EXPECT_TRUE(is_closed(cube.V, cube.T));
  EXPECT_TRUE(is_closed(unshared(l_solid()).V, unshared(l_solid()).T));  // closed by position
  EXPECT_TRUE(is_closed(inward(cube).V, inward(cube).T));
  EXPECT_FALSE(is_closed(with_holes(cube, 5).V, with_holes(cube, 5).T));
  EXPECT_FALSE(is_closed(with_t_junctions(cube).V, with_t_junctions(cube).T));
  Mesh flipped_one = cube;
  std::swap(flipped_one.T(0, 1), flipped_one.T(0, 2));  // one triangle against its neighbours
  EXPECT_FALSE(is_closed(flipped_one.V, flipped_one.T));
}

TEST(local_clip, winding_numbers_count_the_pieces_around_a_point) {
  const Mesh two = merged(box(Vec3(0, 0, 0), Vec3(2, 1, 1)), box(Vec3(1, 0, 0), Vec3(3, 1, 1)));
  const Domain domain = prepare_domain(two.V, two.T, true);
  ASSERT_TRUE(domain.tree);
  EXPECT_EQ(domain.tree->winding_number(domain.corners, Vec3(0.5, 0.5, 0.5)), 1);
  EXPECT_EQ(domain.tree->winding_number(domain.corners, Vec3(1.5, 0.5, 0.5)), 2);
  EXPECT_EQ(domain.tree->winding_number(domain.corners, Vec3(2.5, 0.3, 0.7)), 1);
  EXPECT_EQ(domain.tree->winding_number(domain.corners, Vec3(4, 0.5, 0.5)), 0);
  EXPECT_EQ(domain.tree->winding_number(domain.corners, Vec3(-1, -1, -1)), 0);
}

void expect_methods_agree(const Mesh& mesh, const Points& P, const std::string& what) {
  const Domain domain = prepare_domain(mesh.V, mesh.T, true);
  ASSERT_TRUE(domain.closed) << what;
  const auto local = clipped_cells(domain, P, ClipMethod::fast);
  const auto pipeline = clipped_cells(domain, P, ClipMethod::pipeline);
  const auto reference = clipped_cells(domain, P, ClipMethod::reference);
  const double d = domain.bbox_diagonal();
  for (Eigen::Index k = 0; k < P.rows(); ++k) {
    EXPECT_NEAR(local[k].mass, reference[k].mass, 1e-9 * domain.volume) << what << " " << k;
    EXPECT_NEAR(local[k].energy, reference[k].energy, 1e-9 * domain.volume * d * d) << what << " " << k;
    EXPECT_LE((local[k].first_moment - reference[k].first_moment).norm(), 1e-9 * domain.volume * d) << what;
    EXPECT_NEAR(pipeline[k].mass, reference[k].mass, 1e-9 * domain.volume) << what << " " << k;
  }
}

TEST(local_clip, equals_the_reference_on_overlapping_pieces_and_cells_inside_the_solid) {
  // Overlapping boxes (w = 2 in the overlap) and many points, so that some cells lie wholly inside the solid and
  // need the ray, and some hold several pieces of the soup.
  const Mesh two = merged(box(Vec3(0, 0, 0), Vec3(2, 1, 1)), box(Vec3(1, 0, 0), Vec3(3, 1, 1)));
  expect_methods_agree(two, random_points(120, Vec3(-0.2, -0.2, -0.2), Vec3(3.2, 1.2, 1.2), 21), "overlap");
  expect_methods_agree(torus(1.0, 0.35, 24, 12), random_points(80, Vec3(-1.4, -1.4, -0.4), Vec3(1.4, 1.4, 0.4), 4),
                       "torus");
}

// Four coplanar, cocircular samples (an isosceles trapezoid, as a symmetric metarig's spine and pelvis give): three
// bisector planes meet in one line, where rounding decides which of them bounds each facet. Found in the Rigify
// test: matching crossings to facet edges by plane label lost some, and the masses no longer summed to |Omega|.
TEST(local_clip, cocircular_samples_where_three_planes_meet_in_a_line) {
  Points P(4, 3);
  P << 0.2, 0.0, 0.1, -0.2, 0.0, 0.1, 0.4, 0.3, 0.1, -0.4, 0.3, 0.1;
  expect_methods_agree(box(Vec3(-1, -1, -1), Vec3(1, 1, 1)), P, "box");
  expect_methods_agree(torus(0.5, 0.3, 24, 12), P, "torus");
  // The configuration as the Rigify test met it: a metarig's spine and pelvis samples in the bundled character.
  const MeshFile human = read_mesh(std::string(GRAPHCVT_SOURCE_DIR) + "/tests/data/Male_Casual.obj");
  Points spine(4, 3);
  spine << 0.07988864183425902, 0.02811411271492641, 2.523764530817668, 0.15977728366851807, -0.006776029864946999,
      2.574387868245443, -0.07988864183425902, 0.02811411271492641, 2.523764530817668, -0.15977728366851807,
      -0.006776029864946999, 2.574387868245443;
  expect_methods_agree({human.V, human.T}, spine, "bundled human");
  Points tilted = P;
  tilted.col(2) += 0.4 * tilted.col(1);  // the same trapezoid in a tilted plane
  expect_methods_agree(torus(0.5, 0.3, 24, 12), tilted, "tilted");
}

TEST(local_clip, a_cell_holding_the_whole_soup) {
  const Mesh mesh = l_solid();
  const Domain domain = prepare_domain(mesh.V, mesh.T, true);
  Points P(2, 3);
  P << 1, 1, 0.5, 100, 100, 100;  // the second point's bisector passes far from the solid
  const auto cells = clipped_cells(domain, P, ClipMethod::fast);
  EXPECT_NEAR(cells[0].mass, 3.0, 1e-12);
  EXPECT_NEAR(cells[1].mass, 0.0, 1e-12);
}

}  // namespace
}  // namespace graphcvt::testing
