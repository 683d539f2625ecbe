// The 3D part's Darcy solver's fill (darcy_part_solver.hpp): the front's share of the flux out of the
// pressure domain, the step length, the fill and its overfill, the vents' outflow and the gates'
// inflow, and the velocity for the outputs. The rules are darcy_cv_solver_fill.cpp's; the nearest
// nodes are the lattice's 26 (its Moore neighbourhood, as the eight are in 2D).
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "solvers/darcy_part_solver.hpp"
#include "solvers/darcy_solution.hpp"
#include "solvers/front_share.hpp"

namespace lcmsph {

namespace {

constexpr int kSpillPasses = 8;
constexpr int kNearest = 3;  // |offset|^2 of the farthest of the 26 nearest, in spacings^2

}  // namespace

void DarcyPartSolver::fill_front() {
  ScopedPhase timer(phase_times_, "fill");
  const Particles& P = particles_;
  mark_front_nodes();
  share_flux_to_the_front();
  const double fastest = front_inflows();
  const DarcyStepLimits limits{courant_ * kernel_.h(), scheduled_gates_ ? 0.5 * max_gate_velocity_ : 0.0,
                               max_time_step_, time_, end_time_};
  const double speed = fastest * dx_;
  dt_ = darcy_step_length(speed, speed, TrappedAir{}, limits);
  vent_and_inject();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (dry(i)) fill_[i] = std::max(0.0, fill_[i] + dt_ * inflow_[i]);
  spill_overfill();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (dry(i) && fill_[i] >= 1.0 - 1e-9) filled_[i] = 1;
}

// at_front_: the dry nodes with a full node or a gate buffer among their 26 nearest.
void DarcyPartSolver::mark_front_nodes() {
  const Particles& P = particles_;
  const std::size_t n = P.size();
  at_front_.assign(n, 0);
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (!dry(i)) continue;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1] && !at_front_[i]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      at_front_[i] = (filled_[j] || P.kind[j] == ParticleKind::inlet) && offset_squared(i, j) <= kNearest;
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (dry_wall_[i]) at_front_[i] = at_front_[static_cast<std::size_t>(wall_mirror_[i])];
}

// Per wet particle, what it sends to the dry nodes (and the walls standing for them) goes to the front
// nodes of its support (solvers/front_share.hpp, as in 2D).
void DarcyPartSolver::share_flux_to_the_front() {
  share_flux_to_the_front_of(lists_, conductance_, at_front_, [this](std::size_t i) { return wet(i); },
                             [this](std::size_t j) { return takes_inflow(j); },
                             [this](std::size_t i, std::uint32_t k, std::size_t j) { return pair_flux(i, k, j); },
                             front_);
}

// inflow_ of every dry node, as a fraction of its volume per second (with what the walls mirroring it
// take); returns the largest.
double DarcyPartSolver::front_inflows() {
  const std::size_t n = particles_.size();
  const double cell = eps_ * dx_ * dx_ * dx_;
  front_inflows_of(lists_, conductance_, at_front_, front_, [this](std::size_t i) { return takes_inflow(i); },
                   [this](std::size_t j, std::uint32_t k, std::size_t i) { return pair_flux(j, k, i); },
                   [cell](std::size_t) { return cell; }, inflow_);
  for (std::size_t i = 0; i < n; ++i)
    if (dry_wall_[i]) {
      inflow_[static_cast<std::size_t>(wall_mirror_[i])] += inflow_[i];
      inflow_[i] = 0.0;
    }
  double fastest = 0.0;
  for (std::size_t i = 0; i < n; ++i) fastest = std::max(fastest, inflow_[i]);
  return fastest;
}

// Vented: what the wet particles send into the ambient nodes, in storage order. Injected: the gates'
// fluxes over the porosity (the part's volume they fill).
void DarcyPartSolver::vent_and_inject() {
  const Particles& P = particles_;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!wet(i) || P.kind[i] == ParticleKind::inlet) continue;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      if (!ambient(j)) continue;
      const double volume = pair_flux(i, k, j) * dt_ / eps_;
      vented_volume_ += volume;
      vent_records_[static_cast<std::size_t>(P.tag[j])].vented_volume += volume;
    }
  }
  record_vent_arrivals(vent_records_, time_ + dt_);
  for (double q : gate_flux_) injected_volume_ += q * dt_ / eps_;
}

// A node filled past 1 passes its excess on to its 26 nearest nodes not yet full, by conductance.
void DarcyPartSolver::spill_overfill() {
  const Particles& P = particles_;
  auto takes_spill = [&](std::size_t i, std::size_t j) {
    return cavity(j) && fill_[j] < 1.0 && j != i && offset_squared(i, j) <= kNearest;
  };
  for (int pass = 0; pass < kSpillPasses; ++pass) {
    bool spilled = false;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!cavity(i) || fill_[i] <= 1.0) continue;
      double weight = 0.0;
      for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k)
        if (takes_spill(i, lists_.indices[k])) weight += conductance_[k];
      if (weight <= 0.0) continue;  // enclosed: it stays, and the volume with it
      const double excess = fill_[i] - 1.0;
      fill_[i] = 1.0;
      for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
        const std::uint32_t j = lists_.indices[k];
        if (takes_spill(i, j)) fill_[j] += excess * conductance_[k] / weight;
      }
      spilled = true;
    }
    if (!spilled) break;
  }
}

// v = -(k / eps) grad p at the nodes holding resin, grad p by least squares over the support weighted by
// the pairs' conductances; |grad p| kept for the front's pressures of the next step.
void DarcyPartSolver::darcy_velocities_from_pressure() {
  Particles& P = particles_;
  const std::size_t n = P.size();
  pressure_gradient_.assign(n, Vec3{});
  const Tensor3& k = mobility_tensor_;
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    P.vx[i] = P.vy[i] = P.vz[i] = 0.0;
    if (!cavity(i) || fill_[i] <= 0.0) continue;
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (std::uint32_t p = lists_.offsets[i]; p < lists_.offsets[i + 1]; ++p) {
      const std::uint32_t j = lists_.indices[p];
      const double g = conductance_[p];
      const Eigen::Vector3d r(nodes_[j][0] - nodes_[i][0], nodes_[j][1] - nodes_[i][1], nodes_[j][2] - nodes_[i][2]);
      m += g * r * r.transpose();
      b += g * (P.p[j] - P.p[i]) * r;
    }
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(m);
    if (ldlt.info() != Eigen::Success || !(m.determinant() > 0.0)) continue;
    const Eigen::Vector3d gradient = ldlt.solve(b) / dx_;
    pressure_gradient_[i] = {gradient.x(), gradient.y(), gradient.z()};
    const Eigen::Vector3d v = -(1.0 / eps_) * (k * gradient);
    P.vx[i] = v.x();
    P.vy[i] = v.y();
    P.vz[i] = v.z();
  }
}

}  // namespace lcmsph
