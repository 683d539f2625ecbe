// The fixed-particle Darcy solver's fill (darcy_cv_solver.hpp): the front's share of the flux out of
// the pressure domain, the step length, the fill and its overfill, the vents' outflow and the gates'
// inflow, and the velocity for the outputs.
#include <algorithm>
#include <cmath>

#include "solvers/darcy_cv_solver.hpp"
#include "solvers/darcy_solution.hpp"
#include "solvers/front_share.hpp"

namespace lcmsph {

namespace {

constexpr int kSpillPasses = 8;

}  // namespace

// dt = C h / |v|front, the front's speed being a node's fill rate times dx: the fastest node of the
// front fills at most C h / dx of itself per step.
double DarcyCvSolver::time_step(double fastest_fill_rate) const {
  const DarcyStepLimits limits{courant_ * kernel_.h(), scheduled_gates_ ? 0.5 * derived_.max_gate_velocity : 0.0,
                               max_time_step_, time_, end_time_};
  // The front is the fastest node (the gate schedule's speed too, where it is faster).
  const double speed = std::max(fastest_fill_rate * derived_.model.spacing, limits.scheduled_gate_speed);
  return darcy_step_length(speed, speed, trapped_air_, limits);
}

// The flux out of the pressure domain: into the nodes of the front (not yet full, with a filled node
// or a gate buffer among their eight nearest), and into the ambient nodes behind the vents (vented).
// The Laplacian's support reaches three spacings: what a wet particle sends to dry nodes beyond the
// front goes to its front nodes instead, in proportion to what they take, so that the resin does not
// run a trickle ahead of its front (a 1D strip's front extent ran 2.8 dx ahead, and the mass held there
// put the front's isobar dx / 2 behind the resin: its gate pressure 2.6 % low). One explicit step of
// the fill, with the step length from the fastest node.
void DarcyCvSolver::fill_front() {
  ScopedPhase timer(phase_times_, "fill");
  const Particles& P = particles_;
  mark_front_nodes();
  share_flux_to_the_front();
  dt_ = time_step(front_inflows());
  vent_and_inject();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (dry(i)) fill_[i] = std::max(0.0, fill_[i] + dt_ * inflow_[i]);
  spill_overfill();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (dry(i) && fill_[i] >= kFullNode) filled_[i] = 1;
}

double DarcyCvSolver::pair_flux(std::size_t from, std::uint32_t k, std::size_t to) const {
  const Particles& P = particles_;
  const Vec2 rho_g = derived_.model.rest_density * derived_.model.gravity;
  return conductance_[k] * (P.p[from] - P.p[to] - (rho_g.x * (P.x[from] - P.x[to]) + rho_g.y * (P.y[from] - P.y[to])));
}

// at_front_: the dry nodes with a full node or a gate buffer among their eight nearest.
void DarcyCvSolver::mark_front_nodes() {
  const Particles& P = particles_;
  const std::size_t n = P.size();
  const double near2 = 2.25 * cell_area_;  // (1.5 dx)^2
  at_front_.assign(n, 0);
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (!dry(i)) continue;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1] && !at_front_[i]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i];
      at_front_[i] = conductance_[k] != 0.0 && (filled_[j] || P.kind[j] == ParticleKind::inlet) && dx * dx + dy * dy <= near2;
    }
  }
}

// Per wet particle, what it sends to the dry nodes goes to the front nodes of its support
// (solvers/front_share.hpp).
void DarcyCvSolver::share_flux_to_the_front() {
  share_flux_to_the_front_of(lists_, conductance_, at_front_, [this](std::size_t i) { return wet(i); },
                             [this](std::size_t j) { return dry(j); },
                             [this](std::size_t i, std::uint32_t k, std::size_t j) { return pair_flux(i, k, j); },
                             front_);
}

// inflow_ of every dry node, as a fraction of its area per second; returns the largest.
double DarcyCvSolver::front_inflows() {
  const std::vector<double>& eps = preform_fields_.porosity;
  front_inflows_of(lists_, conductance_, at_front_, front_, [this](std::size_t i) { return dry(i); },
                   [this](std::size_t j, std::uint32_t k, std::size_t i) { return pair_flux(j, k, i); },
                   [&](std::size_t i) { return eps[i] * cell_area_; }, inflow_);
  double fastest = 0.0;
  for (double q : inflow_) fastest = std::max(fastest, q);
  return fastest;
}

