#pragma once
// The gradient moment of a particle's support, M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij: with
// grad_i W = W' (x_i - x_j) / r and W' < 0 it is +moment I on a full lattice support, and for a linear
// field f, sum_j V_j (f_j - f_i) grad_i W_ij = M^T grad f on any arrangement (renormalised gradients).
#include <cmath>

#include "common/vec2.hpp"

namespace lcmsph {

struct GradientMoment {
  double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0;

  void add(double volume, double dx, double dy, double grad_x, double grad_y) {
    xx += volume * dx * grad_x;
    xy += volume * dx * grad_y;
    yx += volume * dy * grad_x;
    yy += volume * dy * grad_y;
  }
  double det() const { return xx * yy - xy * yx; }
  // Both diagonal entries within 20 % of the lattice's: no front within the support.
  bool complete(double lattice_moment) const {
    return std::abs(xx / lattice_moment - 1.0) < 0.2 && std::abs(yy / lattice_moment - 1.0) < 0.2 && det() > 0.0;
  }
  // M^-T a
  Vec2 solve_transposed(double ax, double ay) const { return {(yy * ax - yx * ay) / det(), (-xy * ax + xx * ay) / det()}; }
};

}  // namespace lcmsph
