// Mirror symmetry (mirror_symmetry.h): the plane, the mates, and fits made symmetric where the mesh is.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "graphcvt/domain.h"
#include "graphcvt/fit.h"
#include "graphcvt/fit_bones.h"
#include "graphcvt/mesh_io.h"
#include "graphcvt/mirror_symmetry.h"
#include "graphcvt/soup_tree.h"
#include "graphcvt/surface_distance.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

TEST(mirror_symmetry, side_names_flip_by_blenders_rules) {
  EXPECT_EQ(flipped_side_name("UpperArm.L"), "UpperArm.R");
  EXPECT_EQ(flipped_side_name("thigh_r"), "thigh_l");
  EXPECT_EQ(flipped_side_name("L-hand"), "R-hand");
  EXPECT_EQ(flipped_side_name("shin.R.001"), "shin.L.001");
  EXPECT_EQ(flipped_side_name("LeftHandIndex1"), "RightHandIndex1");
  EXPECT_EQ(flipped_side_name("IKFrontRight"), "IKFrontLeft");
  EXPECT_EQ(flipped_side_name("RIGHT_foot"), "LEFT_foot");
  EXPECT_EQ(flipped_side_name("leftEye"), "rightEye");
  EXPECT_EQ(flipped_side_name("Bone.001"), "");
  EXPECT_EQ(flipped_side_name("Hips"), "");
  EXPECT_EQ(flipped_side_name("LowerLeg"), "");  // a side word must start or end the name
  EXPECT_EQ(flipped_side_name("Shoulder"), "");
}

TEST(mirror_symmetry, the_plane_of_a_symmetric_solid_is_found_and_an_asymmetric_one_has_none) {
  const Mesh y = y_solid(2, 0.4);  // one arm along +y, two at +-120 degrees from it: mirrored by x -> -x
  const auto plane = mirror_plane(y.V, y.T, 0.005 * 2);
  ASSERT_TRUE(plane);
  EXPECT_EQ(plane->axis, 0);
  EXPECT_NEAR(plane->offset, 0, 1e-12);
  const Mesh shifted = box(Vec3(1, 0, 0), Vec3(3, 1, 2));  // symmetric about all three: the first, x = 2
  const auto box_plane = mirror_plane(shifted.V, shifted.T, 0.01);
  ASSERT_TRUE(box_plane);
  EXPECT_EQ(box_plane->axis, 0);
  EXPECT_NEAR(box_plane->offset, 2, 1e-12);
  const Mesh l = l_solid();  // an extruded L: symmetric about z = 0.5 and the diagonal x = y, not x or y
  const auto l_plane = mirror_plane(l.V, l.T, 0.01);
  ASSERT_TRUE(l_plane);
  EXPECT_EQ(l_plane->axis, 2);
  EXPECT_DOUBLE_EQ(l_plane->offset, 0.5);
  const Mesh random = convex_polyhedron(60, 7);
  EXPECT_FALSE(mirror_plane(random.V, random.T, 0.01));
}

// Blender meshes keep vertices in no face. Probed, as many loose vertices as the surface has, all on one side inside
// the solid, had switched Mirror off (no plane matched half the probes) and moved a symmetric mesh's bones.
TEST(mirror_symmetry, loose_vertices_do_not_hide_the_plane) {
  const Mesh y = y_solid(2, 0.4);
  Mesh loose = y;
  loose.V.conservativeResize(2 * y.V.rows(), 3);
  for (Eigen::Index i = y.V.rows(); i < loose.V.rows(); ++i) loose.V.row(i) = Vec3(0.1, 0.05, 0.01 * (i % 100));
  const auto plane = mirror_plane(loose.V, loose.T, 0.005 * 2);
  ASSERT_TRUE(plane);
  EXPECT_EQ(plane->axis, 0);
  EXPECT_NEAR(plane->offset, 0, 1e-12);
}

// A small piece dense in vertices, off the plane (a buckle, a prop), held most of the vertex probes and switched
// Mirror off; probed by area it is a small share of the surface, and the plane through the area centroid is found.
TEST(mirror_symmetry, a_small_dense_piece_off_the_plane_does_not_hide_it) {
  const Mesh y = y_solid(2, 0.4);
  const Mesh buckle = tessellated_box(Vec3(0.3, 0.3, 0.2), Vec3(0.32, 0.32, 0.22), 12);
  ASSERT_GT(buckle.V.rows(), y.V.rows());
  const Mesh both = merged(y, buckle);
  const auto plane = mirror_plane(both.V, both.T, 0.005 * 2);
  ASSERT_TRUE(plane);
  EXPECT_EQ(plane->axis, 0);
  EXPECT_LT(std::abs(plane->offset), 1e-3);
}

