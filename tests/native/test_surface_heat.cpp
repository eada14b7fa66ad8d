// Segmentation by heat diffusion over the surface (surface_heat.h).
#include <gtest/gtest.h>

#include <stdexcept>

#include "graphcvt/domain.h"
#include "graphcvt/surface_heat.h"
#include "graphcvt/vertex_labels.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

// A 4 x 1 x 1 bar along x with a two-segment chain on its axis, joined at x = 2.
struct Bar {
  Mesh mesh = tessellated_box(Vec3(0, 0, 0), Vec3(4, 1, 1), 7);  // no grid point at x = 2, where the two tie
  Points X = (Points(3, 3) << 0.5, 0.5, 0.5, 2, 0.5, 0.5, 3.5, 0.5, 0.5).finished();
  Segments E = chain(3);
};

TEST(surface_heat, splits_a_bar_at_the_joint_of_its_two_segments) {
  const Bar bar;
  ASSERT_NEAR(signed_volume(bar.mesh.V, bar.mesh.T), 4.0, 1e-12);
  const std::vector<int> labels = heat_labels(bar.mesh.V, bar.mesh.T, bar.X, bar.E);
  ASSERT_EQ(labels.size(), static_cast<std::size_t>(bar.mesh.V.rows()));
  for (Eigen::Index i = 0; i < bar.mesh.V.rows(); ++i) {
    const double x = bar.mesh.V(i, 0);
    if (x < 1.9) EXPECT_EQ(labels[i], 0) << "x = " << x;
    if (x > 2.1) EXPECT_EQ(labels[i], 1) << "x = " << x;
  }
}

TEST(surface_heat, weights_sum_to_one_lead_with_the_label_and_blend_towards_the_joint) {
  const Bar bar;
  const VertexWeights weights = heat_weights(bar.mesh.V, bar.mesh.T, bar.X, bar.E);
  const std::vector<int> labels = heat_labels(bar.mesh.V, bar.mesh.T, bar.X, bar.E);
  double near_joint = 0, far_from_it = 0;
  int near_count = 0, far_count = 0;
  for (Eigen::Index i = 0; i < bar.mesh.V.rows(); ++i) {
    EXPECT_NEAR(weights.weight.row(i).sum(), 1.0, 1e-12);
    EXPECT_EQ(weights.segment(i, 0), labels[i]);
    for (int k = 1; k < weights_per_vertex; ++k) {
      EXPECT_LE(weights.weight(i, k), weights.weight(i, k - 1));
      EXPECT_EQ(weights.segment(i, k) < 0, weights.weight(i, k) == 0);
    }
    const double x = bar.mesh.V(i, 0), second = weights.weight(i, 1);
    if (std::abs(x - 2) < 0.3) near_joint += second, ++near_count;
    if (x < 1 || x > 3) far_from_it += second, ++far_count;
  }
  EXPECT_GT(near_joint / near_count, 0.1);  // blended near the joint
  EXPECT_LT(far_from_it / far_count, 0.2 * near_joint / near_count) << far_from_it / far_count;  // hardly at the ends
}

TEST(surface_heat, a_soup_of_loose_triangles_and_an_inward_soup_label_as_the_mesh_does) {
  const Bar bar;
  const std::vector<int> labels = heat_labels(bar.mesh.V, bar.mesh.T, bar.X, bar.E);
  const Mesh loose = unshared(bar.mesh);
  const std::vector<int> loose_labels = heat_labels(loose.V, loose.T, bar.X, bar.E);
  for (Eigen::Index t = 0; t < bar.mesh.T.rows(); ++t)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(loose_labels[loose.T(t, c)], labels[bar.mesh.T(t, c)]);
  const Mesh turned = inward(bar.mesh);
  EXPECT_EQ(heat_labels(turned.V, turned.T, bar.X, bar.E), labels);
}

