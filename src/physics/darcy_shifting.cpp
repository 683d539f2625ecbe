#include "physics/darcy_shifting.hpp"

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
    const double speed = std::hypot(P.vx[i], P.vy[i]);
    if (at_front && speed > 0.0) {
      const double ux = P.vx[i] / speed, uy = P.vy[i] / speed;
      const double along = gx * ux + gy * uy;
      gx -= along * ux;
      gy -= along * uy;
    }
    const double scale = -coefficient * h * speed * dt;
    shift_x[i] = scale * gx;
    shift_y[i] = scale * gy;
  }
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    double dx = shift_x[i], dy = shift_y[i];
    const double len = std::hypot(dx, dy);
    if (len > max_shift) {
      dx *= max_shift / len;
      dy *= max_shift / len;
    }
    largest = std::max(largest, std::min(len, max_shift));
    P.x[i] += dx;
    P.y[i] += dy;
  }
  return largest;
}

}  // namespace lcmsph
