// Weights made mirror symmetric where Mirror made the bones so (mirrored_weights.h).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "graphcvt/fit_bones.h"
#include "graphcvt/mirrored_weights.h"
#include "graphcvt/skeleton_json.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

VertexWeights weights_of(const std::vector<std::map<int, double>>& rows) {
  VertexWeights weights;
  weights.segment.setConstant(static_cast<Eigen::Index>(rows.size()), weights_per_vertex, -1);
  weights.weight.setZero(static_cast<Eigen::Index>(rows.size()), weights_per_vertex);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    int k = 0;
    for (const auto& [group, weight] : rows[i]) weights.segment(i, k) = group, weights.weight(i, k++) = weight;
  }
  return weights;
}

double weight(const VertexWeights& weights, Eigen::Index vertex, int group) {
  for (int k = 0; k < weights_per_vertex; ++k)
    if (weights.segment(vertex, k) == group) return weights.weight(vertex, k);
  return 0;
}

const MirrorPlane plane{0, 0.0};
// A vertex, its mirror image, one on the plane, and one whose image is no vertex.
const Points V = (Points(4, 3) << 1, 0, 0, -1, 0, 0, 0, 1, 0, 2, 5, 5).finished();
const Triangles T = (Triangles(2, 3) << 0, 1, 3, 1, 2, 3).finished();  // they only size the box
const std::vector<std::pair<Vec3, Vec3>> bones = {
    {Vec3(0.2, 0, 0), Vec3(1.5, 0, 0)}, {Vec3(-0.2, 0, 0), Vec3(-1.5, 0, 0)}, {Vec3(0, -1, 0), Vec3(0, 1, 0)}};

TEST(mirrored_weights, each_vertex_gets_the_mean_with_its_image_taken_to_the_mates) {
  for (const std::vector<std::string>& names : {std::vector<std::string>{"arm.L", "arm.R", "spine"},
                                                std::vector<std::string>{"Bone", "Bone.001", "Bone.002"}}) {
    // By name, and (no side in any name) by the bones' positions.
    VertexWeights weights = weights_of({{{0, 0.8}, {2, 0.2}}, {{1, 0.6}, {2, 0.4}}, {{0, 0.3}, {2, 0.7}}, {{0, 1.0}}});
    ASSERT_TRUE(mirror_weights(V, T, plane, group_mates(names, bones, plane, 0.02), weights)) << names[0];
    EXPECT_NEAR(weight(weights, 0, 0), 0.7, 1e-15) << names[0];
    EXPECT_NEAR(weight(weights, 0, 2), 0.3, 1e-15) << names[0];
    EXPECT_NEAR(weight(weights, 1, 1), 0.7, 1e-15) << names[0];
    EXPECT_NEAR(weight(weights, 1, 2), 0.3, 1e-15) << names[0];
    EXPECT_NEAR(weight(weights, 2, 2), 0.7, 1e-15) << names[0];  // on the plane: its own image
    EXPECT_NEAR(weight(weights, 2, 0), 0.15, 1e-15) << names[0];
    EXPECT_NEAR(weight(weights, 2, 1), 0.15, 1e-15) << names[0];
    EXPECT_EQ(weights.segment(2, 0), 2) << names[0];
    EXPECT_EQ(weight(weights, 3, 0), 1.0) << names[0];  // no image: as it was
  }
}

TEST(mirrored_weights, a_used_group_without_a_mate_leaves_the_weights_as_they_are) {
  VertexWeights weights = weights_of({{{0, 0.8}, {1, 0.2}}, {{1, 1.0}}, {{1, 1.0}}, {{0, 1.0}}});
  const VertexWeights before = weights;
  EXPECT_FALSE(
      mirror_weights(V, T, plane, group_mates({"arm.L", "spine"}, {bones[0], bones[2]}, plane, 0.02), weights));
  EXPECT_EQ(weights.segment, before.segment);
  EXPECT_EQ(weights.weight, before.weight);
}

