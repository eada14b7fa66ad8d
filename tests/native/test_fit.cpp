// Fits: simple solids where the answer is known, the paper's Fig. 5, fixed joints, and real characters.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "graphcvt/fit.h"
#include "graphcvt/fit_bones.h"
#include "graphcvt/skeleton_json.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

TEST(fit, chain_in_an_elongated_box_ends_on_its_axis) {
  const Mesh mesh = box(Vec3(-2, -0.3, -0.3), Vec3(2, 0.3, 0.3));
  Points X(3, 3);
  X << -1.2, 0.15, -0.1, 0.1, -0.12, 0.1, 1.1, 0.1, 0.15;
  const Segments E = chain(3);
  const FitResult fit = fit_graph(mesh.V, mesh.T, X, E);
  for (Eigen::Index j = 0; j < 3; ++j) {
    EXPECT_LT(std::hypot(fit.joints(j, 1), fit.joints(j, 2)), 0.02) << "joint " << j << ": " << fit.joints.row(j);
  }
  // The chain spreads along the box: its ends move out towards the box's ends.
  EXPECT_LT(fit.joints(0, 0), -1.4);
  EXPECT_GT(fit.joints(2, 0), 1.4);
  EXPECT_GT(fit.iterations, 0);
  EXPECT_LT(fit.energy_history.back(), fit.energy_history.front());
}

TEST(fit, y_graph_lands_in_the_three_arms_of_a_y_solid) {
  const double length = 1.0;
  const Mesh mesh = y_solid(length, 0.25);
  Points X(4, 3);
  X.row(0) << 0.05, -0.05, 0.125;
  for (int arm = 0; arm < 3; ++arm) {
    const double a = M_PI / 2 + arm * 2 * M_PI / 3 + 0.5;  // each end starts 0.5 rad off its arm, half way out
    X.row(arm + 1) << 0.5 * std::cos(a), 0.5 * std::sin(a), 0.125;
  }
  Segments E(3, 2);
  E << 0, 1, 0, 2, 0, 3;
  const FitResult fit = fit_graph(mesh.V, mesh.T, X, E);
  for (int arm = 0; arm < 3; ++arm) {
    const double a = M_PI / 2 + arm * 2 * M_PI / 3;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    const Eigen::Vector2d end(fit.joints(arm + 1, 0), fit.joints(arm + 1, 1));
    EXPECT_GT(end.dot(d), 0.6 * length) << "arm " << arm;
    EXPECT_LT(std::abs(end.dot(Eigen::Vector2d(d[1], -d[0]))), 0.08) << "arm " << arm;
  }
  EXPECT_LT(Eigen::Vector2d(fit.joints(0, 0), fit.joints(0, 1)).norm(), 0.1);
}

// Largest distance of the inner joints from the line through the end joints.
double chain_deviation(const Points& X) {
  const Vec3 a = X.row(0), b = X.row(X.rows() - 1);
  const Vec3 d = (b - a).normalized();
  double deviation = 0;
  for (Eigen::Index j = 1; j + 1 < X.rows(); ++j) {
    const Vec3 r = X.row(j).transpose() - a;
    deviation = std::max(deviation, (r - r.dot(d) * d).norm());
  }
  return deviation;
}

// Fig. 5: a 5-joint chain in a slab zig-zags to lower G~ without regularisation and stays straight with
// gamma = 0.15.
TEST(fit, figure_5_chain_zigzags_without_regularisation_and_is_straight_with_it) {
  const Mesh mesh = box(Vec3(0, 0, 0), Vec3(4, 2, 0.2));
  Points X(5, 3);
  X << 0.5, 1.0, 0.1, 1.25, 1.1, 0.1, 2.0, 0.9, 0.1, 2.75, 1.1, 0.1, 3.5, 1.0, 0.1;
  const Segments E = chain(5);
  FitOptions free_chain;
  free_chain.gamma = 0;
  FitOptions stiff_chain;
  stiff_chain.gamma = 0.15;
  const FitResult zigzag = fit_graph(mesh.V, mesh.T, X, E, free_chain);
  const FitResult straight = fit_graph(mesh.V, mesh.T, X, E, stiff_chain);
  EXPECT_GT(chain_deviation(zigzag.joints), 0.3);
  EXPECT_LT(chain_deviation(straight.joints), 0.1);
  EXPECT_GT(chain_deviation(zigzag.joints), 3 * chain_deviation(straight.joints));
}

