#include "physics/body_forces.hpp"

namespace lcmsph {

void add_gravity(const Particles& P, Vec2 g, FlowFields& F) {
  if (g.x == 0.0 && g.y == 0.0) return;
  const std::size_t n = P.size();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    F.ax[i] += g.x;
    F.ay[i] += g.y;
  }
}

void scale_to_intrinsic_density(const Particles& P, FlowFields& F) {
  const std::size_t n = P.size();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    F.ax[i] *= F.porosity_scale[i];
    F.ay[i] *= F.porosity_scale[i];
  }
}

}  // namespace lcmsph