// The bundled human's own rig fitted with Mirror: every vertex whose mirror image is a vertex weighs as
// its image does, its groups flipped. Without Mirror (and so without this), the two sides differ by up to 0.2: the
// mesh's quads are not split along mirrored diagonals.
TEST(mirrored_weights, a_fit_with_mirror_weights_both_sides_of_the_human_alike) {
  if (data_dir().empty()) GTEST_SKIP() << "shared character data not found";
  const std::string name = "Animated_Men_Characters_-_Feb_2019__Male_Casual";
  const Mesh mesh = character_mesh(name);
  std::vector<Bone> bones = read_skeleton_json(data_dir() + "/" + name + ".json");
  const double diagonal = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
  FitOptions options;
  options.model = FitModel::centring;
  options.threads = 1;
  const auto asymmetry = [&](const BoneFitResult& fit) {
    // Each group's mate: the flipped name (UpperArm.L), else the bone nearest its mirror image (Foot.L_end, Torso).
    const double centre = 0.5 * (mesh.V.col(0).minCoeff() + mesh.V.col(0).maxCoeff());
    const auto image = [&](Vec3 p) { return p.x() = 2 * centre - p.x(), p; };
    std::map<std::string, std::pair<Vec3, Vec3>> bone_of;
    for (std::size_t b = 0; b < bones.size(); ++b) bone_of[bones[b].name] = fit.head_tail[b];
    std::vector<int> mate(fit.group_names.size());
    for (std::size_t g = 0; g < fit.group_names.size(); ++g) {
      const std::string flipped = flipped_side_name(fit.group_names[g]);
      const auto& [head, tail] = bone_of[fit.group_names[g]];
      double best = 1e300;
      for (std::size_t h = 0; h < fit.group_names.size(); ++h) {
        const auto& [other_head, other_tail] = bone_of[fit.group_names[h]];
        const double off = fit.group_names[h] == flipped
                               ? -1.0
                               : (other_head - image(head)).norm() + (other_tail - image(tail)).norm();
        if (off < best) best = off, mate[g] = static_cast<int>(h);
      }
    }
    double largest = 0;
    for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
      const Vec3 mirrored = image(mesh.V.row(i).transpose());
      if (std::abs(mirrored.x() - mesh.V(i, 0)) < 1e-6 * diagonal) continue;  // on the plane: 4 groups may not hold it
      Eigen::Index j = 0;
      (mesh.V.rowwise() - mirrored.transpose()).rowwise().squaredNorm().minCoeff(&j);
      if ((mesh.V.row(j).transpose() - mirrored).norm() > 1e-5 * diagonal) continue;
      for (std::size_t g = 0; g < fit.group_names.size(); ++g)
        largest = std::max(largest, std::abs(weight(fit.vertex_weights, i, static_cast<int>(g)) -
                                             weight(fit.vertex_weights, j, mate[g])));
    }
    return largest;
  };
  const BoneFitResult fit = fit_bones(mesh.V, mesh.T, bones, options);
  ASSERT_EQ(fit.fit.mirror_axis, 0);
  EXPECT_LT(asymmetry(fit), 1e-12);
  options.mirror = false;
  EXPECT_GT(asymmetry(fit_bones(mesh.V, mesh.T, bones, options)), 0.1);

  // Weights alone (the bones kept): the artist's rig made exactly symmetric (each .R bone the image of its .L one,
  // the others put onto the plane), and the weights are so too; with its left side 5% of the diagonal higher than the
  // right, the rig is not, and the weights are left as the heat gives them. The artist's own rig, 1-2% of the
  // diagonal off symmetric, is taken as it is (mirrored_weights only takes a rig symmetric within 0.1%).
  options.mirror = true;
  options.move_joints = false;
  EXPECT_GT(asymmetry(fit_bones(mesh.V, mesh.T, bones, options)), 0.1);
  const double centre = 0.5 * (mesh.V.col(0).minCoeff() + mesh.V.col(0).maxCoeff());
  std::map<std::string, Bone> by_name;
  for (const Bone& bone : bones) by_name[bone.name] = bone;
  for (Bone& bone : bones) {
    if (bone.name.find(".L") != std::string::npos) continue;  // the left side as it is
    const std::size_t side = bone.name.find(".R");
    const Bone& left = side == std::string::npos ? bone : by_name.at(std::string(bone.name).replace(side, 2, ".L"));
    bone.head = left.head, bone.tail = left.tail;
    for (Vec3* end : {&bone.head, &bone.tail}) end->x() = side == std::string::npos ? centre : 2 * centre - end->x();
  }
  EXPECT_LT(asymmetry(fit_bones(mesh.V, mesh.T, bones, options)), 1e-12);
  for (Bone& bone : bones)
    if (bone.name.find(".L") != std::string::npos) bone.head.z() += 0.05 * diagonal, bone.tail.z() += 0.05 * diagonal;
  EXPECT_GT(asymmetry(fit_bones(mesh.V, mesh.T, bones, options)), 0.1);
}

}  // namespace
}  // namespace graphcvt::testing