// Alignment alone moves the graph as a whole: a shrunken, shifted copy of a chain is scaled and moved along the
// box's axis while its shape (straight, evenly spaced) is kept exactly.
TEST(fit, alignment_places_and_stretches_the_whole_graph) {
  const Mesh mesh = box(Vec3(-2, -0.3, -0.3), Vec3(2, 0.3, 0.3));
  Points X(3, 3);
  X << 0.2, 0.05, 0.0, 0.6, 0.05, 0.0, 1.0, 0.05, 0.0;
  const Segments E = chain(3);
  FitOptions options;
  options.align = true;
  options.move_joints = false;
  const FitResult fit = fit_graph(mesh.V, mesh.T, X, E, options);
  EXPECT_NEAR(fit.joints(1, 0), 0.0, 0.05);                                          // centred
  EXPECT_GT(fit.joints(2, 0) - fit.joints(0, 0), 2.4);                               // stretched from 0.8 along the box
  EXPECT_NEAR(fit.joints(1, 0), 0.5 * (fit.joints(0, 0) + fit.joints(2, 0)), 1e-9);  // still evenly spaced
  EXPECT_NEAR(fit.joints(0, 1), fit.joints(2, 1), 1e-12);                            // still straight
}

TEST(fit, the_papers_energy_stops_before_it_draws_a_joint_out_of_the_mesh) {
  // A fuzz case: two boxes and two bones, one of them alone. Its samples outside the mesh have empty cells and cost
  // nothing, so with Align First the paper's energy stretched it to 20 mesh sizes in 450 iterations (80 s).
  Points V(16, 3);
  V << -0.0182, -1.1348, -0.3111, 0.5374, -1.1342, -0.3152, -0.0108, 0.4601, -0.3243, 0.5349, 0.4534, -0.3287,  //
      -0.0094, -1.1332, -0.2009, 0.5308, -1.1331, -0.2119, -0.0091, 0.4682, -0.1982, 0.5438, 0.4533, -0.1817,   //
      -1.7023, -1.9217, -0.6997, 0.3639, -1.9401, -0.7205, -1.6987, 0.3651, -0.7114, 0.358, 0.347, -0.71,       //
      -1.7104, -1.9262, 1.1076, 0.3662, -1.9293, 1.1187, -1.7037, 0.3504, 1.1229, 0.3795, 0.3605, 1.1095;
  const Triangles one = box(Vec3::Zero(), Vec3::Ones()).T;  // a box's 12 triangles, corner i at bits (x, y, z) of i
  Triangles T(24, 3);
  T << one, one.array() + 8;
  Points X(4, 3);
  X << -0.313, 0.0681, 0.7945, -0.3605, -1.6554, -0.1659, 0.3105, -0.9001, -0.4139, -0.951, 0.1413, 1.0556;
  Segments E(2, 2);
  E << 0, 1, 2, 3;
  FitOptions options;
  options.model = FitModel::paper;
  options.align = true;
  options.mirror = false;
  const FitResult fit = fit_graph(V, T, X, E, options);
  const Vec3 lo = V.colwise().minCoeff(), hi = V.colwise().maxCoeff();
  const double diagonal = (hi - lo).norm();
  for (Eigen::Index j = 0; j < fit.joints.rows(); ++j)
    EXPECT_LE((fit.joints.row(j).transpose() - fit.joints.row(j).transpose().cwiseMax(lo).cwiseMin(hi)).norm(),
              diagonal)
        << j;
  EXPECT_LT(fit.iterations, 50);
  EXPECT_NE(std::string(fit.warnings.back()).find("out of the mesh"), std::string::npos) << fit.warnings.back();
}

