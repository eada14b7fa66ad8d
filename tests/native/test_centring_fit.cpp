// The centring fit (centring_fit.h) and its shape prior (rigid_shape.h).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <tuple>

#include "graphcvt/fit.h"
#include "graphcvt/graph.h"
#include "graphcvt/rigid_shape.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

// A small tree: a chain of three with a branch, bent at its joints.
void bent_tree(Points& X, Segments& E) {
  X.resize(5, 3);
  X << 0, 0, 0, 1, 0.2, 0, 1.8, 0.9, 0.1, 1.1, -0.7, 0.3, 2.4, 1.0, 0.5;
  E.resize(4, 2);
  E << 0, 1, 1, 2, 1, 3, 2, 4;
}

TEST(rigid_shape, a_similarity_of_the_rest_shape_costs_nothing_and_gives_its_scale) {
  Points rest;
  Segments E;
  bent_tree(rest, E);
  const auto neighbours = joint_neighbours(static_cast<int>(rest.rows()), E);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Points X = ((1.3 * rest * R.transpose()).rowwise() + Eigen::RowVector3d(0.4, -2, 5)).eval();
  const RigidShapeFrame frame = best_frame(X, rest, neighbours, 0.5);
  EXPECT_NEAR(frame.graph_scale, 1.3, 1e-12);
  for (double s : frame.scale) EXPECT_NEAR(s, 1.3, 1e-12);
  for (std::size_t i = 0; i < neighbours.size(); ++i)
    if (neighbours[i].size() > 1) EXPECT_LT((frame.rotation[i] - R).norm(), 1e-10) << "joint " << i;
  EXPECT_LT(rigid_shape_energy(X, rest, neighbours, frame), 1e-20);
}

TEST(rigid_shape, bending_a_joint_or_stretching_one_bone_costs_energy) {
  Points rest;
  Segments E;
  bent_tree(rest, E);
  const auto neighbours = joint_neighbours(static_cast<int>(rest.rows()), E);
  Points stretched = rest;
  stretched.row(4) += 0.5 * (rest.row(4) - rest.row(2));
  EXPECT_GT(rigid_shape_energy(stretched, rest, neighbours, best_frame(stretched, rest, neighbours)), 1e-3);
  // Turning a terminal bone about its joint changes the angle at joint 2, which its one-ring measures.
  Points bent = rest;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.8, Vec3::UnitZ()).toRotationMatrix();
  bent.row(4) = rest.row(2) + (turn * (rest.row(4) - rest.row(2)).transpose()).transpose();
  EXPECT_GT(rigid_shape_energy(bent, rest, neighbours, best_frame(bent, rest, neighbours)), 1e-3);
}

// A two-segment chain bent at the corner of the L solid, its ends off the arms' axes.
std::tuple<Mesh, Points, Segments> bent_chain_in_l_solid() {
  Points X(3, 3);
  X << 0.3, 1.6, 0.5, 0.5, 0.5, 0.5, 1.6, 0.3, 0.5;
  const Segments E = chain(3);
  return {l_solid(), X, E};
}

FitOptions centring() {
  FitOptions options;
  options.model = FitModel::centring;
  return options;
}

// The start is off axis and too short; the chain keeps its proportions (equal bones), is centred on the axis and
// reaches into both ends of the box.
TEST(centring_fit, chain_in_an_elongated_box_is_centred_and_keeps_its_proportions) {
  const Mesh mesh = box(Vec3(-2, -0.3, -0.3), Vec3(2, 0.3, 0.3));
  Points X(3, 3);
  X << -1.1, 0.12, -0.1, 0.0, 0.1, -0.08, 1.1, 0.08, -0.06;
  const Segments E = chain(3);
  const FitResult fit = fit_graph(mesh.V, mesh.T, X, E, centring());
  for (Eigen::Index j = 0; j < 3; ++j)
    EXPECT_LT(std::hypot(fit.joints(j, 1), fit.joints(j, 2)), 0.02) << "joint " << j << ": " << fit.joints.row(j);
  const double left = (fit.joints.row(1) - fit.joints.row(0)).norm(),
               right = (fit.joints.row(2) - fit.joints.row(1)).norm();
  EXPECT_NEAR(left / right, 1.0, 0.02);
  EXPECT_LT(fit.joints(0, 0), -1.5);
  EXPECT_GT(fit.joints(2, 0), 1.5);
  EXPECT_GT(fit.iterations, 0);
  EXPECT_EQ(fit.energy_history.size(), static_cast<std::size_t>(fit.iterations));
  EXPECT_LT(fit.gradient_norm_history.back(), fit.gradient_norm_history.front());  // the moves shrink
}

