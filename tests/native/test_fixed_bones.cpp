// Fixed bones (Bone::fixed, skeleton.h): they take part in the fit and get groups but stay where they are; a joint
// moves if a bone that is not fixed ends there.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "graphcvt/fit_bones.h"
#include "graphcvt/skeleton.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

// A chain of four connected bones along a bar [0, 4] x [0, 1] x [0, 1], off its axis by (-0.2, -0.2) and stopping
// short of its ends.
std::vector<Bone> bar_chain() {
  std::vector<Bone> bones(4);
  for (int b = 0; b < 4; ++b) {
    bones[b].name = "bone" + std::to_string(b);
    bones[b].parent = b > 0 ? bones[b - 1].name : "";
    bones[b].connected = b > 0;
    bones[b].head = Vec3(0.3 + 0.85 * b, 0.3, 0.3);
    bones[b].tail = Vec3(0.3 + 0.85 * (b + 1), 0.3, 0.3);
  }
  return bones;
}

FitOptions centring() {
  FitOptions options;
  options.model = FitModel::centring;
  options.threads = 1;
  options.mirror = false;
  return options;
}

TEST(fixed_joints, are_the_joints_where_only_fixed_bones_end) {
  std::vector<Bone> bones = bar_chain();
  EXPECT_TRUE(fixed_joints(bones, skeleton_to_graph(bones)).empty());
  bones[1].fixed = true;  // its head and tail are also the ends of the free bones 0 and 2
  EXPECT_TRUE(fixed_joints(bones, skeleton_to_graph(bones)).empty());
  bones[0].fixed = true;
  const SkeletonGraph graph = skeleton_to_graph(bones);
  EXPECT_EQ(fixed_joints(bones, graph), (std::vector<int>{graph.bone_head_joint[0], graph.bone_tail_joint[0]}));
  bones[2].fit = false;  // a bone left out does not free the joint it shares with bone 1
  const SkeletonGraph without = skeleton_to_graph(bones);
  EXPECT_EQ(fixed_joints(bones, without).size(), 3u);
}

TEST(fixed_bones, stay_where_they_are_and_the_free_ones_are_centred) {
  const Mesh mesh = box(Vec3(0, 0, 0), Vec3(4, 1, 1));
  std::vector<Bone> bones = bar_chain();
  bones[0].fixed = bones[1].fixed = true;
  const BoneFitResult fit = fit_bones(mesh.V, mesh.T, bones, centring());
  EXPECT_LT((fit.head_tail[0].first - bones[0].head).norm(), 1e-12);  // as given, but for the fit's normalisation
  EXPECT_LT((fit.head_tail[0].second - bones[0].tail).norm(), 1e-12);
  EXPECT_LT((fit.head_tail[1].first - bones[1].head).norm(), 1e-12);
  const auto off_axis = [](const Vec3& p) { return std::hypot(p.y() - 0.5, p.z() - 0.5); };
  EXPECT_LT(off_axis(fit.head_tail[3].second), 0.1);                             // the free tip goes to the bar's axis
  EXPECT_LT(off_axis(fit.head_tail[1].second), off_axis(bones[1].tail) - 0.05);  // the joint with the free bone 2 too
  EXPECT_EQ(fit.head_tail[1].second, fit.head_tail[2].first);                    // still glued
  EXPECT_GT(fit.head_tail[3].second.x(), 3.5);                                   // the tip to the bar's end
  EXPECT_EQ(fit.group_names.size(), 4u);  // every bone that takes part gets a group
  int fixed_bone_vertices = 0;
  for (int label : fit.vertex_labels) fixed_bone_vertices += label == 0;
  EXPECT_GT(fixed_bone_vertices, 0);
}

// A free bone between fixed ones stays in its part of the mesh: its neighbours' cells bound its own. Fitted alone
// (its neighbours left out, following it), it is centred in the whole bar.
TEST(fixed_bones, bound_a_free_bone_between_them) {
  const Mesh mesh = box(Vec3(0, 0, 0), Vec3(4, 1, 1));
  std::vector<Bone> bones = bar_chain();
  for (int b : {0, 1, 3}) bones[b].fixed = true;
  const BoneFitResult bounded = fit_bones(mesh.V, mesh.T, bones, centring());
  for (int b : {0, 1, 3}) bones[b].fixed = false, bones[b].fit = false;
  const BoneFitResult alone = fit_bones(mesh.V, mesh.T, bones, centring());
  const double middle = 0.5 * (bounded.head_tail[2].first.x() + bounded.head_tail[2].second.x());
  const double alone_middle = 0.5 * (alone.head_tail[2].first.x() + alone.head_tail[2].second.x());
  EXPECT_NEAR(middle, 0.3 + 0.85 * 2.5, 0.1);  // where it started along the bar
  EXPECT_NEAR(alone_middle, 2.0, 0.1);         // the bar's middle
  EXPECT_LT((bounded.head_tail[3].second - bones[3].tail).norm(), 1e-12);
  EXPECT_TRUE(bounded.fit.warnings.empty());
}

// Align First moves the rig as a whole, which fixed joints forbid: it is not applied, and a warning says so.
TEST(fixed_bones, keep_align_first_from_moving_the_rig) {
  const Mesh mesh = box(Vec3(0, 0, 0), Vec3(4, 1, 1));
  std::vector<Bone> bones = bar_chain();
  bones[0].fixed = true;
  FitOptions options = centring();
  options.align = true;
  const BoneFitResult fit = fit_bones(mesh.V, mesh.T, bones, options);
  EXPECT_LT((fit.head_tail[0].first - bones[0].head).norm(), 1e-12);
  ASSERT_EQ(fit.fit.warnings.size(), 1u);
  EXPECT_NE(fit.fit.warnings[0].find("Align First was not applied: fixed bones keep 1 joint where"), std::string::npos)
      << fit.fit.warnings[0];
}

}  // namespace
}  // namespace graphcvt::testing
