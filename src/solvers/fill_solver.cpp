#include "solvers/fill_solver.hpp"

#include <algorithm>
#include <cmath>

namespace lcmsph {

FlowDiagnostics resin_diagnostics(const Particles& P, double spacing, double rest_density, double cavity_area) {
  FlowDiagnostics d;
  const double half = 0.5 * spacing;
  d.front_xmin = d.front_ymin = 1e300;
  d.front_xmax = d.front_ymax = -1e300;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    ++d.resin_particles;
    d.resin_volume += P.m[i] / P.rho[i];
    d.resin_mass += P.m[i];
    d.front_xmin = std::min(d.front_xmin, P.x[i] - half);
    d.front_xmax = std::max(d.front_xmax, P.x[i] + half);
    d.front_ymin = std::min(d.front_ymin, P.y[i] - half);
    d.front_ymax = std::max(d.front_ymax, P.y[i] + half);
    d.max_density_variation = std::max(d.max_density_variation, std::abs(P.rho[i] - rest_density) / rest_density);
    d.max_speed = std::max(d.max_speed, std::hypot(P.vx[i], P.vy[i]));
  }
  if (d.resin_particles == 0) d.front_xmin = d.front_xmax = d.front_ymin = d.front_ymax = std::nan("");
  d.filled_fraction = d.resin_volume / cavity_area;
  d.total_particles = P.size();
  return d;
}

}  // namespace lcmsph
