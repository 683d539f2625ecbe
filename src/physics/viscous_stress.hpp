#pragma once
#include "physics/flow_fields.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/pair_sum.hpp"

namespace lcmsph {
// Eq. (12): strain rate phi_i^ab = sum_j V_j (v_ji^b dW/dx^a + v_ji^a dW/dx^b) - 2/3 (sum_j V_j v_ji . grad W) d^ab,
// with v the velocity each neighbour shows (fields.visc_v*: no-slip mirror for walls). Resin only.
void strain_rate(const Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                 FlowFields& fields);

// Second term of eq. (10): sum_j m_j mu (phi_i/rho_i^2 + phi_j/rho_j^2)^ab dW/dx^b. For a wall or gate
// neighbour, which carries no strain rate of its own, phi_j = phi_i (the stress is continued into it).
// Needs fields.volume, inv_rho2, and the *_over_rho2 / borrow_inv_rho2 factors (prepare_viscous_factors).
void prepare_viscous_factors(const Particles& particles, FlowFields& fields);
void add_viscous_force(const Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                       double viscosity, FlowFields& fields);

// strain_rate as a term of sum_pairs (sph/pair_sum.hpp), for resin particles: it writes fields.phi_* and
// the particle's viscous factors (set_viscous_factors of flow_fields.hpp; the other particles' are
// set with their state, set_pair_factors).
// Needs fields.volume, visc_vx, visc_vy, inv_rho2.
struct StrainRateTerm {
  const Particles& P;
  FlowFields& F;
  double ux_i = 0.0, uy_i = 0.0, gxx = 0.0, gxy = 0.0, gyx = 0.0, gyy = 0.0;  // g_ab = sum_j V_j v_ji^a dW/dx^b

  void begin(std::size_t i) {
    ux_i = F.visc_vx[i];
    uy_i = F.visc_vy[i];
    gxx = gxy = gyx = gyy = 0.0;
  }
  void add(const NeighbourPair& p) {
    const double vol = F.volume[p.j];
    const double ux = F.visc_vx[p.j] - ux_i, uy = F.visc_vy[p.j] - uy_i;
    gxx += vol * ux * p.grad_x;
    gxy += vol * ux * p.grad_y;
    gyx += vol * uy * p.grad_x;
    gyy += vol * uy * p.grad_y;
  }
  void end(std::size_t i) {
    const double div = gxx + gyy;
    F.phi_xx[i] = 2.0 * gxx - 2.0 / 3.0 * div;
    F.phi_yy[i] = 2.0 * gyy - 2.0 / 3.0 * div;
    F.phi_xy[i] = gxy + gyx;
    set_viscous_factors(P, F, i);
  }
};

// add_viscous_force as a term of sum_pairs, for resin particles: adds to fields.ax, ay.
struct ViscousForceTerm {
  const Particles& P;
  FlowFields& F;
  double viscosity = 0.0;
  double inv_rho2_i = 0.0, pxx = 0.0, pxy = 0.0, pyy = 0.0, sx = 0.0, sy = 0.0;

  void begin(std::size_t i) {
    inv_rho2_i = F.inv_rho2[i];
    pxx = F.phi_xx[i];
    pxy = F.phi_xy[i];
    pyy = F.phi_yy[i];
    sx = sy = 0.0;
  }
  void add(const NeighbourPair& p) {
    // phi_i/rho_i^2 + phi_j/rho_j^2, with phi_j = phi_i for a wall or gate neighbour
    const double own = inv_rho2_i + F.borrow_inv_rho2[p.j];
    const double sxx = pxx * own + F.sxx_over_rho2[p.j];
    const double sxy = pxy * own + F.sxy_over_rho2[p.j];
    const double syy = pyy * own + F.syy_over_rho2[p.j];
    sx += P.m[p.j] * (sxx * p.grad_x + sxy * p.grad_y);
    sy += P.m[p.j] * (sxy * p.grad_x + syy * p.grad_y);
  }
  void end(std::size_t i) {
    F.ax[i] += viscosity * sx;
    F.ay[i] += viscosity * sy;
  }
};
}  // namespace lcmsph
