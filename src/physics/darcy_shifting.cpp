#include "physics/darcy_shifting.hpp"

#include "physics/particle_shifting.hpp"

#include <algorithm>
#include <cmath>

namespace lcmsph {

double shift_darcy_particles(Particles& P, const NeighbourLists& lists, const PairKernels& K, double coefficient,
                             double h, double dt, double empty_ghost_mass, double max_shift,
                             const std::vector<Tensor2>& anisotropy, double first_row_wall_pull,
                             std::vector<double>& shift_x, std::vector<double>& shift_y) {
  const bool anisotropic = !anisotropy.empty();
  const std::size_t n = P.size();
  shift_x.assign(n, 0.0);
  shift_y.assign(n, 0.0);
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    // w: sum over the walls of V grad_i W, which points towards them (grad_i W_ij = W' (x_i - x_j) / r, W' < 0)
    double gx = 0.0, gy = 0.0, wx = 0.0, wy = 0.0;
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
      if (P.kind[j] == ParticleKind::wall) {
        wx += volume * K.grad_x[k];
        wy += volume * K.grad_y[k];
      }
    }
    const bool at_wall = wx != 0.0 || wy != 0.0;
    if (anisotropic && !at_wall) {
      const Vec2 g = anisotropy[i] * Vec2{gx, gy};
      gx = g.x;
      gy = g.y;
    }
    const double speed = std::sqrt(P.vx[i] * P.vx[i] + P.vy[i] * P.vy[i]);
    if (at_front && speed > 0.0) {
      const double ux = P.vx[i] / speed, uy = P.vy[i] / speed;
      const double along = gx * ux + gy * uy;
      gx -= along * ux;
      gy -= along * uy;
    }
    // The move is -grad C: never deeper into a wall for a particle that is already nearer to it than
    // the lattice's first row (|w| above the first row's).
    if (at_wall && wx * wx + wy * wy > first_row_wall_pull * first_row_wall_pull) {
      const double w = std::sqrt(wx * wx + wy * wy), nx = wx / w, ny = wy / w;
      const double along_w = gx * nx + gy * ny;  // < 0: the move -grad C goes into the wall
      if (along_w < 0.0) {
        gx -= along_w * nx;
        gy -= along_w * ny;
      }
    }
    shift_x[i] = gx;  // grad C (across the flow at the front)
    shift_y[i] = gy;
  }
  return move_by_shift(P, shift_x, shift_y, coefficient, h, dt, max_shift);
}

double first_row_wall_pull(const Kernel& kernel, double dx, int layers) {
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx)) + 1;
  double pull = 0.0;  // y component: the walls are below
  for (int k = 0; k < layers; ++k) {
    for (int i = -reach; i <= reach; ++i) {
      const double rx = -i * dx, ry = (k + 1.0) * dx;  // x_i - x_wall
      const double r = std::sqrt(rx * rx + ry * ry);
      if (r >= kernel.support()) continue;
      pull += dx * dx * kernel.derivative(r) * ry / r;
    }
  }
  return std::abs(pull);
}

}  // namespace lcmsph
