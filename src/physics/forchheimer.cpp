#include <cmath>

#include "physics/body_forces.hpp"

namespace lcmsph {

void add_forchheimer_drag(const Particles& P, const ModelParameters& model, FlowFields& F) {
  if (F.porous()) {
    const std::size_t n = P.size();
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (P.kind[i] != ParticleKind::resin || F.forchheimer[i] == 0.0) continue;
      const double speed = std::hypot(P.vx[i], P.vy[i]);
      F.ax[i] -= F.forchheimer[i] * speed * P.vx[i];
      F.ay[i] -= F.forchheimer[i] * speed * P.vy[i];
    }
    return;
  }
  if (model.forchheimer == 0.0) return;
  const double eps = model.porosity;
  const double coefficient = eps * eps * eps * model.forchheimer / std::sqrt(model.permeability);
  const std::size_t n = P.size();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const double speed = std::hypot(P.vx[i], P.vy[i]);
    F.ax[i] -= coefficient * speed * P.vx[i];
    F.ay[i] -= coefficient * speed * P.vy[i];
  }
}

}  // namespace lcmsph
