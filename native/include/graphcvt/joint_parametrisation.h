// What L-BFGS moves: the joints themselves, or one axis-aligned scale and translation of the whole graph.
#pragma once

#include <vector>

#include "graphcvt/types.h"

namespace graphcvt {

// Maps L-BFGS's variables theta to joints X and pulls dF/dX back to dF/dtheta (chain rule).
class JointParametrisation {
 public:
  virtual ~JointParametrisation() = default;
  virtual Eigen::VectorXd initial() const = 0;
  virtual Points joints(const Eigen::VectorXd& theta) const = 0;
  virtual Eigen::VectorXd pull_back(const Eigen::VectorXd& theta, const Points& joint_gradient) const = 0;
};

// The free joints, in units of `unit`: L-BFGS's first step has length 1 in its variables, which in the
// normalised units would be the whole bbox diagonal and throw limbs into other parts of the mesh. Later
// quasi-Newton steps do not depend on this scale.
class FreeJoints : public JointParametrisation {
 public:
  FreeJoints(const Points& start, std::vector<int> free_joints, double unit)
      : start_(start), free_(std::move(free_joints)), unit_(unit) {}
  Eigen::VectorXd initial() const override;
  Points joints(const Eigen::VectorXd& theta) const override;
  Eigen::VectorXd pull_back(const Eigen::VectorXd& theta, const Points& joint_gradient) const override;

 private:
  const Points& start_;
  std::vector<int> free_;
  double unit_;
};

// x_i = c + diag(exp(s)) (x0_i - c) + unit * t about the start's bbox centre c: theta = (t, s), six numbers. The
// graph keeps its shape and only finds its place and proportions in the mesh, as a first placement before the
// joints move one by one (the paper aligns bounding boxes instead, section 5).
class AxisScaleTranslation : public JointParametrisation {
 public:
  AxisScaleTranslation(const Points& start, double unit);
  Eigen::VectorXd initial() const override { return Eigen::VectorXd::Zero(6); }
  Points joints(const Eigen::VectorXd& theta) const override;
  Eigen::VectorXd pull_back(const Eigen::VectorXd& theta, const Points& joint_gradient) const override;

 private:
  Points offsets_;  // x0_i - c
  Vec3 centre_;
  double unit_;
};

}  // namespace graphcvt
