#pragma once
// Symmetric 2x2 tensors of the preform: permeability K, mobility K / mu, Darcy resistance eps mu K^-1.
#include <cmath>

#include "common/vec2.hpp"

namespace lcmsph {

struct Tensor2 {
  double xx = 0.0, xy = 0.0, yy = 0.0;
};

inline Tensor2 operator*(double s, Tensor2 t) { return {s * t.xx, s * t.xy, s * t.yy}; }
inline Vec2 operator*(Tensor2 t, Vec2 v) { return {t.xx * v.x + t.xy * v.y, t.xy * v.x + t.yy * v.y}; }
inline double determinant(Tensor2 t) { return t.xx * t.yy - t.xy * t.xy; }
inline Tensor2 inverse(Tensor2 t) {
  const double d = determinant(t);
  return {t.yy / d, -t.xy / d, t.xx / d};
}
// e . T . e
inline double quadratic_form(Tensor2 t, double ex, double ey) { return t.xx * ex * ex + 2.0 * t.xy * ex * ey + t.yy * ey * ey; }

// The tensor with principal value k1 along the direction at angle_deg to the x axis and k2 across it:
// R diag(k1, k2) R^T.
inline Tensor2 principal_tensor(double k1, double k2, double angle_deg) {
  const double a = angle_deg * (3.14159265358979323846 / 180.0);
  const double c = std::cos(a), s = std::sin(a);
  return {c * c * k1 + s * s * k2, c * s * (k1 - k2), s * s * k1 + c * c * k2};
}

}  // namespace lcmsph
