#include "graphcvt/joint_parametrisation.h"

#include <cmath>

namespace graphcvt {

Eigen::VectorXd FreeJoints::initial() const {
  Eigen::VectorXd theta(3 * free_.size());
  for (std::size_t f = 0; f < free_.size(); ++f) theta.segment<3>(3 * f) = start_.row(free_[f]).transpose() / unit_;
  return theta;
}

Points FreeJoints::joints(const Eigen::VectorXd& theta) const {
  Points X = start_;
  for (std::size_t f = 0; f < free_.size(); ++f) X.row(free_[f]) = unit_ * theta.segment<3>(3 * f).transpose();
  return X;
}

Eigen::VectorXd FreeJoints::pull_back(const Eigen::VectorXd&, const Points& joint_gradient) const {
  Eigen::VectorXd grad(3 * free_.size());
  for (std::size_t f = 0; f < free_.size(); ++f)
    grad.segment<3>(3 * f) = unit_ * joint_gradient.row(free_[f]).transpose();
  return grad;
}

AxisScaleTranslation::AxisScaleTranslation(const Points& start, double unit) : unit_(unit) {
  centre_ = 0.5 * (start.colwise().minCoeff() + start.colwise().maxCoeff()).transpose();
  offsets_ = start.rowwise() - centre_.transpose();
}

Points AxisScaleTranslation::joints(const Eigen::VectorXd& theta) const {
  const Vec3 scale = theta.segment<3>(3).array().exp();
  const Vec3 origin = centre_ + unit_ * theta.segment<3>(0);
  return (offsets_ * scale.asDiagonal()).rowwise() + origin.transpose();
}

Eigen::VectorXd AxisScaleTranslation::pull_back(const Eigen::VectorXd& theta, const Points& joint_gradient) const {
  const Vec3 scale = theta.segment<3>(3).array().exp();
  // dx_i/dt = unit I; dx_ik/ds_k = exp(s_k) (x0_ik - c_k).
  Eigen::VectorXd grad(6);
  grad.segment<3>(0) = unit_ * joint_gradient.colwise().sum().transpose();
  grad.segment<3>(3) = (joint_gradient.cwiseProduct(offsets_).colwise().sum().transpose()).cwiseProduct(scale);
  return grad;
}

}  // namespace graphcvt
