#pragma once
// Smoothing kernels W(r, h) with support 2h. The quartic of the paper (eq. 9) is the default;
// Wendland C2 is offered because it is positive everywhere and has a better gradient moment.
#include "case/case.hpp"

namespace lcmsph {

class Kernel {
 public:
  Kernel(KernelType type, double h, int dimension = 2);

  KernelType type() const { return type_; }
  double h() const { return h_; }
  double support() const { return 2.0 * h_; }  // both kernels vanish for s = r/h >= 2

  // W(r): the quartic dips below zero for 1.696 < s < 2 (minimum -0.0016 alpha at s = 1.8).
  double value(double r) const;
  // max(W, 0): for Shepard-type averages and extrapolations, which divide by a kernel sum and must
  // not let the quartic's negative tail flip or zero a weight (docs/numerics.md: 1e9 Pa spikes otherwise).
  double weight(double r) const;
  // dW/dr; the gradient with respect to x_i is derivative(r) * (x_i - x_j) / r.
  double derivative(double r) const;

  // W(r) and dW/dr / r together, for r < support (the inner loop of every force evaluation).
  void value_and_gradient_factor(double r, double& w, double& factor) const {
    if (type_ == KernelType::quartic) value_and_gradient_factor_of<KernelType::quartic>(r, w, factor);
    else value_and_gradient_factor_of<KernelType::wendland_c2>(r, w, factor);
  }
  // The same for a type known where the loop is written: no branch inside it, so that it vectorises.
  template <KernelType type>
  void value_and_gradient_factor_of(double r, double& w, double& factor) const {
    const double s = r * inv_h_;
    if constexpr (type == KernelType::quartic) {
      w = alpha_ * (2.0 / 3.0 + s * s * (-9.0 / 8.0 + s * (19.0 / 24.0 - 5.0 / 32.0 * s)));
      factor = alpha_ * inv_h_ * inv_h_ * (-9.0 / 4.0 + s * (19.0 / 8.0 - 5.0 / 8.0 * s));  // dW/dr / r
    } else {
      const double q = 1.0 - 0.5 * s, q3 = q * q * q;
      w = alpha_ * q3 * q * (2.0 * s + 1.0);
      factor = -5.0 * alpha_ * inv_h_ * inv_h_ * q3;
    }
  }

 private:
  KernelType type_;
  double h_;
  double inv_h_;
  double alpha_;  // normalisation alpha_d
};

}  // namespace lcmsph
