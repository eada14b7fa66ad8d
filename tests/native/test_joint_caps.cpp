// Joint caps (joint_caps.h): a piece of its own around one joint, smaller than the bone starting there, goes wholly
// to the bone above the joint.
#include <gtest/gtest.h>

#include <vector>

#include "graphcvt/fit_bones.h"
#include "graphcvt/joint_caps.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

// An arm of two bars along x, 0 to 0.9 and 1.3 to 2, and a cap around the elbow at x = 1 reaching further along the
// lower arm (to 1.25) than along the upper (0.95), each a piece of its own.
Mesh capped_arm() {
  return merged(merged(box(Vec3(0, -0.1, -0.1), Vec3(0.9, 0.1, 0.1)), box(Vec3(1.3, -0.1, -0.1), Vec3(2, 0.1, 0.1))),
                box(Vec3(0.95, -0.15, -0.15), Vec3(1.25, 0.15, 0.15)));
}

TEST(joint_caps, a_piece_around_one_joint_smaller_than_its_bone_is_a_cap) {
  const Mesh mesh = capped_arm();  // 24 vertices: 8 per box, the cap's last
  const std::vector<CapJoint> elbow{{Vec3(1, 0, 0), 7, 1.0}};
  const std::vector<int> owners = joint_cap_owners(mesh.V, mesh.T, elbow);
  for (int i = 0; i < 24; ++i) EXPECT_EQ(owners[i], i >= 16 ? 7 : -1) << i;
  // As large as the bone starting at the joint (the cap's diagonal is 0.52): a limb, not a cap.
  EXPECT_EQ(joint_cap_owners(mesh.V, mesh.T, {{Vec3(1, 0, 0), 7, 0.5}})[16], -1);
  // Two joints inside the piece: not a cap of either.
  const std::vector<CapJoint> two{{Vec3(1, 0, 0), 7, 1.0}, {Vec3(1.05, 0, 0), 8, 1.0}};
  EXPECT_EQ(joint_cap_owners(mesh.V, mesh.T, two)[16], -1);
  // A joint in no piece, and one with no owner: nothing.
  EXPECT_EQ(joint_cap_owners(mesh.V, mesh.T, {{Vec3(5, 0, 0), 7, 1.0}})[16], -1);
  EXPECT_EQ(joint_cap_owners(mesh.V, mesh.T, {{Vec3(1, 0, 0), -1, 1.0}})[16], -1);
}

TEST(joint_caps, fit_bones_gives_the_elbow_cap_wholly_to_the_upper_arm) {
  const Mesh mesh = capped_arm();
  std::vector<Bone> bones(2);
  bones[0].name = "upper", bones[0].head = Vec3(0.05, 0, 0), bones[0].tail = Vec3(1, 0, 0);
  bones[1].name = "lower", bones[1].parent = "upper", bones[1].connected = true;
  bones[1].head = Vec3(1, 0, 0), bones[1].tail = Vec3(1.95, 0, 0);
  FitOptions options;
  options.move_joints = false;  // the joints as they are: the segmentation alone
  options.threads = 1;
  const BoneFitResult fit = fit_bones(mesh.V, mesh.T, bones, options);
  ASSERT_EQ(fit.group_names, (std::vector<std::string>{"upper", "lower"}));
  for (int i = 16; i < 24; ++i) {  // the heat gives its half beyond the joint to the lower arm
    EXPECT_EQ(fit.vertex_labels[i], 0) << i;
    EXPECT_EQ(fit.vertex_weights.segment(i, 0), 0);
    EXPECT_EQ(fit.vertex_weights.weight(i, 0), 1);
    EXPECT_EQ(fit.vertex_weights.segment(i, 1), -1);
  }
  for (int i = 8; i < 16; ++i) EXPECT_EQ(fit.vertex_labels[i], 1) << i;  // the lower bar stays the lower arm's
}

}  // namespace
}  // namespace graphcvt::testing
