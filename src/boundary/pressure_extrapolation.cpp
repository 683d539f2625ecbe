#include "boundary/pressure_extrapolation.hpp"

#include <algorithm>

namespace lcmsph {

ExtrapolatedState extrapolate_from_fluid(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                                         std::size_t t, Vec2 g, double D, bool include_inlet,
                                         const Vec2* wall_normal, const FlowFields* porous) {
  ExtrapolatedState s;
  double sum_p = 0.0, sum_vx = 0.0, sum_vy = 0.0;
  for (std::uint32_t k = lists.offsets[t]; k < lists.offsets[t + 1]; ++k) {
    const std::uint32_t f = lists.indices[k];
    const ParticleKind kind = P.kind[f];
    if (kind == ParticleKind::wall || kind == ParticleKind::outlet || (kind == ParticleKind::inlet && !include_inlet)) continue;
    const double w = std::max(0.0, K.w[k]);
    if (w == 0.0) continue;
    const double rx = P.x[t] - P.x[f], ry = P.y[t] - P.y[f];
    double vx = P.vx[f], vy = P.vy[f];
    if (wall_normal) {
      const double vn = vx * wall_normal->x + vy * wall_normal->y;
      vx -= vn * wall_normal->x;
      vy -= vn * wall_normal->y;
    }
    double gradient_x, gradient_y;
    if (porous != nullptr) {
      const Tensor2& R = porous->resistance[f];
      const double rho = P.rho[f] / porous->porosity_scale[f];
      gradient_x = rho * g.x - (R.xx * vx + R.xy * vy);
      gradient_y = rho * g.y - (R.xy * vx + R.yy * vy);
    } else {
      gradient_x = P.rho[f] * g.x - D * vx;
      gradient_y = P.rho[f] * g.y - D * vy;
    }
    sum_p += w * (P.p[f] + gradient_x * rx + gradient_y * ry);
    sum_vx += w * P.vx[f];
    sum_vy += w * P.vy[f];
    s.weight += w;
  }
  if (s.weight > 0.0) {
    s.pressure = sum_p / s.weight;
    s.vx = sum_vx / s.weight;
    s.vy = sum_vy / s.weight;
  }
  return s;
}

}  // namespace lcmsph
