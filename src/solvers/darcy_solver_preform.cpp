// The preform side of the Darcy-projection solver (darcy_solver.hpp): gates and regions at setup, and
// the per-particle preform each step.
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "physics/directional_mobility.hpp"
#include "solvers/darcy_preform_setup.hpp"
#include "solvers/darcy_solver.hpp"

namespace lcmsph {

// The preform at each gate, from the region just inside it: its porosity, and its mobility normal to a
// segment gate (n.k.n: the gate line is an isobar, so the flux through it is k_nn |grad p|) or, round a
// port, sqrt(det k) (the mean radial mobility of an anisotropic preform).
std::vector<DarcyGates::GatePreform> gate_preforms(const Mold& mold, const ParticlePreform& preform, double dx) {
  std::vector<DarcyGates::GatePreform> out;
  for (const Opening& gate : mold.gates()) {
    const Vec2 inside = gate.is_circle() ? gate.centre + Vec2{gate.radius + 0.5 * dx, 0.0}
                                         : gate.from + (0.5 * gate.width) * gate.tangent + (0.5 * dx) * gate.inward_normal;
    const PreformRegion& region = preform.regions()[preform.region_at(inside)];
    const Tensor2& k = region.mobility;
    const double mobility = gate.is_circle() ? (region.isotropic ? k.xx : std::sqrt(determinant(k)))
                                             : (region.isotropic ? k.xx : quadratic_form(k, gate.inward_normal.x, gate.inward_normal.y));
    out.push_back({region.porosity, mobility, region.porosity / preform.bulk_porosity()});
  }
  return out;
}

std::vector<Tensor2> calibrated_directions(const ParticlePreform& preform, const Kernel& kernel, double dx) {
  std::vector<Tensor2> out;
  if (!preform.anisotropic()) return out;
  for (std::size_t r = 0; r < preform.regions().size(); ++r) {
    const std::optional<Tensor2> B = calibrate_directional_mobility(kernel, dx, preform.regions()[r].mobility);
    if (!B) {
      const PreformProperties& p = preform.map().properties(r);
      throw std::runtime_error(fmt::format("the anisotropy of {} (K1/K2 = {:.3g}) is too strong for the particle "
                                           "lattice's directions (at sph.smoothing_ratio = 1.5 a K1/K2 between 1/10 and 10 works at any angle)",
                                           r == 0 ? std::string("[preform]") : "zone '" + preform.map().name(r) + "'",
                                           p.permeability / p.permeability_2));
    }
    out.push_back(*B);
  }
  return out;
}


void DarcySolver::set_gates(const std::vector<GateState>& states) {
  for (std::size_t g = 0; g < states.size() && g < gates_.gate_count(); ++g) {
    if (states[g].open && !gates_.open(g)) first_solve_ = true;  // iterate the new resin's ghosts in
    gates_.set_state(g, states[g]);
  }
}

void DarcySolver::refresh_preform() {
  Particles& P = particles_;
  preform_.update(P, preform_fields_);
  const std::size_t n = P.size();
  if (!preform_.uniform()) {
    const double scale = derived_.model.rest_density / preform_.bulk_porosity();
    for (std::size_t i = 0; i < n; ++i)
      if (P.kind[i] == ParticleKind::resin) P.rho[i] = scale * preform_fields_.porosity[i];
  }
  if (region_directional_.empty()) {
    directional_.clear();
    shift_anisotropy_.clear();
    return;
  }
  directional_.resize(n);
  shift_anisotropy_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    directional_[i] = region_directional_[preform_fields_.region[i]];
    const Tensor2& k = preform_fields_.mobility_tensor[i];
    shift_anisotropy_[i] = (1.0 / std::sqrt(determinant(k))) * k;
  }
}

}  // namespace lcmsph