TEST(surface_heat, a_vertex_goes_to_the_segment_it_faces_not_to_a_nearer_one_across_a_gap) {
  // Two parallel bars 0.2 apart, each with a segment along it; the second bar's segment runs 0.1 inside its face
  // towards the gap, so the first bar's facing side is nearer to it (0.3) than to its own axis (0.5).
  const Mesh first = tessellated_box(Vec3(0, 0, 0), Vec3(4, 1, 1), 8);
  const Mesh second = tessellated_box(Vec3(0, 1.2, 0), Vec3(4, 2.2, 1), 8);
  const Mesh both = merged(first, second);
  Points X(4, 3);
  X << 0.5, 0.5, 0.5, 3.5, 0.5, 0.5, 0.5, 1.3, 0.5, 3.5, 1.3, 0.5;
  Segments E(2, 2);
  E << 0, 1, 2, 3;
  const std::vector<int> labels = heat_labels(both.V, both.T, X, E);
  const std::vector<int> nearest = nearest_sample(both.V, X);  // the joints: nearest by distance alone
  int nearer_to_the_other = 0;
  for (Eigen::Index i = 0; i < both.V.rows(); ++i) {
    const int bar = i < first.V.rows() ? 0 : 1;
    EXPECT_EQ(labels[i], bar) << "vertex " << i;
    if (bar == 0 && nearest[i] >= 2) ++nearer_to_the_other;
  }
  EXPECT_GT(nearer_to_the_other, 0);  // the case is the one it means to be
}

TEST(surface_heat, a_piece_that_sees_no_segment_takes_its_nearest_unseen) {
  // A loose box beside the bar's far end: every path from it to the bar's axis enters the bar, so no vertex of it
  // sees a segment; it goes whole to the nearer one, and the bar keeps its split.
  const Bar bar;
  const Mesh loose = tessellated_box(Vec3(4.5, 0, 0), Vec3(5, 1, 1), 2);
  const Mesh both = merged(bar.mesh, loose);
  const std::vector<int> labels = heat_labels(both.V, both.T, bar.X, bar.E);
  for (Eigen::Index i = bar.mesh.V.rows(); i < both.V.rows(); ++i) EXPECT_EQ(labels[i], 1);
  EXPECT_EQ(std::vector<int>(labels.begin(), labels.begin() + bar.mesh.V.rows()),
            heat_labels(bar.mesh.V, bar.mesh.T, bar.X, bar.E));
}

TEST(surface_heat, a_vertex_of_no_triangle_takes_the_weights_of_the_nearest_surface_vertex) {
  // Alone, it took its nearest segment with weight 1: a mesh under a Subdivision modifier, whose own vertices the
  // add-on appends to the soup in no triangle, got hard weights on every one of them.
  Bar bar;
  const Eigen::Index n = bar.mesh.V.rows();
  Eigen::Index near_joint = 0;  // the surface vertex nearest the joint, where the two segments blend
  for (Eigen::Index i = 0; i < n; ++i)
    if ((bar.mesh.V.row(i) - bar.X.row(1)).norm() < (bar.mesh.V.row(near_joint) - bar.X.row(1)).norm()) near_joint = i;
  bar.mesh.V.conservativeResize(n + 2, 3);
  bar.mesh.V.row(n) = bar.mesh.V.row(near_joint) + Eigen::RowVector3d(0, 0, 0.01);
  bar.mesh.V.row(n + 1) << 3.9, 5, 0.5;
  const VertexWeights weights = heat_weights(bar.mesh.V, bar.mesh.T, bar.X, bar.E);
  EXPECT_EQ(weights.segment.row(n), weights.segment.row(near_joint));
  EXPECT_EQ(weights.weight.row(n), weights.weight.row(near_joint));
  EXPECT_GT(weights.weight(n, 1), 0.1);  // blended, not wholly one segment's
  EXPECT_EQ(weights.segment(n + 1, 0), 1);  // far off, the nearest surface vertex's: the end at x = 4
}

