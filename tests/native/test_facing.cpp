// Facing (facing.h): a template whose left-right axis is the mesh's front-back axis is turned a quarter about the
// vertical, the way its toes point where the mesh's feet point, before Align First.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "graphcvt/facing.h"
#include "graphcvt/fit_bones.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

// The box spanning x0..x1 and y0..y1 (either order) and z0..z1.
Mesh block(double x0, double x1, double y0, double y1, double z0, double z1) {
  return box(Vec3(std::min(x0, x1), std::min(y0, y1), z0), Vec3(std::max(x0, x1), std::max(y0, y1), z1));
}

// The body with two arms out along y, 0.4 to 1.4 from the middle, at shoulder height (the left one, along +y,
// lowered by `left_arm_drop`).
Mesh with_arms(const Mesh& body, double left_arm_drop = 0) {
  return merged(merged(body, block(-0.1, 0.1, 0.4, 1.4, 1.7 - left_arm_drop, 1.9 - left_arm_drop)),
                block(-0.1, 0.1, -0.4, -1.4, 1.7, 1.9));
}

// A blocky character mirrored across y = 0: a body, two legs, feet pointing along +x (or -x), arms out along y.
Mesh blocky_character(double feet_point = +1, double left_arm_drop = 0) {
  Mesh mesh = box(Vec3(-0.3, -0.4, 1), Vec3(0.3, 0.4, 2));
  for (const double side : {-1.0, 1.0}) {
    mesh = merged(mesh, block(-0.1, 0.1, 0.1 * side, 0.3 * side, 0.1, 1));                            // a leg
    mesh = merged(mesh, block(-0.1 * feet_point, 0.4 * feet_point, 0.1 * side, 0.3 * side, 0, 0.1));  // its foot
  }
  return with_arms(mesh, left_arm_drop);
}

Bone bone(const std::string& name, const std::string& parent, const Vec3& head, const Vec3& tail) {
  Bone b;
  b.name = name, b.parent = parent, b.head = head, b.tail = tail;
  return b;
}

// A template as Blender's face -y: left-right along x, toes along -y, a little smaller than the character.
std::vector<Bone> template_facing_minus_y() {
  std::vector<Bone> bones{bone("spine", "", Vec3(0, 0, 1.1), Vec3(0, 0, 1.8))};
  for (const auto& [side, x] : {std::pair<std::string, double>{"L", 1}, {"R", -1}}) {
    bones.push_back(bone("thigh." + side, "spine", Vec3(0.15 * x, 0, 1), Vec3(0.15 * x, 0, 0.55)));
    bones.push_back(bone("shin." + side, "thigh." + side, Vec3(0.15 * x, 0, 0.55), Vec3(0.15 * x, 0, 0.06)));
    bones.push_back(bone("foot." + side, "shin." + side, Vec3(0.15 * x, 0, 0.06), Vec3(0.15 * x, -0.3, 0.05)));
    bones.push_back(bone("arm." + side, "spine", Vec3(0.45 * x, 0, 1.75), Vec3(1.2 * x, 0, 1.75)));
  }
  for (std::size_t b = 1; b < bones.size(); ++b) bones[b].connected = bones[b].parent != "spine";
  return bones;
}

FitOptions aligned_centring() {
  FitOptions options;
  options.model = FitModel::centring;
  options.align = true;
  options.threads = 1;
  return options;
}

const Vec3& tail_of(const BoneFitResult& fit, const std::string& name) {
  const auto at = std::find(fit.names.begin(), fit.names.end(), name) - fit.names.begin();
  return fit.head_tail[at].second;
}

TEST(facing, the_axes_and_directions_the_turn_is_chosen_by) {
  const Mesh mesh = blocky_character();
  EXPECT_GT(feet_direction(mesh.V, mesh.T).x(), 0.1);  // the feet reach 0.4 forward and 0.1 back
  EXPECT_NEAR(feet_direction(mesh.V, mesh.T).y(), 0, 1e-12);
  EXPECT_EQ(feet_direction(mesh.V, mesh.T).z(), 0);
  Points X(5, 3);  // two feet along -y, 0.4 apart in x, below a hip
  X << 0.2, 0, 0.1, 0.2, -0.3, 0, -0.2, 0, 0.1, -0.2, -0.3, 0, 0, 0, 2;
  Segments feet(2, 2);
  feet << 0, 1, 2, 3;
  EXPECT_EQ(left_right_axis(X, {{0, 2}, {1, 3}, {4, 4}}), 0);
  EXPECT_EQ(left_right_axis(X, {{4, 4}}), 0);  // no mates: by position, the feet are each other's image across x
  Points corner(3, 3);                         // an L: as far from its image across x as across y
  corner << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  EXPECT_EQ(left_right_axis(corner, {}), -1);
  EXPECT_EQ(left_right_axis(corner.rowwise() + Eigen::RowVector3d(0, 0, 5), {{0, 1}}), 0);
  EXPECT_TRUE(toe_direction(X, feet).isApprox(Vec3(0, -0.6, 0)));
  X(1, 2) = X(3, 2) = 0.7;  // the toes raised: the feet's midpoints above the lowest 15% of the height
  EXPECT_EQ(toe_direction(X, feet), Vec3::Zero());
}