// A terminal sample's cell reaches back h/2 along its bone, and its target is moved h/4 outwards: along a box of even
// cross-section the chain's ends come to the box's ends, not h/2 short of them.
TEST(centring_fit, a_chain_reaches_the_ends_of_a_box) {
  const Mesh mesh = box(Vec3(-2, -0.3, -0.3), Vec3(2, 0.3, 0.3));
  Points X(3, 3);
  X << -1.5, 0, 0, 0, 0, 0, 1.5, 0, 0;
  FitOptions options = centring();
  options.move_tolerance = 1e-5;
  const FitResult fit = fit_graph(mesh.V, mesh.T, X, chain(3), options);
  const double h = options.h_fraction * (Vec3(2, 0.3, 0.3) - Vec3(-2, -0.3, -0.3)).norm();
  EXPECT_NEAR(fit.joints(0, 0), -2, h / 8) << fit.joints;  // without the h/4: 1.953, h/2 short
  EXPECT_NEAR(fit.joints(2, 0), 2, h / 8) << fit.joints;
  EXPECT_NEAR(fit.joints(1, 0), 0, 1e-6);
}

// Cells cut across their bone (cell_reach, in units of the diagonal 4.1): a box thinner than the reach centres the
// chain as whole cells do; in a box thicker than the reach on both sides of the bone, nothing pulls it across and it
// stays off the axis; and samples outside the mesh keep their whole cells, which draw a graph far off back in.
TEST(centring_fit, cells_cut_across_the_bone_centre_a_limb_thinner_than_the_reach_and_leave_a_thicker_one) {
  const Mesh thin = box(Vec3(-2, -0.3, -0.3), Vec3(2, 0.3, 0.3));
  Points X(3, 3);
  X << -1.1, 0.12, -0.1, 0.0, 0.1, -0.08, 1.1, 0.08, -0.06;
  const Segments E = chain(3);
  FitOptions options = centring();
  options.cell_reach = 0.2;  // 0.82 in the box's units, beyond its sides from anywhere inside
  const FitResult centred = fit_graph(thin.V, thin.T, X, E, options);
  for (Eigen::Index j = 0; j < 3; ++j) EXPECT_LT(std::hypot(centred.joints(j, 1), centred.joints(j, 2)), 0.02);
  const Mesh thick = box(Vec3(-2, -1.5, -1.5), Vec3(2, 1.5, 1.5));  // diagonal 5.83: the reach 0.03 is 0.17
  options.cell_reach = 0.03;
  const FitResult kept = fit_graph(thick.V, thick.T, X, E, options);
  for (Eigen::Index j = 0; j < 3; ++j)  // still off the axis, by at least what it started with (0.1 to 0.16)
    EXPECT_GT(std::hypot(kept.joints(j, 1), kept.joints(j, 2)), 0.09) << "joint " << j;
  Points far(3, 3);
  far << 4, 3, 0, 5, 3, 0, 6, 3.5, 0;
  const FitResult drawn = fit_graph(thin.V, thin.T, far, E, options);
  EXPECT_TRUE(drawn.joints.allFinite());
  EXPECT_LT(drawn.joints.rowwise().norm().maxCoeff(), far.rowwise().norm().minCoeff());
}

// An L-shaped template of the right shape, shifted and turned, goes back into the two arms of the L solid.
TEST(centring_fit, a_turned_l_template_lands_in_the_arms_of_the_l_solid) {
  const Mesh mesh = l_solid();  // arms of width 1 along x and y from the unit square at the origin
  Points X(3, 3);
  X << 0.5, 1.7, 0.5, 0.5, 0.5, 0.5, 1.7, 0.5, 0.5;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.25, Vec3::UnitZ()).toRotationMatrix();
  const Points start = ((X.rowwise() - Eigen::RowVector3d(1, 1, 0.5)) * turn.transpose()).rowwise() +
                       Eigen::RowVector3d(1.1, 1.05, 0.45);
  const Segments E = chain(3);
  FitOptions options = centring();
  options.move_tolerance = 1e-4;  // turning back is slow; the default 1e-3 stops 0.1 short of the arms' axes
  const FitResult fit = fit_graph(mesh.V, mesh.T, start, E, options);
  EXPECT_NEAR(fit.joints(0, 0), 0.5, 0.08);  // the arm along y is centred in x and z
  EXPECT_NEAR(fit.joints(2, 1), 0.5, 0.08);  // the arm along x in y and z
  for (Eigen::Index j = 0; j < 3; ++j) EXPECT_NEAR(fit.joints(j, 2), 0.5, 0.02) << "joint " << j;
}

