// Degenerate soups (Fig. 11, 14): holes, T-junctions, skinny triangles, duplicated vertices, overlapping pieces,
// inward faces. Results stay finite, masses add up, and the fit matches the clean mesh's.
#include <gtest/gtest.h>

#include "graphcvt/clipped_cells.h"
#include "graphcvt/domain.h"
#include "graphcvt/fit.h"
#include "graphcvt/fit_bones.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

Mesh clean_solid() { return y_solid(1.0, 0.3); }

Mesh with_duplicated_vertices(const Mesh& mesh) {
  Mesh copy;
  copy.V.resize(2 * mesh.V.rows(), 3);
  copy.V << mesh.V, mesh.V;
  copy.T = mesh.T;
  for (Eigen::Index t = 0; t < copy.T.rows(); t += 2) copy.T.row(t).array() += static_cast<int>(mesh.V.rows());
  return copy;
}

struct Graph {
  Points X;
  Segments E;
};

Graph y_graph() {
  Graph g;
  g.X.resize(4, 3);
  g.X << 0.05, 0.0, 0.15, 0.3, 0.5, 0.15, -0.6, 0.0, 0.15, 0.3, -0.5, 0.15;
  g.E.resize(3, 2);
  g.E << 0, 1, 0, 2, 0, 3;
  return g;
}

void expect_robust(const Mesh& mesh, const std::string& name, double mass_tolerance, double fit_tolerance) {
  const Domain domain = prepare_domain(mesh.V, mesh.T);
  const Points P = random_points(40, domain.bbox_min, domain.bbox_max, 17);
  double mass = 0;
  for (const CellMoments& cell : clipped_cells(domain, P, ClipMethod::fast)) {
    EXPECT_TRUE(std::isfinite(cell.mass) && cell.first_moment.allFinite() && std::isfinite(cell.energy)) << name;
    mass += cell.mass;
  }
  EXPECT_NEAR(mass, domain.volume, mass_tolerance * domain.volume) << name;

  const Graph g = y_graph();
  const Mesh clean = clean_solid();
  for (const FitModel model : {FitModel::paper, FitModel::centring}) {
    FitOptions options;
    options.model = model;
    const FitResult reference = fit_graph(clean.V, clean.T, g.X, g.E, options);
    const FitResult fit = fit_graph(mesh.V, mesh.T, g.X, g.E, options);
    EXPECT_TRUE(fit.joints.allFinite()) << name;
    EXPECT_LE((fit.joints - reference.joints).rowwise().norm().maxCoeff(), fit_tolerance)
        << name << (model == FitModel::paper ? " (paper)" : " (centring)");
  }
}

// The cells are the same to rounding; the fits stop where the tolerances of section 5 stop them, which rounding
// moves by a few 1e-4 of the solid's size.
TEST(robustness, t_junctions_give_the_same_cells_and_fit) {
  expect_robust(with_t_junctions(clean_solid()), "t", 1e-9, 1e-3);
}

TEST(robustness, skinny_triangles_give_the_same_cells_and_fit) {
  expect_robust(with_skinny_triangles(clean_solid()), "skinny", 1e-9, 1e-3);
}

TEST(robustness, duplicated_vertices_change_nothing) {
  expect_robust(with_duplicated_vertices(clean_solid()), "duplicated", 1e-9, 1e-6);
}

TEST(robustness, loose_vertices_far_off_change_nothing) {
  // Blender meshes keep vertices in no face. Two of them, a million sizes off, sized every box the fit took from
  // all of V (the weld's tolerance, the mirror plane, the facing, the mirrored weights): the solid welded into one
  // point and the heat crashed. The solid's bones and weights are now those without them, bit for bit; the loose
  // vertices take their nearest bone.
  const Mesh solid = clean_solid();
  Mesh loose = solid;
  loose.V.conservativeResize(solid.V.rows() + 2, 3);
  loose.V.bottomRows(2) << 1e6, 1e6, 1e6, -2e6, 0.3, 0;
  std::vector<Bone> bones(3);
  bones[0].name = "arm.L", bones[0].head = Vec3(0.05, 0, 0.15), bones[0].tail = Vec3(0.3, 0.5, 0.15);
  bones[1].name = "leg", bones[1].parent = "arm.L", bones[1].head = bones[0].head, bones[1].tail = Vec3(-0.6, 0, 0.15);
  bones[2].name = "arm.R", bones[2].parent = "arm.L", bones[2].head = bones[0].head;
  bones[2].tail = Vec3(0.3, -0.5, 0.15);
  for (const bool move_joints : {true, false}) {
    FitOptions options;
    options.threads = 1;
    options.move_joints = move_joints;
    options.align = move_joints;
    const BoneFitResult reference = fit_bones(solid.V, solid.T, bones, options),
                        fit = fit_bones(loose.V, loose.T, bones, options);
    EXPECT_EQ(fit.head_tail, reference.head_tail) << move_joints;
    EXPECT_EQ(fit.vertex_weights.segment.topRows(solid.V.rows()), reference.vertex_weights.segment) << move_joints;
    EXPECT_EQ(fit.vertex_weights.weight.topRows(solid.V.rows()), reference.vertex_weights.weight) << move_joints;
    EXPECT_TRUE(fit.vertex_weights.weight.allFinite());
    for (const Eigen::Index i : {solid.V.rows(), solid.V.rows() + 1})
      EXPECT_DOUBLE_EQ(fit.vertex_weights.weight.row(i).sum(), 1.0) << move_joints;
  }
}

TEST(robustness, inward_soup_is_flipped_and_fits_the_same) {
  const Mesh turned = inward(clean_solid());
  const Domain domain = prepare_domain(turned.V, turned.T);
  EXPECT_TRUE(domain.flipped);
  EXPECT_FALSE(domain.warnings.empty());
  expect_robust(turned, "inward", 1e-9, 1e-6);
}

TEST(robustness, holes_give_the_same_cells_and_fit) {
  // Removing one triangle in 40 leaves holes, which prepare_domain closes (hole_filling.h): each comes back as the
  // triangle that was removed, so the volume and the fit are the clean mesh's (Fig. 11).
  const Mesh holed = with_holes(unshared(with_t_junctions(clean_solid())), 40);
  EXPECT_NEAR(prepare_domain(holed.V, holed.T).volume, prepare_domain(clean_solid().V, clean_solid().T).volume, 1e-12);
  expect_robust(holed, "holes", 1e-9, 1e-3);
}

TEST(robustness, overlapping_components_are_counted_with_their_winding) {
  // Two overlapping boxes: the overlap is inside twice, in the soup's volume and in the cells alike.
  const Mesh mesh =
      merged(box(Vec3(-0.7, -0.2, 0), Vec3(0.2, 0.2, 0.3)), box(Vec3(-0.2, -0.6, 0), Vec3(0.7, 0.6, 0.3)));
  const Domain domain = prepare_domain(mesh.V, mesh.T);
  EXPECT_NEAR(domain.volume, 0.9 * 0.4 * 0.3 + 0.9 * 1.2 * 0.3, 1e-12);
  double mass = 0;
  for (const CellMoments& cell :
       clipped_cells(domain, random_points(30, domain.bbox_min, domain.bbox_max, 2), ClipMethod::fast))
    mass += cell.mass;
  EXPECT_NEAR(mass, domain.volume, 1e-9 * domain.volume);
  const Graph g = y_graph();
  const FitResult fit = fit_graph(mesh.V, mesh.T, g.X, g.E);
  EXPECT_TRUE(fit.joints.allFinite());
  EXPECT_GT(fit.iterations, 0);
}

}  // namespace
}  // namespace graphcvt::testing
