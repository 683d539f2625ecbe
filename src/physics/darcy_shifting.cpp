#include "physics/darcy_shifting.hpp"

#include "physics/particle_shifting.hpp"

#include <algorithm>
#include <cmath>

namespace lcmsph {

double shift_darcy_particles(Particles& P, const NeighbourLists& lists, const PairKernels& K, double coefficient,
                             double h, double dt, double empty_ghost_mass, double max_shift,
                             std::vector<double>& shift_x, std::vector<double>& shift_y) {
  const std::size_t n = P.size();
  shift_x.assign(n, 0.0);
  shift_y.assign(n, 0.0);
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    double gx = 0.0, gy = 0.0;
    bool at_front = false;
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists.indices[k];
      if (P.kind[j] == ParticleKind::air) {
        at_front = at_front || (P.m[j] >= 0.99 * empty_ghost_mass && K.w[k] != 0.0);
        continue;
      }
      const double volume = P.m[j] / P.rho[j];
      gx += volume * K.grad_x[k];
      gy += volume * K.grad_y[k];
    }
    const double speed = std::sqrt(P.vx[i] * P.vx[i] + P.vy[i] * P.vy[i]);
    if (at_front && speed > 0.0) {
      const double ux = P.vx[i] / speed, uy = P.vy[i] / speed;
      const double along = gx * ux + gy * uy;
      gx -= along * ux;
      gy -= along * uy;
    }
    shift_x[i] = gx;  // grad C (across the flow at the front)
    shift_y[i] = gy;
  }
  return move_by_shift(P, shift_x, shift_y, coefficient, h, dt, max_shift);
}

}  // namespace lcmsph
