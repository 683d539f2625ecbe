#include "sph/cloud_in_cell.hpp"

#include <cmath>

namespace lcmsph {

std::vector<double> resin_occupancy(const Particles& P, const NodeGrid& grid, bool with_gate_buffers) {
  std::vector<double> occupancy(static_cast<std::size_t>(grid.nx * grid.ny), 0.0);
  const double inv_dx = 1.0 / grid.spacing;
  for (std::size_t k = 0; k < P.size(); ++k) {
    if (P.kind[k] != ParticleKind::resin && !(with_gate_buffers && P.kind[k] == ParticleKind::inlet)) continue;
    const double fx = (P.x[k] - grid.origin.x) * inv_dx - 0.5, fy = (P.y[k] - grid.origin.y) * inv_dx - 0.5;
    const long i = static_cast<long>(std::floor(fx)), j = static_cast<long>(std::floor(fy));
    const double tx = fx - i, ty = fy - j;
    const double share = P.m[k] / P.rho[k] * inv_dx * inv_dx;
    const double wx[2] = {1.0 - tx, tx}, wy[2] = {1.0 - ty, ty};
    for (int b = 0; b < 2; ++b) {
      for (int a = 0; a < 2; ++a) {
        const long ii = i + a, jj = j + b;
        if (ii < 0 || jj < 0 || ii >= grid.nx || jj >= grid.ny) continue;
        occupancy[grid.index(ii, jj)] += share * wx[a] * wy[b];
      }
    }
  }
  return occupancy;
}

}  // namespace lcmsph