TEST(facing, a_template_facing_across_the_mesh_is_turned_to_point_its_toes_where_the_feet_point) {
  for (const double feet_point : {+1.0, -1.0}) {
    const Mesh mesh = blocky_character(feet_point);
    const BoneFitResult fit = fit_bones(mesh.V, mesh.T, template_facing_minus_y(), aligned_centring());
    // Turned a quarter: the left arm lies along +y for feet along +x (counter-clockwise), along -y for -x.
    EXPECT_GT(feet_point * tail_of(fit, "arm.L").y(), 1.1) << feet_point;
    EXPECT_LT(feet_point * tail_of(fit, "arm.R").y(), -1.1) << feet_point;
    EXPECT_NEAR(tail_of(fit, "arm.L").x(), 0, 0.1) << feet_point;
    EXPECT_GT(feet_point * (tail_of(fit, "foot.L").x() - tail_of(fit, "shin.L").x()), 0.2) << feet_point;
    ASSERT_FALSE(fit.fit.warnings.empty());
    EXPECT_NE(fit.fit.warnings.back().find(feet_point > 0 ? "a quarter turn counter-clockwise" : "clockwise"),
              std::string::npos)
        << fit.fit.warnings.back();
  }
}

// The blocky character with its left arm 1.4% of the diagonal lower than the right and its left leg and foot 0.9%
// further forward: probed by area, 13% of its surface has no image within 0.5% of the diagonal, 1% none within 2%.
// (Probed by vertices, the arm and a small leaf on the head had been enough; by area they are too small a share.)
Mesh posed_a_little_off() {
  Mesh mesh = box(Vec3(-0.3, -0.4, 1), Vec3(0.3, 0.4, 2));
  for (const double side : {-1.0, 1.0}) {
    const double forward = side > 0 ? 0.03 : 0;
    mesh = merged(mesh, block(-0.1 + forward, 0.1 + forward, 0.1 * side, 0.3 * side, 0.1, 1));  // a leg
    mesh = merged(mesh, block(-0.1 + forward, 0.4 + forward, 0.1 * side, 0.3 * side, 0, 0.1));  // its foot
  }
  return with_arms(mesh, 0.05);
}

TEST(facing, a_character_posed_a_little_off_its_symmetry_still_turns_the_template) {
  const Mesh mesh = posed_a_little_off();
  const double diagonal = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
  ASSERT_FALSE(mirror_plane(mesh.V, mesh.T, 0.005 * diagonal));  // Mirror sees no plane
  const BoneFitResult fit = fit_bones(mesh.V, mesh.T, template_facing_minus_y(), aligned_centring());
  EXPECT_GT(tail_of(fit, "arm.L").y(), 1.1);
  EXPECT_LT(tail_of(fit, "arm.R").y(), -1.1);
  ASSERT_FALSE(fit.fit.warnings.empty());
  EXPECT_NE(fit.fit.warnings.back().find("a quarter turn counter-clockwise"), std::string::npos)
      << fit.fit.warnings.back();
}

TEST(facing, a_template_facing_the_mesh_s_way_or_fitted_without_align_first_is_not_turned) {
  const Mesh mesh = blocky_character();
  std::vector<Bone> facing_x = template_facing_minus_y();
  for (Bone& b : facing_x)  // turned a quarter counter-clockwise by hand: left-right along y, toes along +x
    for (Vec3* end : {&b.head, &b.tail}) *end = Vec3(-end->y(), end->x(), end->z());
  const BoneFitResult kept = fit_bones(mesh.V, mesh.T, facing_x, aligned_centring());
  EXPECT_GT(tail_of(kept, "arm.L").y(), 1.1);
  for (const std::string& warning : kept.fit.warnings) EXPECT_EQ(warning.find("quarter turn"), std::string::npos);
  FitOptions no_align = aligned_centring();
  no_align.align = false;
  const BoneFitResult across = fit_bones(mesh.V, mesh.T, template_facing_minus_y(), no_align);
  for (const std::string& warning : across.fit.warnings) EXPECT_EQ(warning.find("quarter turn"), std::string::npos);
}