// A bone in a lower bar, tied by a link from its end to the far end of a bone in an upper bar: the link runs
// below the upper bar, outside the mesh, and its samples' cells take the upper bar's underside. A link's samples
// outside the mesh pull nowhere, and the bones stay near their bars' axes; fitted as a bone, the link would draw
// both in towards the upper bar.
TEST(centring_fit, a_link_across_empty_space_leaves_the_bones_where_they_are) {
  const Mesh bars = merged(box(Vec3(-2, -0.3, -0.3), Vec3(0, 0.3, 0.3)), box(Vec3(-1, 0.7, -0.3), Vec3(2, 1.3, 0.3)));
  Points X(4, 3);
  X << -1.9, 0, 0, -0.1, 0, 0, 1.9, 1, 0, -0.9, 1, 0;
  Segments E(3, 2);
  E << 0, 1, 1, 2, 2, 3;
  const double axis_y[] = {0, 0, 1, 1};
  FitOptions options = centring();
  options.pose_weight = 1;
  for (const bool link : {true, false}) {
    options.labelling = {true, !link, true};
    const FitResult fit = fit_graph(bars.V, bars.T, X, E, options);
    double off_axis = 0;
    for (Eigen::Index j = 0; j < 4; ++j)
      off_axis = std::max(off_axis, std::hypot(fit.joints(j, 1) - axis_y[j], fit.joints(j, 2)));
    if (link)  // the upper bar's underside shifts its bone a little (0.025)
      EXPECT_LT(off_axis, 0.05) << fit.joints;
    else  // drawn in, the link tilts both bones (0.11)
      EXPECT_GT(off_axis, 0.08) << fit.joints;
  }
}

// The corner of this bent template starts outside the L solid, in its missing quarter; the fit ends with every
// joint inside.
TEST(centring_fit, joints_end_inside_the_mesh) {
  Points X(3, 3);
  X << 0.5, 1.8, 0.5, 1.45, 1.45, 0.5, 1.8, 0.5, 0.5;
  const Segments E = chain(3);
  const FitResult fit = fit_graph(l_solid().V, l_solid().T, X, E, centring());
  for (Eigen::Index j = 0; j < 3; ++j) {
    const Vec3 x = fit.joints.row(j);
    const bool in_l = (x.array() > 0).all() && x.z() < 1 && ((x.x() < 2 && x.y() < 1) || (x.x() < 1 && x.y() < 2));
    EXPECT_TRUE(in_l) << "joint " << j << ": " << x.transpose();
  }
}

TEST(centring_fit, fixed_joints_do_not_move) {
  const auto [mesh, X, E] = bent_chain_in_l_solid();
  FitOptions options = centring();
  options.fixed_joints = {1};
  const FitResult fit = fit_graph(mesh.V, mesh.T, X, E, options);
  EXPECT_EQ(Vec3(fit.joints.row(1)), Vec3(X.row(1)));
  EXPECT_GT((fit.joints.row(0) - X.row(0)).norm(), 1e-3);
}

// move_joints off means the same in both models: the joints stay (the add-on's Move Bones off, weights only; it
// used to be ignored by the centring fit, which moved them and made the segmentation from where they went), and
// the segmentation is the paper model's with the joints as they are. With align, Align First alone moves them, as
// a whole: every bone keeps its length up to the one scale.
TEST(centring_fit, move_joints_off_keeps_the_joints_or_only_aligns_them) {
  const auto [mesh, X, E] = bent_chain_in_l_solid();
  FitOptions options = centring();
  options.move_joints = false;
  const FitResult kept = fit_graph(mesh.V, mesh.T, X, E, options);
  EXPECT_EQ(kept.joints, X);
  EXPECT_EQ(kept.iterations, 0);
  FitOptions paper;
  paper.move_joints = false;
  EXPECT_EQ(fit_graph(mesh.V, mesh.T, X, E, paper).vertex_labels, kept.vertex_labels);
  options.align = true;
  const FitResult aligned = fit_graph(mesh.V, mesh.T, X, E, options);
  EXPECT_GT((aligned.joints - X).norm(), 1e-3);
  const auto length = [&](const Points& joints, int e) { return (joints.row(E(e, 1)) - joints.row(E(e, 0))).norm(); };
  const double scale = length(aligned.joints, 0) / length(X, 0);
  for (Eigen::Index e = 1; e < E.rows(); ++e) EXPECT_NEAR(length(aligned.joints, e), scale * length(X, e), 1e-9);
}