// A speck beyond the solid moves its bbox middle: the plane is the one through the area centroid, which the speck
// moves too, a little; taken again from the vertices matched across it, it is the solid's own, to rounding, as the
// mirrored weights need (they match vertices to 1e-5 of the diagonal).
TEST(mirror_symmetry, a_plane_through_the_area_centroid_is_taken_again_from_the_vertices) {
  const Mesh y = y_solid(2, 0.4);
  const double reach = y.V.col(0).maxCoeff();
  const Mesh both = merged(y, box(Vec3(reach + 0.2, 0, 0.1), Vec3(reach + 0.22, 0.02, 0.12)));
  const auto plane = mirror_plane(both.V, both.T, 0.005 * 2);
  ASSERT_TRUE(plane);
  EXPECT_EQ(plane->axis, 0);
  EXPECT_LT(std::abs(plane->offset), 1e-9);
}

// A T: a vertical spine 0-1-2 on the plane x = 0 and two arms 1-3, 1-4, every joint a little off.
Points t_joints() {
  Points X(5, 3);
  X << 0.01, 0, 0, -0.02, 0, 1, 0.015, 0.01, 1.5, 0.6, 0.02, 1.01, -0.62, -0.01, 0.98;
  return X;
}

// The fit asks "within this distance of the surface?" and "where is the nearest point?" of the domain's own tree
// (SoupTree::near, SoupTree::closest_point), Facing asks CGAL's AABB tree (SurfaceDistance): the two agree at every
// point and distance, and so do the planes they give.
TEST(mirror_symmetry, the_domains_tree_and_cgals_agree_on_what_is_near_the_surface) {
  const MeshFile human = read_mesh(std::string(GRAPHCVT_SOURCE_DIR) + "/tests/data/Male_Casual.obj");
  for (const Mesh& mesh : {y_solid(2, 0.4), Mesh{human.V, human.T}}) {
    const Domain domain = prepare_domain(mesh.V, mesh.T);
    const SurfaceDistance distance(mesh.V, mesh.T);
    const double diagonal = domain.bbox_diagonal();
    const Points P = random_points(300, domain.bbox_min, domain.bbox_max, 11);
    for (Eigen::Index i = 0; i < P.rows(); ++i)
      EXPECT_NEAR((domain.tree->closest_point(domain.corners, P.row(i).transpose()) - P.row(i).transpose()).norm(),
                  distance(P.row(i).transpose()), 1e-12 * diagonal);
    for (const double reach : {0.001, 0.005, 0.02, 0.1}) {
      int near = 0;
      for (Eigen::Index i = 0; i < P.rows(); ++i) {
        const bool by_tree = domain.tree->near(domain.corners, P.row(i).transpose(), reach * diagonal);
        EXPECT_EQ(by_tree, distance(P.row(i).transpose()) <= reach * diagonal);
        near += by_tree;
      }
      if (reach == 0.1) EXPECT_GT(near, 0);
    }
    const auto by_tree = mirror_plane(
        [&](const Vec3& p) { return domain.tree->near(domain.corners, p, 0.005 * diagonal); }, mesh.V, mesh.T);
    const auto by_cgal = mirror_plane(mesh.V, mesh.T, 0.005 * diagonal);
    ASSERT_EQ(by_tree.has_value(), by_cgal.has_value());
    ASSERT_TRUE(by_tree.has_value());
    EXPECT_EQ(by_tree->axis, by_cgal->axis);
  }
}

TEST(mirror_symmetry, mirror_images_pair_and_the_result_is_exactly_symmetric) {
  const Points X = t_joints();
  Segments E(4, 2);
  E << 0, 1, 1, 2, 1, 3, 1, 4;
  const MirrorPlane plane{0, 0};
  const MirrorPairs pairs = mirror_pairs(X, E, plane, 0.1);
  EXPECT_EQ(pairs, (MirrorPairs{{3, 4}, {0, 0}, {1, 1}, {2, 2}}));  // pairs, then joints on the plane
  const Points Y = symmetrised(X, pairs, plane);
  for (int j : {0, 1, 2}) EXPECT_EQ(Y(j, 0), 0.0);
  EXPECT_EQ(Y.row(4).transpose(), plane.mirrored(Y.row(3)));
  EXPECT_NEAR(Y(3, 0), 0.61, 1e-15);  // the mean of 0.6 and 0.62
  EXPECT_NEAR(Y(3, 2), 0.995, 1e-15);
  // Farther off than the tolerance, nothing pairs; a fixed joint and its mate stay.
  EXPECT_TRUE(mirror_pairs(X, E, plane, 0.005).empty());
  const Points Z = symmetrised(X, pairs, plane, {false, false, false, true, false});
  EXPECT_EQ(Z.row(3), X.row(3));
  EXPECT_EQ(Z.row(4), X.row(4));
}