// The template mapped onto the mesh's bounding box axis by axis as it stands (the cross cases' map), facing across
// it: its arms squeezed into the mesh's depth, its depth stretched over the mesh's width.
std::vector<Bone> squeezed_onto(const Mesh& mesh, std::vector<Bone> bones) {
  Vec3 lo = Vec3::Constant(1e9), hi = -lo;
  for (const Bone& b : bones) lo = lo.cwiseMin(b.head).cwiseMin(b.tail), hi = hi.cwiseMax(b.head).cwiseMax(b.tail);
  const Vec3 mesh_lo = mesh.V.colwise().minCoeff(), mesh_hi = mesh.V.colwise().maxCoeff();
  for (Bone& b : bones)
    for (Vec3* end : {&b.head, &b.tail})
      for (int a : {0, 1}) (*end)[a] = mesh_lo[a] + ((*end)[a] - lo[a]) / (hi[a] - lo[a]) * (mesh_hi[a] - mesh_lo[a]);
  return bones;
}

Points joints_of(const std::vector<Bone>& bones) {
  Points X(2 * static_cast<Eigen::Index>(bones.size()), 3);
  for (std::size_t b = 0; b < bones.size(); ++b) X.row(2 * b) = bones[b].head, X.row(2 * b + 1) = bones[b].tail;
  return X;
}

TEST(facing, a_rig_placed_on_the_mesh_box_is_told_by_its_footprint) {
  const Mesh mesh = blocky_character();  // 0.7 along x, 2.8 along y (the arms)
  EXPECT_TRUE(placed_on_the_mesh_box(mesh.V, mesh.T, joints_of(squeezed_onto(mesh, template_facing_minus_y()))));
  EXPECT_FALSE(placed_on_the_mesh_box(mesh.V, mesh.T, joints_of(template_facing_minus_y())));  // its own, 2.4 by 0.3
  Points square(2, 3);  // 1 by 1.05: says nothing
  square << 0, 0, 0, 1, 1.05, 1;
  EXPECT_FALSE(placed_on_the_mesh_box(mesh.V, mesh.T, square));
  Points flat(2, 3);  // no extent along y
  flat << 0, 0, 0, 1, 0, 1;
  EXPECT_FALSE(placed_on_the_mesh_box(mesh.V, mesh.T, flat));
}

TEST(facing, a_template_squeezed_into_the_mesh_box_across_it_is_placed_on_the_box_again_when_turned) {
  const Mesh mesh = blocky_character();
  const BoneFitResult fit =
      fit_bones(mesh.V, mesh.T, squeezed_onto(mesh, template_facing_minus_y()), aligned_centring());
  // Turned only, its arms would span the mesh's depth (0.7); placed on the box again, they reach the arms' ends.
  EXPECT_GT(tail_of(fit, "arm.L").y(), 1.2);
  EXPECT_LT(tail_of(fit, "arm.R").y(), -1.2);
  EXPECT_GT(tail_of(fit, "foot.L").x() - tail_of(fit, "shin.L").x(), 0.2);  // the toes along the feet
  ASSERT_FALSE(fit.fit.warnings.empty());
  EXPECT_NE(fit.fit.warnings.back().find("bounding box"), std::string::npos) << fit.fit.warnings.back();
}

TEST(facing, without_feet_or_toes_both_turns_are_fitted_and_the_warning_says_so) {
  const Mesh mesh =
      with_arms(merged(block(-0.3, 0.3, -0.4, 0.4, 0, 2), block(0.3, 0.5, -0.1, 0.1, 1.5, 1.6)));  // a nose
  std::vector<Bone> bones{bone("spine", "", Vec3(0, 0, 0.2), Vec3(0, 0, 1.8)),
                          bone("arm.L", "spine", Vec3(0.45, 0, 1.75), Vec3(1.2, 0, 1.75)),
                          bone("arm.R", "spine", Vec3(-0.45, 0, 1.75), Vec3(-1.2, 0, 1.75))};
  const BoneFitResult fit = fit_bones(mesh.V, mesh.T, bones, aligned_centring());
  EXPECT_GT(std::abs(tail_of(fit, "arm.L").y()), 1.1);  // into an arm, either one
  ASSERT_FALSE(fit.fit.warnings.empty());
  EXPECT_NE(fit.fit.warnings.back().find("both ways fitted"), std::string::npos) << fit.fit.warnings.back();
}

}  // namespace
}  // namespace graphcvt::testing
