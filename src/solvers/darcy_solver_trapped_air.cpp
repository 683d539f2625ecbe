// The Darcy solver's trapped air (physics/trapped_air.hpp): each body of air enclosed by the resin is
// one more unknown of the pressure solve, its pressure p. Its ghosts (the unwetted nodes round it within
// a support of the resin) are tied to it, p_ghost = p + (the front's continuation, darcy_ghosts.hpp),
// and its balance is the air's: the resin's flux into it, Q, shrinks its volume V by dt Q, and the
// isothermal gas, backward Euler, gives p - p_old = (p_abs / V) dt Q. As a storage C = V / (p_abs dt) on
// the unknown's diagonal the matrix stays symmetric positive definite. Explicitly (the air's pressure
// held through the step) the front would move C h into the air every step whatever the balance, and
// swing about it: a 1D strip's front, near its rest, moves p_abs C h / (L - x) of pressure per step.
#include "boundary/darcy_ghosts.hpp"
#include "solvers/darcy_solver.hpp"

namespace lcmsph {

bool DarcySolver::is_trapped_ghost(std::size_t i) const {
  const Particles& P = particles_;
  return P.kind[i] == ParticleKind::air && P.tag[i] == kSurfaceGhostTag && trapped_air_.live_bodies() > 0 &&
         trapped_air_.body_at({P.x[i], P.y[i]}) >= 0;
}

// A trapped body's ghosts have lists, which hold the other ghosts too: air does not conduct.
void DarcySolver::cut_pairs_between_ghosts() {
  if (trapped_air_.live_bodies() == 0) return;
  const Particles& P = particles_;
  auto is_ghost = [&P](std::size_t j) { return P.kind[j] == ParticleKind::air && P.tag[j] != kFillerTag; };
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!is_ghost(i)) continue;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k)
      if (is_ghost(lists_.indices[k])) conductance_[k] = 0.0;
  }
}

void DarcySolver::tie_ghosts_to_trapped_air(std::size_t& unknowns) {
  roles_.storage.clear();
  body_unknown_.assign(trapped_air_.bodies().size(), -1);
  // Before the first step there is no step length to scale the storage: the air's pressure is held.
  if (trapped_air_.live_bodies() == 0 || dt_ <= 0.0) return;
  const Particles& P = particles_;
  const std::vector<TrappedAir::Body>& bodies = trapped_air_.bodies();
  std::vector<int> body_of(P.size(), -1);
  std::vector<char> connected(bodies.size(), 0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!is_trapped_ghost(i)) continue;
    const int b = trapped_air_.body_at({P.x[i], P.y[i]});
    body_of[i] = b;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1] && !connected[static_cast<std::size_t>(b)]; ++k)
      connected[static_cast<std::size_t>(b)] = conductance_[k] != 0.0 && roles_.unknown[lists_.indices[k]] >= 0;
  }
  const double ambient = trapped_air_.ambient_pressure();
  roles_.storage.assign(unknowns, 0.0);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (!bodies[b].alive() || !connected[b]) continue;
    const double storage = bodies[b].volume / ((bodies[b].pressure + ambient) * dt_);
    body_unknown_[b] = static_cast<int>(unknowns++);
    roles_.storage.push_back(storage);
    roles_.source.push_back(storage * bodies[b].pressure);
  }
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (body_of[i] < 0) continue;
    const auto b = static_cast<std::size_t>(body_of[i]);
    if (body_unknown_[b] < 0) continue;  // held at its pressure (set_surface_ghost_pressures added it)
    roles_.unknown[i] = body_unknown_[b];
    roles_.offset[i] = P.p[i] - bodies[b].pressure;
  }
}

}  // namespace lcmsph
