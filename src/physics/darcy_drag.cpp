#include "physics/darcy_drag.hpp"

#include <algorithm>

namespace lcmsph {

void add_darcy_drag(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                    const ModelParameters& model, double self_weight, FlowFields& F) {
  const std::size_t n = P.size();
  const double coefficient = model.darcy_coefficient();
  const bool smoothed = model.darcy == DarcyForm::smoothed;
#pragma omp for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    double vx = P.vx[i], vy = P.vy[i];
    if (smoothed) {
      const double self = P.m[i] / P.rho[i] * self_weight;
      double sum_w = self, sum_vx = self * vx, sum_vy = self * vy;
      for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
        const std::uint32_t j = lists.indices[k];
        if (P.kind[j] != ParticleKind::resin) continue;
        const double wv = P.m[j] / P.rho[j] * std::max(0.0, K.w[k]);
        sum_w += wv;
        sum_vx += wv * P.vx[j];
        sum_vy += wv * P.vy[j];
      }
      vx = sum_vx / sum_w;  // sum_w >= the self weight W(0) V_i > 0
      vy = sum_vy / sum_w;
    }
    if (F.porous()) {  // -(eps mu K^-1 v) / rho*: scaled to the intrinsic density with the other terms
      const Tensor2& R = F.resistance[i];
      F.ax[i] -= (R.xx * vx + R.xy * vy) / P.rho[i];
      F.ay[i] -= (R.xy * vx + R.yy * vy) / P.rho[i];
      continue;
    }
    const double rate = coefficient / P.rho[i];
    F.ax[i] -= rate * vx;
    F.ay[i] -= rate * vy;
  }
}

}  // namespace lcmsph