TEST(mirror_symmetry, known_pairs_win_over_positions_and_a_short_bone_across_the_plane_keeps_its_length) {
  Points X = t_joints();
  X.row(4) << -0.9, 0.3, 0.7;  // too far from 3's image to pair by position
  Segments E(4, 2);
  E << 0, 1, 1, 2, 1, 3, 1, 4;
  const MirrorPlane plane{0, 0};
  EXPECT_EQ(mirror_pairs(X, E, plane, 0.1), (MirrorPairs{{0, 0}, {1, 1}, {2, 2}}));
  EXPECT_EQ(mirror_pairs(X, E, plane, 0.1, {{3, 4}}), (MirrorPairs{{3, 4}, {0, 0}, {1, 1}, {2, 2}}));
  Points across(2, 3);
  across << -0.02, 0, 0, 0.02, 0, 0.01;  // both ends within the tolerance of the plane, the bone along x
  Segments bone(1, 2);
  bone << 0, 1;
  EXPECT_EQ(mirror_pairs(across, bone, plane, 0.1), (MirrorPairs{{0, 1}}));  // each other's image, not on it
}

TEST(mirror_symmetry, a_joint_known_to_have_no_image_is_in_no_pair) {
  const Points X = t_joints();
  Segments E(4, 2);
  E << 0, 1, 1, 2, 1, 3, 1, 4;
  const MirrorPlane plane{0, 0};
  // 2 would go onto the plane as its own nearest image, and 3 would pair with 4 by position: 4, alone and far from
  // the plane, is in no pair either
  EXPECT_EQ(mirror_pairs(X, E, plane, 0.1, {}, {2, 3}), (MirrorPairs{{0, 0}, {1, 1}}));
  // a known pair wins
  EXPECT_EQ(mirror_pairs(X, E, plane, 0.1, {{3, 4}}, {3}), (MirrorPairs{{3, 4}, {0, 0}, {1, 1}, {2, 2}}));
}

TEST(mirror_symmetry, a_chain_tip_is_not_the_image_of_a_joint_inside_the_other_chain) {
  // The T's arms, the right one a bone longer (as the Eagle's artist drew one wing with five bones, the other
  // with four): the left tip 4 lies at the image of the right elbow 3, but 3 ends two bones and 4 one.
  Points X(6, 3);
  X << 0, 0, 0, 0, 0, 1, 0, 0, 1.5, 0.6, 0, 1, -0.61, 0, 1, 1.2, 0, 1;
  Segments E(5, 2);
  E << 0, 1, 1, 2, 1, 3, 1, 4, 3, 5;
  const MirrorPlane plane{0, 0};
  EXPECT_EQ(mirror_pairs(X, E, plane, 0.1), (MirrorPairs{{0, 0}, {1, 1}, {2, 2}}));
  Segments even = E.topRows(4);  // without the extra bone they are each other's image
  EXPECT_EQ(mirror_pairs(X, even, plane, 0.1), (MirrorPairs{{3, 4}, {0, 0}, {1, 1}, {2, 2}}));
}

TEST(mirror_symmetry, a_joint_paired_with_two_on_the_other_side_meets_their_mean) {
  // An artist's rig connected at the elbow on one side only: the left elbow is one joint, the right one two.
  Points X(3, 3);
  X << 1.0, 0, 0, -1.1, 0.1, 0, -0.95, -0.1, 0;
  const MirrorPlane plane{0, 0};
  const Points Y = symmetrised(X, {{0, 1}, {0, 2}}, plane);
  // The left joint weighs 1, the right ones' mean (-1.025, 0, 0) 2: they meet at x = +-(1 + 2 * 1.025) / 3.
  EXPECT_TRUE(Y.row(0).isApprox(Eigen::RowVector3d(3.05 / 3, 0, 0), 1e-15));
  EXPECT_TRUE((0.5 * (Y.row(1) + Y.row(2))).transpose().isApprox(plane.mirrored(Y.row(0)), 1e-15));
  EXPECT_TRUE((Y.row(1) - Y.row(2)).isApprox(X.row(1) - X.row(2), 1e-15));  // the right pair keeps its offset
  // Tied to its own side (0-1, 1-2 and 2-0 make an odd cycle): the group goes onto the plane.
  const Points Z = symmetrised(X, {{0, 1}, {1, 2}, {2, 0}}, plane);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(Z(j, 0), 0.0);
}