TEST(centring_fit, cancelling_returns_the_start) {
  const auto [mesh, X, E] = bent_chain_in_l_solid();
  FitOptions options = centring();
  int calls = 0;
  options.progress = [&](int, int, double) { return ++calls < 2; };
  const FitResult fit = fit_graph(mesh.V, mesh.T, X, E, options);
  EXPECT_TRUE(fit.cancelled);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(fit.joints, X);
}

// Any thread count gives the same bits; more threads asked for than the machine has start only as many (100,000
// crashed the process).
TEST(centring_fit, one_two_and_far_more_threads_than_cores_give_the_same_bits) {
  const auto [mesh, X, E] = bent_chain_in_l_solid();
  FitOptions options = centring();
  options.threads = 1;
  const Points one = fit_graph(mesh.V, mesh.T, X, E, options).joints;
  for (int threads : {2, 100000}) {
    options.threads = threads;
    EXPECT_EQ(fit_graph(mesh.V, mesh.T, X, E, options).joints, one) << threads << " threads";
  }
}

// A Y template at 0.4 of the solid's size and beside it. Moved as a whole first (align), it lands centred in the
// three arms and reaches into their ends (the last sample's cell then balances at the tip); without, the template's
// scale grows back slowly and the fixed point stops with the tips short of the ends.
TEST(centring_fit, align_first_brings_a_small_template_beside_the_mesh_to_the_right_size) {
  const double length = 2, width = 0.4;
  const Mesh mesh = y_solid(length, width);
  Points template_y(4, 3);
  template_y.row(0) << 0, 0, 0.5 * width;
  for (int arm = 0; arm < 3; ++arm) {
    const double a = M_PI / 2 + arm * 2 * M_PI / 3;
    template_y.row(arm + 1) << length * std::cos(a), length * std::sin(a), 0.5 * width;
  }
  Segments E(3, 2);
  E << 0, 1, 0, 2, 0, 3;
  const Points start = (0.4 * template_y).rowwise() + Eigen::RowVector3d(1.2, -1.0, 0.1);
  FitOptions options = centring();
  const FitResult unaligned = fit_graph(mesh.V, mesh.T, start, E, options);
  options.align = true;
  const FitResult aligned = fit_graph(mesh.V, mesh.T, start, E, options);
  EXPECT_LT((aligned.joints.row(0) - template_y.row(0)).norm(), 0.02);
  for (int arm = 1; arm <= 3; ++arm) {
    const Vec3 tip = aligned.joints.row(arm) - aligned.joints.row(0), axis = template_y.row(arm) - template_y.row(0);
    EXPECT_LT(tip.cross(axis.normalized()).norm(), 0.02) << "arm " << arm;  // on the arm's axis
    EXPECT_GT(tip.norm(), 0.9 * length) << "arm " << arm;
    EXPECT_GT(tip.norm(), (unaligned.joints.row(arm) - unaligned.joints.row(0)).norm() + 0.1) << "arm " << arm;
  }
}

// A graph outside the mesh, within a mesh size of it, is drawn towards it in finite steps, never NaN; farther off it
// is refused without align (test_bad_input.cpp). (Holes, T-junctions, skinny triangles, duplicated vertices:
// test_robustness.cpp runs both models.)
TEST(centring_fit, a_graph_outside_is_drawn_towards_the_mesh) {
  const Mesh mesh = box(Vec3(-1, -0.3, -0.3), Vec3(1, 0.3, 0.3));
  Points X(3, 3);
  X << 1.5, 1, 0, 2.5, 1, 0, 3.5, 1.5, 0;  // 0.4 of the box's diagonal from it
  const Segments E = chain(3);
  const FitResult outside = fit_graph(mesh.V, mesh.T, X, E, centring());
  EXPECT_TRUE(outside.joints.allFinite());
  EXPECT_LT(outside.joints.rowwise().norm().maxCoeff(), X.rowwise().norm().minCoeff());
}

TEST(centring_fit, bad_weights_are_named) {
  const Mesh mesh = l_solid();
  Points X(2, 3);
  X << 0.5, 0.5, 0.5, 0.5, 1.5, 0.5;
  Segments E(1, 2);
  E << 0, 1;
  FitOptions options = centring();
  options.axial_weight = 1.5;
  EXPECT_THROW(
      try { fit_graph(mesh.V, mesh.T, X, E, options); } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("axial_weight"), std::string::npos);
        throw;
      },
      std::invalid_argument);
  options = centring();
  options.shape_weight = NAN;
  EXPECT_THROW(fit_graph(mesh.V, mesh.T, X, E, options), std::invalid_argument);
  EXPECT_THROW(fit_model_from_name("lloyd"), std::invalid_argument);
}

}  // namespace
}  // namespace graphcvt::testing
