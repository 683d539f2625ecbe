#include "physics/pressure_gradient.hpp"

#include <algorithm>
#include <cmath>


namespace lcmsph {

void add_symmetric_pressure_gradient(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                                     double correction, FlowFields& F) {
  const std::size_t n = P.size();
#pragma omp for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const double pi_term = F.p_over_rho2[i];
    const double pi_term_wall = std::max(pi_term, 0.0);
    double sx = 0.0, sy = 0.0;
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists.indices[k];
      // A wall only pushes: in tension (p < 0) the symmetric term would pull resin into it.
      const bool wall = P.kind[j] == ParticleKind::wall;
      const double c = P.m[j] * (wall ? pi_term_wall + std::max(F.p_over_rho2[j], 0.0) : pi_term + F.p_over_rho2[j]);
      sx += c * K.grad_x[k];
      sy += c * K.grad_y[k];
    }
    F.ax[i] -= correction * sx;
    F.ay[i] -= correction * sy;
  }
}

void correct_pressure_gradient_by_moments(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                                          double correction, FlowFields& F) {
  const std::size_t n = P.size();
  const double lattice_moment = 1.0 / correction;
#pragma omp for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    double mxx = 0.0, mxy = 0.0, myx = 0.0, myy = 0.0;
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists.indices[k];
      const double v = P.m[j] / P.rho[j];
      const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i];
      mxx += v * dx * K.grad_x[k];
      mxy += v * dx * K.grad_y[k];
      myx += v * dy * K.grad_x[k];
      myy += v * dy * K.grad_y[k];
    }
    // With grad_i W = W' (x_i - x_j) / r and W' < 0, M is +moment I on the lattice.
    const double det = mxx * myy - mxy * myx;
    const bool complete = std::abs(mxx / lattice_moment - 1.0) < 0.2 && std::abs(myy / lattice_moment - 1.0) < 0.2 && det > 0.0;
    const double ax = F.ax[i], ay = F.ay[i];
    if (complete) {  // a = M^-T a: the symmetric sum's error is along the gradient's direction
      F.ax[i] = (myy * ax - myx * ay) / det;
      F.ay[i] = (-mxy * ax + mxx * ay) / det;
    } else {
      F.ax[i] = correction * ax;
      F.ay[i] = correction * ay;
    }
  }
}

}  // namespace lcmsph