TEST(fit, fixed_joints_do_not_move) {
  const Mesh mesh = l_solid();
  Points X(3, 3);
  X << 0.3, 1.6, 0.5, 0.5, 0.5, 0.5, 1.6, 0.3, 0.5;
  const Segments E = chain(3);
  FitOptions options;
  options.fixed_joints = {1};
  const FitResult fit = fit_graph(mesh.V, mesh.T, X, E, options);
  EXPECT_EQ(Vec3(fit.joints.row(1)), Vec3(X.row(1)));
  EXPECT_GT((fit.joints.row(0) - X.row(0)).norm(), 1e-3);
}

TEST(fit, outputs_are_consistent) {
  const Mesh mesh = l_solid();
  Points X(3, 3);
  X << 0.3, 1.6, 0.5, 0.5, 0.5, 0.5, 1.6, 0.3, 0.5;
  const Segments E = chain(3);
  const FitResult fit = fit_graph(mesh.V, mesh.T, X, E);
  EXPECT_EQ(fit.samples.rows(), static_cast<Eigen::Index>(fit.sample_edge.size()));
  EXPECT_EQ(fit.vertex_labels.size(), static_cast<std::size_t>(mesh.V.rows()));
  double mass = 0;
  for (double m : fit.sample_mass) mass += m;
  EXPECT_NEAR(mass, 3.0, 1e-9);
  EXPECT_EQ(fit.energy_history.size(), static_cast<std::size_t>(fit.iterations));
  for (int label : fit.vertex_labels) EXPECT_TRUE(label == 0 || label == 1);
  // The arm along y is nearer the vertices at y = 2, the arm along x those at x = 2.
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    if (mesh.V(v, 1) == 2) EXPECT_EQ(fit.vertex_labels[v], 0);
    if (mesh.V(v, 0) == 2) EXPECT_EQ(fit.vertex_labels[v], 1);
  }
}

// A real character with its own rig, scaled by 0.85 about its bbox centre and jittered by 2% of the diagonal:
// the fit finishes with finite bones inside the mesh's bbox, lowers F, and labels every vertex with a fitted bone.
// (The paper's energy does not bring the joints back closer to the artist's, docs/accuracy.md; the centring fit
// does, tests/python/test_self_cases.py.)
TEST(fit, real_characters_scaled_and_jittered_rigs_fit_cleanly) {
  if (data_dir().empty()) GTEST_SKIP() << "shared character data not found";
  for (const std::string name : {"Animated_Men_Characters_-_Feb_2019__Male_Casual",
                                 "Farm_Animals_Animated__-_Jun_2018__Horse", "Animals_Pack_-_Oct_2016__Chick"}) {
    const Mesh mesh = character_mesh(name);
    std::vector<Bone> bones = read_skeleton_json(data_dir() + "/" + name + ".json");
    const Vec3 lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
    const Vec3 centre = 0.5 * (lo + hi);
    const double diagonal = (hi - lo).norm();
    std::mt19937 rng(42);
    std::normal_distribution<double> normal;
    auto move = [&](const Vec3& p) {
      const Vec3 jitter(normal(rng), normal(rng), normal(rng));
      return Vec3(centre + 0.85 * (p - centre) + 0.02 * diagonal * jitter.normalized());
    };
    for (Bone& bone : bones) {
      bone.head = move(bone.head);
      bone.tail = move(bone.tail);
    }
    const BoneFitResult fit = fit_bones(mesh.V, mesh.T, bones);
    EXPECT_GT(fit.fit.iterations, 0) << name;
    EXPECT_LT(fit.fit.energy_history.back(), fit.fit.energy_history.front()) << name;
    for (const auto& [head, tail] : fit.head_tail) {
      EXPECT_TRUE(head.allFinite() && tail.allFinite()) << name;
      EXPECT_TRUE((head.array() >= lo.array() - 0.5 * diagonal).all() &&
                  (head.array() <= hi.array() + 0.5 * diagonal).all())
          << name;
    }
    ASSERT_EQ(fit.vertex_labels.size(), static_cast<std::size_t>(mesh.V.rows()));
    for (int label : fit.vertex_labels) {
      ASSERT_GE(label, 0);
      ASSERT_LT(label, static_cast<int>(fit.group_names.size()));
    }
  }
}

}  // namespace
}  // namespace graphcvt::testing