// Vented: what the wet particles send into the ambient nodes (in storage order: deterministic).
// Injected: the columns' fluxes (imposed, or solved for a pressure gate) over the gate's porosity.
void DarcyCvSolver::vent_and_inject() {
  const Particles& P = particles_;
  const std::vector<double>& eps = preform_fields_.porosity;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!wet(i) || P.kind[i] == ParticleKind::inlet) continue;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      if (conductance_[k] == 0.0 || !is_ambient_node(j)) continue;
      const double area = pair_flux(i, k, j) * dt_ / eps[i];
      totals_.outflow.vented_volume += area;
      totals_.outflow.vented_mass += area * derived_.model.rest_density * eps[i] / preform_.bulk_porosity();
      vent_records_[static_cast<std::size_t>(P.tag[j])].vented_volume += area;
    }
  }
  record_vent_arrivals(vent_records_, time_ + dt_);
  for (const GateColumn& col : gates_.columns()) {
    const DarcyGates::GatePreform& g = gate_preform_[col.gate];
    const double area = col.flux * dt_ / g.porosity;
    totals_.inject(area, area * derived_.model.rest_density * g.mass_scale);
  }
}

// A node filled past 1 in the step passes its excess on to its eight nearest nodes not yet full, by
// their conductances (the way the flux would have gone on); a few passes settle what a pass overfills.
void DarcyCvSolver::spill_overfill() {
  const Particles& P = particles_;
  const std::vector<double>& eps = preform_fields_.porosity;
  const double near2 = 2.25 * cell_area_;  // the eight nearest nodes
  auto takes_spill = [&](std::size_t i, std::size_t j) {
    const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i];
    return P.tag[j] == kCavityNodeTag && fill_[j] < 1.0 && j != i && dx * dx + dy * dy <= near2;
  };
  for (int pass = 0; pass < kSpillPasses; ++pass) {
    bool spilled = false;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.tag[i] != kCavityNodeTag || fill_[i] <= 1.0) continue;
      double weight = 0.0;
      for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
        const std::uint32_t j = lists_.indices[k];
        if (takes_spill(i, j)) weight += conductance_[k];
      }
      if (weight <= 0.0) continue;  // nowhere to go (enclosed): it stays, and the volume with it
      const double excess = (fill_[i] - 1.0) * eps[i];
      fill_[i] = 1.0;
      for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
        const std::uint32_t j = lists_.indices[k];
        if (takes_spill(i, j)) fill_[j] += excess * conductance_[k] / (weight * eps[j]);
      }
      spilled = true;
    }
    if (!spilled) break;
  }
}

// v = -(k / eps)(grad p - rho g) at the nodes holding resin, grad p - rho g by least squares over the
// support weighted by the pairs' conductances (exact for a linear field, no kernel needed); |grad p|
// kept for the front's pressures of the next step.
void DarcyCvSolver::darcy_velocities_from_pressure() {
  Particles& P = particles_;
  const std::size_t n = P.size();
  const Vec2 rho_g = derived_.model.rest_density * derived_.model.gravity;
  pressure_gradient_.assign(n, 0.0);
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    P.vx[i] = P.vy[i] = 0.0;
    if (P.tag[i] != kCavityNodeTag || fill_[i] <= 0.0) continue;
    double mxx = 0.0, mxy = 0.0, myy = 0.0, gx = 0.0, gy = 0.0;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      const double g = conductance_[k];
      if (g == 0.0) continue;
      const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i];
      const double dp = P.p[j] - P.p[i] - (rho_g.x * dx + rho_g.y * dy);
      mxx += g * dx * dx;
      mxy += g * dx * dy;
      myy += g * dy * dy;
      gx += g * dp * dx;
      gy += g * dp * dy;
    }
    const double det = mxx * myy - mxy * mxy;
    if (!(det > 0.0)) continue;
    const double ex = (myy * gx - mxy * gy) / det, ey = (mxx * gy - mxy * gx) / det;
    pressure_gradient_[i] = std::hypot(ex + rho_g.x, ey + rho_g.y);
    const Tensor2& k = preform_.regions()[preform_fields_.region[i]].mobility;
    const double inv_eps = 1.0 / preform_fields_.porosity[i];
    P.vx[i] = -inv_eps * (k.xx * ex + k.xy * ey);
    P.vy[i] = -inv_eps * (k.xy * ex + k.yy * ey);
  }
}

}  // namespace lcmsph
