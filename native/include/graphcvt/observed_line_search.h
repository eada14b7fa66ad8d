// LBFGS++'s strong-Wolfe line search with a hook after each accepted step.
//
// LBFGS++ 0.1.0 has no iteration callback; the line search is a template argument of the solver and runs exactly
// once per iteration, so wrapping it is the one place where every iterate (x, F, grad F) can be observed.
#pragma once

#include <LBFGS.h>

namespace graphcvt {

template <typename Scalar>
class ObservedLineSearch {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  // Foo must provide `void on_iteration(Scalar fx, const Vector& x, const Vector& grad)`.
  template <typename Foo>
  static void LineSearch(Foo& f, Scalar& fx, Vector& x, Vector& grad, Scalar& step, const Vector& drt, const Vector& xp,
                         const LBFGSpp::LBFGSParam<Scalar>& param) {
    LBFGSpp::LineSearchNocedalWright<Scalar>::LineSearch(f, fx, x, grad, step, drt, xp, param);
    f.on_iteration(fx, x, grad);
  }
};

}  // namespace graphcvt
