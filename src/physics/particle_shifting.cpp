#include "physics/particle_shifting.hpp"

#include <algorithm>
#include <cmath>

namespace lcmsph {

void compute_shifting_gradient(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                               const AirLattice& air, const Kernel& kernel, FlowFields& F) {
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    double gx = 0.0, gy = 0.0;
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists.indices[k];
      const double volume = P.m[j] / P.rho[j];
      gx += volume * K.grad_x[k];
      gy += volume * K.grad_y[k];
    }
    // Near the front or a vent the support is incomplete and grad C points into the resin: shift only
    // along the surface (Lind et al. 2012), or the front would creep ahead of the resin behind it.
    if (!air.empty()) {
      Vec2 n = air.volume_gradient({P.x[i], P.y[i]}, kernel, true);
      const double len = norm(n);
      if (len * kernel.h() > 0.02) {
        n = (1.0 / len) * n;
        const double along = gx * n.x + gy * n.y;
        gx -= along * n.x;
        gy -= along * n.y;
      }
    }
    F.shift_x[i] = gx;
    F.shift_y[i] = gy;
  }
}

double move_by_shift(Particles& P, const std::vector<double>& grad_x, const std::vector<double>& grad_y,
                     double coefficient, double h, double dt, double max_shift) {
  const std::size_t n = P.size();
  double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const double scale = -coefficient * h * std::hypot(P.vx[i], P.vy[i]) * dt;
    double dx = scale * grad_x[i], dy = scale * grad_y[i];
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

double apply_particle_shifting(Particles& P, const FlowFields& F, double coefficient, double h, double dt,
                               double max_shift) {
  return move_by_shift(P, F.shift_x, F.shift_y, coefficient, h, dt, max_shift);
}

}  // namespace lcmsph
