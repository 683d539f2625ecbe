#include "physics/density_diffusion.hpp"

#include <cmath>

#include "sph/gradient_moment.hpp"

namespace lcmsph {

namespace {

double intrinsic_density(const Particles& P, const FlowFields& F, std::size_t i) {
  return F.porous() ? P.rho[i] / F.porosity_scale[i] : P.rho[i];
}

}  // namespace

void renormalised_density_gradient(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                                   double correction, FlowFields& F) {
  const std::size_t n = P.size();
  const double lattice_moment = 1.0 / correction;
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    F.density_gradient_x[i] = F.density_gradient_y[i] = F.full_support[i] = 0.0;
    if (P.kind[i] != ParticleKind::resin) continue;
    const double rho_i = intrinsic_density(P, F, i);
    GradientMoment resin;  // the gradient from the resin alone, renormalised over it
    double gx = 0.0, gy = 0.0;
    const GradientMoment all = support_moment(
        P, lists, K, i, [&F](std::uint32_t j) { return F.volume[j]; },
        [&](std::uint32_t j, double v, double dx, double dy, double grad_x, double grad_y) {
          if (P.kind[j] != ParticleKind::resin) return;
          const double drho = intrinsic_density(P, F, j) - rho_i;
          resin.add(v, dx, dy, grad_x, grad_y);
          gx += v * drho * grad_x;
          gy += v * drho * grad_y;
        });
    if (all.complete(lattice_moment)) F.full_support[i] = 1.0;
    if (!(std::abs(resin.det()) > 1e-12 * (resin.xx * resin.xx + resin.yy * resin.yy))) continue;  // a lone particle
    const Vec2 g = resin.solve_transposed(gx, gy);
    F.density_gradient_x[i] = g.x;
    F.density_gradient_y[i] = g.y;
  }
}

void add_density_diffusion(const Particles& P, const NeighbourLists& lists, const PairKernels& K, double coefficient,
                           FlowFields& F) {
  const std::size_t n = P.size();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin || F.full_support[i] == 0.0) continue;
    const double rho_i = intrinsic_density(P, F, i);
    double sum = 0.0;
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists.indices[k];
      if (P.kind[j] != ParticleKind::resin || F.full_support[j] == 0.0) continue;
      const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i], r2 = dx * dx + dy * dy;
      if (!(r2 > 0.0)) continue;
      const double scale = 2.0 * (intrinsic_density(P, F, j) - rho_i) / r2;
      const double psi_x = scale * dx - (F.density_gradient_x[i] + F.density_gradient_x[j]);
      const double psi_y = scale * dy - (F.density_gradient_y[i] + F.density_gradient_y[j]);
      sum += F.volume[j] * (psi_x * K.grad_x[k] + psi_y * K.grad_y[k]);
    }
    F.drho[i] += coefficient * (F.porous() ? F.porosity_scale[i] : 1.0) * sum;
  }
}

}  // namespace lcmsph
