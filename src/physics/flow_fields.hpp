#pragma once
// Per-particle scratch fields of one force evaluation: what the physics terms read besides the
// particle state, and what they write (accelerations and density rates).
#include <cstddef>
#include <vector>

#include "physics/permeability_tensor.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

struct FlowFields {
  // Velocity a particle shows its neighbours in the viscous term: resin and gate buffer their own,
  // walls the no-slip mirror 2 v_wall - v~ of Adami et al. (2012).
  std::vector<double> visc_vx, visc_vy;
  // Eq. (12) strain rate of the resin (symmetric: xx, xy, yy).
  std::vector<double> phi_xx, phi_xy, phi_yy;
  // Colour-function gradient n of eq. (19), resin only.
  std::vector<double> normal_x, normal_y;
  // Per-particle factors of the pair sums, computed once per evaluation (so the pair loops have no
  // divisions and no branches): V = m/rho, p/rho^2, 1/rho^2, and for the viscous term phi/rho^2 of the
  // resin (0 elsewhere) and 1/rho^2 of the others (0 for resin: they take the resin's phi_i).
  std::vector<double> volume, p_over_rho2, inv_rho2;
  std::vector<double> sxx_over_rho2, sxy_over_rho2, syy_over_rho2, borrow_inv_rho2;
  // Results: Dv/Dt and Drho/Dt.
  std::vector<double> ax, ay, drho;
  // grad C of particle shifting (resin).
  std::vector<double> shift_x, shift_y;
  // Renormalised gradient of the intrinsic density, for the density diffusion (resin).
  std::vector<double> density_gradient_x, density_gradient_y;
  // 1 where a resin particle's support is complete (no front within it; walls count), for the same.
  std::vector<double> full_support;
  // Zoned or anisotropic preforms only (all empty for one isotropic preform, whose numbers are in
  // ModelParameters). Per particle: s = eps / eps_bulk, the solver carrying rho* = s rho, the resin mass
  // per mixture volume over the bulk's (docs/model.md, "Porosity that varies in space": a particle crossing
  // from eps1 to eps2 must not read as a compression), so that its intrinsic density is rho* / s;
  // the Darcy resistance eps mu K^-1; the Forchheimer coefficient.
  std::vector<double> porosity_scale;
  std::vector<Tensor2> resistance;
  std::vector<double> forchheimer;
  bool porous() const { return !porosity_scale.empty(); }

  void resize(std::size_t n) {
    for (auto* v : {&visc_vx, &visc_vy, &phi_xx, &phi_xy, &phi_yy, &normal_x, &normal_y, &ax, &ay, &drho, &shift_x, &shift_y, &density_gradient_x, &density_gradient_y, &full_support, &volume,
                   &p_over_rho2, &inv_rho2, &sxx_over_rho2, &sxy_over_rho2, &syy_over_rho2, &borrow_inv_rho2})
      v->assign(n, 0.0);
  }
};

// Particle j's factors of the viscous sum: phi_j/rho_j^2 for resin (0 elsewhere), 1/rho_j^2 for the
// others (0 for resin). Needs fields.inv_rho2, and for resin fields.phi_*.
inline void set_viscous_factors(const Particles& P, FlowFields& F, std::size_t j) {
  const bool resin = P.kind[j] == ParticleKind::resin;
  F.sxx_over_rho2[j] = resin ? F.phi_xx[j] * F.inv_rho2[j] : 0.0;
  F.sxy_over_rho2[j] = resin ? F.phi_xy[j] * F.inv_rho2[j] : 0.0;
  F.syy_over_rho2[j] = resin ? F.phi_yy[j] * F.inv_rho2[j] : 0.0;
  F.borrow_inv_rho2[j] = resin ? 0.0 : F.inv_rho2[j];
}

// Particle i's factors of the pair sums, V = m/rho, 1/rho^2 and p/rho^2 (and for a particle other than
// resin its viscous factors: the resin's come with its strain rate), set by whichever pass makes i's
// p, rho and m final for the evaluation, so that no pass of its own, and no barrier, is needed for them.
inline void set_pair_factors(const Particles& P, FlowFields& F, std::size_t i) {
  F.volume[i] = P.m[i] / P.rho[i];
  F.inv_rho2[i] = 1.0 / (P.rho[i] * P.rho[i]);
  F.p_over_rho2[i] = P.p[i] * F.inv_rho2[i];
  if (P.kind[i] != ParticleKind::resin) set_viscous_factors(P, F, i);
}

}  // namespace lcmsph
