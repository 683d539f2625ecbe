#include "physics/darcy_velocity.hpp"

#include <algorithm>
#include <cmath>

namespace lcmsph {

void corrected_gradients(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                         const std::vector<double>& f, std::vector<double>& out_x, std::vector<double>& out_y) {
  const std::size_t n = P.size();
  out_x.assign(n, 0.0);
  out_y.assign(n, 0.0);
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    double mxx = 0.0, mxy = 0.0, myx = 0.0, myy = 0.0, gx = 0.0, gy = 0.0;
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists.indices[k];
      const double v = P.m[j] / P.rho[j];
      const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i];
      const double wx = v * K.grad_x[k], wy = v * K.grad_y[k];
      // M = sum V grad W (x) (x_j - x_i): grad f = M^-1 sum V (f_j - f_i) grad W is exact for linear f.
      mxx += wx * dx; mxy += wx * dy; myx += wy * dx; myy += wy * dy;
      const double df = f[j] - f[i];
      gx += wx * df;
      gy += wy * df;
    }
    const double det = mxx * myy - mxy * myx;
    if (std::abs(det) > 1e-6 * (mxx * mxx + myy * myy) && det != 0.0) {
      out_x[i] = (myy * gx - mxy * gy) / det;
      out_y[i] = (-myx * gx + mxx * gy) / det;
    } else {  // too few neighbours for the correction (an isolated particle): the plain gradient
      out_x[i] = gx;
      out_y[i] = gy;
    }
  }
}

double darcy_velocities(Particles& P, const NeighbourLists& lists, const PairKernels& K,
                        const std::vector<Tensor2>& mobility, const std::vector<double>& porosity, Vec2 rho_g,
                        std::vector<double>& gx, std::vector<double>& gy) {
  corrected_gradients(P, lists, K, P.p, gx, gy);
  double max_speed2 = 0.0;
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static, 256) reduction(max : max_speed2)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const Tensor2& k = mobility[i];
    const double cxx = k.xx / porosity[i], cxy = k.xy / porosity[i], cyy = k.yy / porosity[i];
    const double fx = gx[i] - rho_g.x, fy = gy[i] - rho_g.y;
    P.vx[i] = -(cxx * fx + cxy * fy);
    P.vy[i] = -(cxy * fx + cyy * fy);
    max_speed2 = std::max(max_speed2, P.vx[i] * P.vx[i] + P.vy[i] * P.vy[i]);
  }
  return std::sqrt(max_speed2);
}

}  // namespace lcmsph