TEST(surface_heat, a_soup_whose_every_triangle_repeats_a_corner_gives_each_vertex_its_nearest_segment) {
  // No triangle is left to diffuse over (this crashed on the empty Laplacian): every vertex stands alone.
  const Points V = (Points(3, 3) << 0, 0, 0, 1, 0, 0, 2, 0, 0).finished();
  const Triangles T = (Triangles(1, 3) << 0, 0, 1).finished();
  const Points X = (Points(3, 3) << -0.6, 0, 0, 0.5, 0, 0, 2.5, 0, 0).finished();
  const VertexWeights weights = heat_weights(V, T, X, chain(3));
  EXPECT_EQ(weights.segment.col(0), Eigen::Vector3i(0, 1, 1));
  EXPECT_TRUE(weights.weight.allFinite());
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_NEAR(weights.weight.row(i).sum(), 1.0, 1e-12);
}

TEST(surface_heat, one_and_two_threads_give_the_same_bits) {
  const Mesh mesh = merged(Bar().mesh, tessellated_box(Vec3(4.5, 0, 0), Vec3(5, 1, 1), 2));
  const Bar bar;
  HeatOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const VertexWeights a = heat_weights(mesh.V, mesh.T, bar.X, bar.E, one);
  const VertexWeights b = heat_weights(mesh.V, mesh.T, bar.X, bar.E, two);
  EXPECT_EQ(a.segment, b.segment);
  EXPECT_EQ(a.weight, b.weight);
  HeatOptions many;
  many.threads =
      100000;  // starts only as many as there are cores (it crashed the process, each holding a row per vertex)
  const VertexWeights c = heat_weights(mesh.V, mesh.T, bar.X, bar.E, many);
  EXPECT_EQ(a.segment, c.segment);
  EXPECT_EQ(a.weight, c.weight);
}

// Bones ten million units from the bar: each source term is about area / distance^2, 1e-15 here, which a test for
// zero with Eigen's absolute 1e-12 had skipped, leaving every vertex with no weight.
TEST(surface_heat, bones_far_from_the_mesh_still_weight_every_vertex) {
  const Bar bar;
  for (const double off : {1e7, 1e11}) {
    const Points X = bar.X.rowwise() + Eigen::RowVector3d(off, 0, 0);
    const VertexWeights weights = heat_weights(bar.mesh.V, bar.mesh.T, X, bar.E);
    for (Eigen::Index i = 0; i < bar.mesh.V.rows(); ++i) {
      EXPECT_EQ(weights.segment(i, 0), 0) << "vertex " << i << " off " << off;  // the nearer segment
      EXPECT_NEAR(weights.weight.row(i).sum(), 1.0, 1e-12) << "vertex " << i << " off " << off;
    }
  }
  // Farther, 1/d^2 and |b - a|^2 over- and underflow: at 1e160 mesh sizes a fuzz run got labels -1, or a crash.
  try {
    heat_weights(bar.mesh.V, bar.mesh.T, bar.X * 1e160, bar.E);
    ADD_FAILURE() << "a graph 1e160 mesh sizes off was weighted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("mesh sizes from the mesh's centre, farther than the 1e+12"),
              std::string::npos)
        << error.what();
  }
}

TEST(surface_heat, bad_input_is_refused_with_a_reason) {
  const Bar bar;
  EXPECT_THROW(heat_labels(bar.mesh.V, bar.mesh.T, bar.X, Segments(0, 2)), std::invalid_argument);
  Triangles T = bar.mesh.T;
  T(0, 0) = -1;
  EXPECT_THROW(heat_labels(bar.mesh.V, T, bar.X, bar.E), std::invalid_argument);
  Points X = bar.X;
  X(1, 1) = std::nan("");
  EXPECT_THROW(heat_labels(bar.mesh.V, bar.mesh.T, X, bar.E), std::invalid_argument);
  HeatOptions options;
  options.source_weight = 0;
  EXPECT_THROW(heat_labels(bar.mesh.V, bar.mesh.T, bar.X, bar.E, options), std::invalid_argument);
}

}  // namespace
}  // namespace graphcvt::testing
