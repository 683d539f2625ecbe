#include "physics/pressure_gradient.hpp"

#include <algorithm>
#include <cmath>

#include "common/vec2.hpp"
#include "sph/gradient_moment.hpp"

namespace lcmsph {

void add_symmetric_pressure_gradient(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                                     double correction, FlowFields& F) {
  sum_pairs(indices_of(P, ParticleKind::resin), lists, K, SymmetricPressureTerm{P, F, correction});
}

void correct_pressure_gradient_by_moments(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                                          double correction, FlowFields& F) {
  const std::size_t n = P.size();
  const double lattice_moment = 1.0 / correction;
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const GradientMoment M = support_moment(P, lists, K, i, [&P](std::uint32_t j) { return P.m[j] / P.rho[j]; },
                                            [](std::uint32_t, double, double, double, double, double) {});
    if (M.complete(lattice_moment)) {  // a = M^-T a: the symmetric sum's error is along the gradient's direction
      const Vec2 a = M.solve_transposed(F.ax[i], F.ay[i]);
      F.ax[i] = a.x;
      F.ay[i] = a.y;
    } else {
      F.ax[i] *= correction;
      F.ay[i] *= correction;
    }
  }
}

void add_consistent_pressure_gradient(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                                      double correction, double ordering_pressure, FlowFields& F) {
  const std::size_t n = P.size();
  const double lattice_moment = 1.0 / correction;
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    double dx_sum = 0.0, dy_sum = 0.0, ox = 0.0, oy = 0.0;
    const GradientMoment M = support_moment(
        P, lists, K, i, [&F](std::uint32_t j) { return F.volume[j]; },
        [&](std::uint32_t j, double v, double, double, double grad_x, double grad_y) {
          dx_sum += v * (P.p[j] - P.p[i]) * grad_x;
          dy_sum += v * (P.p[j] - P.p[i]) * grad_y;
          ox += v * grad_x;
          oy += v * grad_y;
        });
    if (M.complete(lattice_moment)) {  // M^T grad p = the difference sum
      const Vec2 g = M.solve_transposed(dx_sum, dy_sum);
      F.ax[i] -= (g.x + 2.0 * ordering_pressure * ox) / P.rho[i];
      F.ay[i] -= (g.y + 2.0 * ordering_pressure * oy) / P.rho[i];
    } else {
      SymmetricPressureTerm front{P, F, correction};  // the symmetric form, for this particle
      sum_pairs_of(i, lists, K, front);
    }
  }
}

}  // namespace lcmsph
