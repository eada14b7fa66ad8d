// Attached pieces (attached_pieces.h): a piece of its own that holds no bone and sits on another piece's surface
// takes, whole, the label of the surface under it.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "graphcvt/attached_pieces.h"
#include "graphcvt/fit_bones.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

// A body along x, [0, 2] by [-0.5, 0.5] squared, its faces 10 by 10 grids (vertex spacing 0.2 along x), and an
// "eye" box on its top face (z = 0.5) from x0 to x1, 0.1 high, a piece of its own.
Mesh body_with_eye(double x0, double x1) {
  return merged(tessellated_box(Vec3(0, -0.5, -0.5), Vec3(2, 0.5, 0.5), 10),
                box(Vec3(x0, -0.1, 0.5), Vec3(x1, 0.1, 0.6)));
}

// Two bones along the body's axis, meeting at x = 1.
void spine(Points& X, Segments& E) {
  X.resize(3, 3);
  X << 0, 0, 0, 1, 0, 0, 2, 0, 0;
  E = chain(3);
}

TEST(attached_pieces, a_piece_on_the_surface_takes_the_label_of_the_surface_under_it) {
  const Mesh mesh = body_with_eye(0.85, 1.05);
  const Eigen::Index body = mesh.V.rows() - 8;  // the eye's 8 vertices come last
  Points X;
  Segments E;
  spine(X, E);
  std::vector<int> labels(mesh.V.rows(), 9);  // the eye's own label, 9, is the one to lose
  for (Eigen::Index i = 0; i < body; ++i) labels[i] = mesh.V(i, 0) < 1.05 ? 3 : 4;
  const std::vector<int> attached = attached_piece_labels(mesh.V, mesh.T, X, E, labels);
  for (Eigen::Index i = 0; i < body; ++i) ASSERT_EQ(attached[i], -1) << "body vertex " << i;
  for (Eigen::Index i = body; i < mesh.V.rows(); ++i) EXPECT_EQ(attached[i], 3) << "eye vertex " << i;
}

TEST(attached_pieces, a_shell_around_a_bone_and_a_piece_far_from_any_surface_keep_their_own_labels) {
  Points X;
  Segments E;
  spine(X, E);
  // A sleeve around the second bone, just outside the body: near the body's surface, but the bone runs inside it.
  const Mesh sleeve = merged(tessellated_box(Vec3(0, -0.5, -0.5), Vec3(2, 0.5, 0.5), 10),
                             tessellated_box(Vec3(1.2, -0.55, -0.55), Vec3(1.8, 0.55, 0.55), 4));
  std::vector<int> labels(sleeve.V.rows(), 1);
  for (int i : attached_piece_labels(sleeve.V, sleeve.T, X, E, labels)) ASSERT_EQ(i, -1);
  // An eye floating 1 above the body: no surface under it.
  const Mesh floating = merged(tessellated_box(Vec3(0, -0.5, -0.5), Vec3(2, 0.5, 0.5), 10),
                               box(Vec3(0.85, -0.1, 1.5), Vec3(1.05, 0.1, 1.6)));
  labels.assign(floating.V.rows(), 1);
  for (int i : attached_piece_labels(floating.V, floating.T, X, E, labels)) ASSERT_EQ(i, -1);
  // One piece, or no segment: nothing to take from.
  const Mesh one = tessellated_box(Vec3(0, -0.5, -0.5), Vec3(2, 0.5, 0.5), 10);
  labels.assign(one.V.rows(), 1);
  for (int i : attached_piece_labels(one.V, one.T, X, E, labels)) ASSERT_EQ(i, -1);
  const Mesh eye = body_with_eye(0.85, 1.05);
  labels.assign(eye.V.rows(), 1);
  for (int i : attached_piece_labels(eye.V, eye.T, X, Segments(0, 2), labels)) ASSERT_EQ(i, -1);
  // Labels that are not one per vertex (a cancelled fit has none) are named.
  try {
    attached_piece_labels(eye.V, eye.T, X, E, {});
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("0 labels for"), std::string::npos) << error.what();
  }
}

// fit_bones's groups: an eye across the joint between two bones comes out whole, in one group with weight 1 (the
// heat alone splits it at the joint), the group of the surface under most of it.
TEST(attached_pieces, fit_bones_gives_an_eye_across_a_joint_wholly_to_one_bone) {
  const Mesh mesh = body_with_eye(0.7, 1.1);
  const Eigen::Index body = mesh.V.rows() - 8;
  std::vector<Bone> bones(2);
  bones[0].name = "back", bones[0].head = Vec3(0, 0, 0), bones[0].tail = Vec3(1, 0, 0);
  bones[1].name = "front", bones[1].parent = "back", bones[1].connected = true;
  bones[1].head = Vec3(1, 0, 0), bones[1].tail = Vec3(2, 0, 0);
  FitOptions options;
  options.move_joints = false;  // the segmentation alone
  options.threads = 1;
  const BoneFitResult fit = fit_bones(mesh.V, mesh.T, bones, options);
  std::set<int> eye_groups;
  for (Eigen::Index i = body; i < mesh.V.rows(); ++i) {
    eye_groups.insert(fit.vertex_labels[i]);
    EXPECT_EQ(fit.vertex_weights.weight(i, 0), 1) << i;
    EXPECT_EQ(fit.vertex_weights.segment(i, 1), -1) << i;
  }
  ASSERT_EQ(eye_groups, std::set<int>{0});  // the back's: 0.3 of the eye's length lies over it, 0.1 over the front
  int back = 0, front = 0;                  // the body's own top stays split at the joint
  for (Eigen::Index i = 0; i < body; ++i)
    if (mesh.V(i, 2) == 0.5) ++(fit.vertex_labels[i] == 0 ? back : front);
  EXPECT_GT(back, 20);
  EXPECT_GT(front, 20);
}

// Cancelled at the first iteration, fit_bones has no segmentation to take from: it returns the start, no error.
TEST(attached_pieces, a_cancelled_fit_on_a_soup_of_pieces_returns_the_start) {
  const Mesh mesh = body_with_eye(0.7, 1.1);
  std::vector<Bone> bones(1);
  bones[0].name = "back", bones[0].head = Vec3(0.1, 0, 0.1), bones[0].tail = Vec3(1.9, 0, 0.1);
  FitOptions options;
  options.model = FitModel::centring;
  options.threads = 1;
  options.progress = [](int, int, double) { return false; };
  const BoneFitResult fit = fit_bones(mesh.V, mesh.T, bones, options);
  ASSERT_TRUE(fit.fit.cancelled);
  EXPECT_TRUE(fit.head_tail[0].first.isApprox(bones[0].head));
}

}  // namespace
}  // namespace graphcvt::testing
