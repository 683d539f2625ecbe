#include "physics/trapped_air_force.hpp"

namespace lcmsph {

void add_trapped_air_force(const Particles& P, const AirLattice& air, const TrappedAir& trapped, const Kernel& kernel,
                           double correction, FlowFields& F) {
  constexpr double share = 2.0;  // the resin side carries the whole surface delta (capillary_csf.hpp)
  if (trapped.live_bodies() == 0) return;
  const std::size_t n = P.size();
  const double support = kernel.support();
  const std::vector<double>& pressure = trapped.node_pressure();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const Vec2 x{P.x[i], P.y[i]};
    long i0, i1, j0, j1;
    air.node_range(x, support, i0, i1, j0, j1);
    Vec2 push{0.0, 0.0};
    for (long j = j0; j <= j1; ++j) {
      for (long k = i0; k <= i1; ++k) {
        const long node = j * air.nx() + k;
        const double volume = air.air_volume(k, j) * pressure[static_cast<std::size_t>(node)];
        if (volume == 0.0) continue;
        const Vec2 d = x - air.node(k, j);
        const double r = norm(d);
        if (r >= support || r == 0.0) continue;
        const double f = kernel.derivative(r) / r;  // grad W(x - x_a) = f d
        push.x -= volume * f * d.x;
        push.y -= volume * f * d.y;
      }
    }
    const double scale = share * correction / P.rho[i];
    F.ax[i] += scale * push.x;
    F.ay[i] += scale * push.y;
  }
}

}  // namespace lcmsph