FitOptions centring() {
  FitOptions options;
  options.model = FitModel::centring;
  options.threads = 1;
  return options;
}

TEST(mirror_symmetry, a_fit_in_a_symmetric_solid_is_symmetric_and_without_mirror_it_is_not) {
  const double length = 2, width = 0.4;
  const Mesh mesh = y_solid(length, width);
  Points X(4, 3);  // the hub and the three arm tips, each moved a little
  X << 0.03, 0.02, 0.2, 0.02, 1.8, 0.25, -1.5, -0.85, 0.18, 1.6, -0.95, 0.21;
  Segments E(3, 2);
  E << 0, 1, 0, 2, 0, 3;
  const FitResult fit = fit_graph(mesh.V, mesh.T, X, E, centring());
  EXPECT_EQ(fit.mirror_axis, 0);
  EXPECT_NEAR(fit.joints(0, 0), 0, 1e-14);  // on the plane, up to rounding in the mesh's units
  EXPECT_NEAR(fit.joints(1, 0), 0, 1e-14);
  EXPECT_NEAR(fit.joints(2, 0), -fit.joints(3, 0), 1e-14);
  EXPECT_NEAR(fit.joints(2, 1), fit.joints(3, 1), 1e-14);
  FitOptions options = centring();
  options.mirror = false;
  const FitResult asymmetric = fit_graph(mesh.V, mesh.T, X, E, options);
  EXPECT_EQ(asymmetric.mirror_axis, -1);
  EXPECT_GT(std::abs(asymmetric.joints(2, 0) + asymmetric.joints(3, 0)), 1e-4);
  // The symmetric rig nearest the fit: its mean over the pair is the unmirrored fit's.
  EXPECT_NEAR(fit.joints(3, 0), 0.5 * (asymmetric.joints(3, 0) - asymmetric.joints(2, 0)), 0.02);
}

Bone named_bone(const std::string& name, const Vec3& head, const Vec3& tail) {
  Bone bone;
  bone.name = name;
  bone.head = head;
  bone.tail = tail;
  return bone;
}

TEST(mirror_symmetry, fit_bones_pairs_bones_by_their_names) {
  const Mesh mesh = box(Vec3(-1, -0.2, -0.2), Vec3(1, 0.2, 0.2));
  // arm.R 20% of the diagonal off the image of arm.L: too far to pair by position
  const std::vector<Bone> bones{named_bone("arm.L", Vec3(0.1, 0, 0), Vec3(0.9, 0.05, 0)),
                                named_bone("arm.R", Vec3(-0.5, 0.1, 0), Vec3(-0.95, -0.05, 0.05))};
  const BoneFitResult fit = fit_bones(mesh.V, mesh.T, bones, centring());
  EXPECT_EQ(fit.fit.mirror_axis, 0);
  EXPECT_NEAR(fit.head_tail[0].first.x(), -fit.head_tail[1].first.x(), 1e-14);
  EXPECT_NEAR(fit.head_tail[0].second.x(), -fit.head_tail[1].second.x(), 1e-14);
  EXPECT_NEAR(fit.head_tail[0].second.z(), fit.head_tail[1].second.z(), 1e-14);
}

TEST(mirror_symmetry, a_sided_bone_whose_namesake_is_missing_stays_off_the_plane) {
  // A one-legged rig in a symmetric box: pairing by position had taken leg.L's joints, near the middle, for their
  // own images and put them onto the plane; its name says it has a side, and its mate is missing.
  const Mesh mesh = box(Vec3(-1, -0.2, -0.2), Vec3(1, 0.2, 0.2));
  const std::vector<Bone> bones{named_bone("arm.L", Vec3(0.3, 0, 0), Vec3(0.9, 0, 0)),
                                named_bone("arm.R", Vec3(-0.3, 0, 0), Vec3(-0.9, 0, 0)),
                                named_bone("leg.L", Vec3(0.0, 0, 0.1), Vec3(0.02, 0, -0.15))};
  const BoneFitResult fit = fit_bones(mesh.V, mesh.T, bones, centring());
  EXPECT_EQ(fit.fit.mirror_axis, 0);
  EXPECT_NEAR(fit.head_tail[0].first.x(), -fit.head_tail[1].first.x(), 1e-14);  // the arms are mirrored
  EXPECT_GT(fit.head_tail[2].first.x(), 0.01);
  EXPECT_GT(fit.head_tail[2].second.x(), 0.01);
}

}  // namespace
}  // namespace graphcvt::testing
