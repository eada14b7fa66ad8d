// The gradient of F (Eq. 6, section 4.3) against central finite differences, with fixed lambdas.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "graphcvt/domain.h"
#include "graphcvt/energy.h"
#include "graphcvt/joint_parametrisation.h"
#include "graphcvt/regularisation.h"
#include "test_meshes.h"

namespace graphcvt::testing {
namespace {

// A tree of 6 joints (a chain with a branch) placed at random inside the box [lo, hi].
struct RandomGraph {
  Points X;
  Segments E;
};

RandomGraph random_tree(const Vec3& lo, const Vec3& hi, unsigned seed) {
  RandomGraph g;
  g.X = random_points(6, lo + 0.2 * (hi - lo), hi - 0.2 * (hi - lo), seed);
  g.E.resize(5, 2);
  g.E << 0, 1, 1, 2, 2, 3, 1, 4, 4, 5;
  return g;
}

Points finite_difference_gradient(const std::function<double(const Points&)>& f, const Points& X, double step) {
  Points grad(X.rows(), 3);
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    for (int k = 0; k < 3; ++k) {
      Points plus = X, minus = X;
      plus(i, k) += step;
      minus(i, k) -= step;
      grad(i, k) = (f(plus) - f(minus)) / (2 * step);
    }
  return grad;
}

void expect_gradient_matches(const Mesh& mesh, const std::string& name, double gamma) {
  const Domain domain = prepare_domain(mesh.V, mesh.T);
  const double step = 1e-6 * domain.bbox_diagonal();
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const RandomGraph g = random_tree(domain.bbox_min, domain.bbox_max, seed);
    const Samples samples = sample_graph(g.X, g.E, 0.08 * domain.bbox_diagonal());
    const Energy energy = evaluate_energy(domain, g.X, g.E, samples, gamma);
    const Points numeric = finite_difference_gradient(
        [&](const Points& X) { return evaluate_energy(domain, X, g.E, samples, gamma).value; }, g.X, step);
    EXPECT_LE((numeric - energy.gradient).norm(), 1e-5 * energy.gradient.norm())
        << name << " seed " << seed << "\nanalytic\n"
        << energy.gradient << "\nnumeric\n"
        << numeric;
  }
}

TEST(gradient, cvt_part_matches_finite_differences) {
  expect_gradient_matches(box(Vec3(-1, -0.5, -0.5), Vec3(1, 0.5, 0.5)), "box", 0.0);
  expect_gradient_matches(l_solid(), "l_solid", 0.0);
  expect_gradient_matches(torus(1.0, 0.4, 20, 10), "torus", 0.0);
}

TEST(gradient, full_objective_matches_finite_differences) {
  expect_gradient_matches(box(Vec3(-1, -0.5, -0.5), Vec3(1, 0.5, 0.5)), "box", 0.15);
  expect_gradient_matches(y_solid(1.0, 0.3), "y_solid", 0.02);
  expect_gradient_matches(convex_polyhedron(40, 3), "convex_polyhedron", 0.05);
}

TEST(gradient, regularisation_matches_finite_differences) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const RandomGraph g = random_tree(Vec3(-1, -1, -1), Vec3(1, 1, 1), seed);
    Points grad = Points::Zero(g.X.rows(), 3);
    dirichlet_energy(g.X, g.E, grad);
    const Points numeric = finite_difference_gradient(
        [&](const Points& X) {
          Points unused = Points::Zero(X.rows(), 3);
          return dirichlet_energy(X, g.E, unused);
        },
        g.X, 1e-6);
    EXPECT_LE((numeric - grad).norm(), 1e-7 * grad.norm()) << "seed " << seed;
  }
}

TEST(gradient, regularisation_vanishes_on_a_straight_evenly_spaced_chain) {
  Points X(4, 3);
  X << 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0;
  Segments E(3, 2);
  E << 0, 1, 1, 2, 2, 3;
  Points grad = Points::Zero(4, 3);
  EXPECT_DOUBLE_EQ(dirichlet_energy(X, E, grad), 0.0);
  X(1, 1) = 0.5;  // bend joint 1: r_1 = (0, 0.5, 0), r_2 = (0, -0.25, 0)
  grad.setZero();
  EXPECT_DOUBLE_EQ(dirichlet_energy(X, E, grad), 0.25 + 0.0625);
}

// The chain rule of each parametrisation: dF/dtheta against finite differences of F(X(theta)).
TEST(gradient, parametrisations_pull_the_gradient_back_exactly) {
  const Mesh mesh = l_solid();
  const Domain domain = prepare_domain(mesh.V, mesh.T);
  const RandomGraph g = random_tree(domain.bbox_min, domain.bbox_max, 4);
  const Samples samples = sample_graph(g.X, g.E, 0.2);
  const FreeJoints free(g.X, {0, 2, 3, 5}, 0.05);
  const AxisScaleTranslation axes(g.X, 0.05);
  for (const JointParametrisation* map :
       {static_cast<const JointParametrisation*>(&free), static_cast<const JointParametrisation*>(&axes)}) {
    Eigen::VectorXd theta = map->initial();
    theta += 0.01 * Eigen::VectorXd::LinSpaced(theta.size(), -1, 1);
    auto F = [&](const Eigen::VectorXd& t) {
      return evaluate_energy(domain, map->joints(t), g.E, samples, 0.05).value;
    };
    const Eigen::VectorXd grad =
        map->pull_back(theta, evaluate_energy(domain, map->joints(theta), g.E, samples, 0.05).gradient);
    Eigen::VectorXd numeric(theta.size());
    for (Eigen::Index i = 0; i < theta.size(); ++i) {
      Eigen::VectorXd plus = theta, minus = theta;
      plus[i] += 1e-6;
      minus[i] -= 1e-6;
      numeric[i] = (F(plus) - F(minus)) / 2e-6;
    }
    EXPECT_LE((numeric - grad).norm(), 1e-5 * grad.norm());
  }
  EXPECT_EQ(free.joints(free.initial()), g.X);
  EXPECT_LE((axes.joints(axes.initial()) - g.X).norm(), 1e-15);
}

TEST(gradient, rest_shape_regularisation_vanishes_at_the_rest_shape_and_matches_differences) {
  const RandomGraph g = random_tree(Vec3(-1, -1, -1), Vec3(1, 1, 1), 8);
  Points grad = Points::Zero(g.X.rows(), 3);
  EXPECT_EQ(dirichlet_energy(g.X, g.E, grad, &g.X), 0.0);
  EXPECT_EQ(grad.norm(), 0.0);
  const Points moved = g.X + random_points(6, Vec3(-0.1, -0.1, -0.1), Vec3(0.1, 0.1, 0.1), 3);
  grad.setZero();
  dirichlet_energy(moved, g.E, grad, &g.X);
  const Points numeric = finite_difference_gradient(
      [&](const Points& X) {
        Points unused = Points::Zero(X.rows(), 3);
        return dirichlet_energy(X, g.E, unused, &g.X);
      },
      moved, 1e-6);
  EXPECT_LE((numeric - grad).norm(), 1e-7 * grad.norm());
}

}  // namespace
}  // namespace graphcvt::testing
