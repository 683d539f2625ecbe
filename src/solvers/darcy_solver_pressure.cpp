// The Darcy-projection solver's pressure solve: the roles of the particles (unknowns and known
// offsets, physics/darcy_pressure_system.hpp), the assembly, the linear solve beside the density
// correction's, and the gates' fluxes from it.
#include <algorithm>
#include <cmath>

#include "boundary/darcy_ghosts.hpp"
#include "solvers/darcy_solution.hpp"
#include "solvers/darcy_solver.hpp"

namespace lcmsph {

namespace {
constexpr double kDensityTolerance = 1e-4;  // relative residual of the density correction's solve
}  // namespace

// The unknowns of the pressure solve and the known offsets (p_i = x[unknown_i] + offset_i): resin,
// walls with a list and fillers, in storage order (sort_by_lattice_row made it the lattice's row
// order); one per constant-velocity column that reaches the resin; one per body of trapped air.
void DarcySolver::assign_roles() {
  const Particles& P = particles_;
  const std::size_t n = P.size();
  roles_.unknown.assign(n, kKnown);
  roles_.offset.assign(n, 0.0);
  std::size_t u = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool takes_part = P.kind[i] == ParticleKind::resin || (P.kind[i] == ParticleKind::wall && lists_.count(i) > 0) ||
                            (P.kind[i] == ParticleKind::air && P.tag[i] == kFillerTag);
    if (takes_part) roles_.unknown[i] = static_cast<int>(u++);
  }
  roles_.source.assign(u, 0.0);
  const std::vector<int> column_unknown = number_gate_columns(u);
  roles_.unknowns = u;
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] == ParticleKind::air && P.tag[i] != kFillerTag) roles_.offset[i] = P.p[i];  // a ghost's own value
    else if (P.kind[i] == ParticleKind::inlet) set_buffer_role(i, column_unknown);
  }
  tie_ghosts_to_trapped_air(roles_.unknowns);  // one more unknown per body of trapped air
}

// One unknown per constant-velocity column, its pressure at the gate line, numbered from `u` on, with
// its flux eps U w_col as the source. A column whose buffer sees neither resin nor the front's ghosts
// (a gate opened later, before its first row is in) takes no part: its flux would go into a cluster of
// buffer unknowns with no pressure given anywhere.
std::vector<int> DarcySolver::number_gate_columns(std::size_t& u) {
  const Particles& P = particles_;
  const std::vector<GateColumn>& columns = gates_.columns();
  std::vector<char> connected(columns.size(), 0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::inlet) continue;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const ParticleKind other = P.kind[lists_.indices[k]];
      if (conductance_[k] != 0.0 && (other == ParticleKind::resin || other == ParticleKind::air)) {
        connected[static_cast<std::size_t>(P.tag[i])] = 1;
        break;
      }
    }
  }
  std::vector<int> column_unknown(columns.size(), kKnown);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (gates_.pressure_driven(k) || !connected[k]) continue;
    column_unknown[k] = static_cast<int>(u++);
    roles_.source.push_back(columns[k].flux);
  }
  return column_unknown;
}

// A buffer particle continues the field behind its gate line with the gate's normal gradient less
// gravity's, -dp/dn = q / (k w) - rho g.n (Darcy): from its column's unknown pressure, from a pressure
// gate's, or, a column not connected yet, at the front's pressure.
void DarcySolver::set_buffer_role(std::size_t i, const std::vector<int>& column_unknown) {
  const Particles& P = particles_;
  const auto k = static_cast<std::size_t>(P.tag[i]);
  const GateColumn& col = gates_.columns()[k];
  roles_.unknown[i] = column_unknown[k];
  if (!gates_.pressure_driven(k) && column_unknown[k] == kKnown) {
    roles_.offset[i] = capillary_pressure_;
    return;
  }
  const ModelParameters& model = derived_.model;
  const double slope = gates_.normal_gradient(k) - dot(model.rest_density * model.gravity, col.normal);
  const double depth = gates_.continuation_depth(k, {P.x[i], P.y[i]});
  roles_.offset[i] = (column_unknown[k] != kKnown ? 0.0 : col.pressure) + depth * slope;
}

void DarcySolver::solve_pressure(bool with_density_correction) {
  Particles& P = particles_;
  const ModelParameters& model = derived_.model;
  const Vec2 rho_g = model.rest_density * model.gravity;
  {
    ScopedPhase timer(phase_times_, "ghost_pressures");
    SurfacePressure surface{capillary_pressure_, model.spacing, model.darcy_coefficient(), rho_g};
    if (!preform_.uniform() || preform_.anisotropic()) surface.resistance = &preform_fields_.resistance;
    if (trapped_air_.live_bodies() > 0) surface.trapped_air = &trapped_air_;
    if (!region_front_pressure_.empty()) {
      surface.region_capillary = &region_front_pressure_;
      surface.region = &preform_fields_.region;
    }
    set_surface_ghost_pressures(P, lists_, mold_, surface);
  }
  {
    ScopedPhase timer(phase_times_, "roles");
    gates_.relax_pressure_gradients(lowest_front_pressure());
    assign_roles();
  }
  {
    ScopedPhase timer(phase_times_, "assembly");
    assemble_pressure_system(P, lists_, conductance_, roles_, rho_g, matrix_, rhs_);
  }
  ScopedPhase timer(phase_times_, "pressure_solve");

  // Warm start from the last pressures (particles keep theirs; columns keep theirs).
  solution_.resize(static_cast<Eigen::Index>(roles_.unknowns));
  for (std::size_t i = 0; i < P.size(); ++i)
    if (roles_.unknown[i] >= 0 && P.kind[i] != ParticleKind::inlet) solution_[roles_.unknown[i]] = P.p[i];
  std::vector<GateColumn>& columns = gates_.columns();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == ParticleKind::inlet && roles_.unknown[i] >= 0)
      solution_[roles_.unknown[i]] = columns[static_cast<std::size_t>(P.tag[i])].pressure;
  for (std::size_t b = 0; b < body_unknown_.size(); ++b)
    if (body_unknown_[b] >= 0) solution_[body_unknown_[b]] = trapped_air_.bodies()[b].pressure;

  if (with_density_correction) {
    compute_density_excess();
    // A geometric correction of per-mille errors: a loose tolerance, and the pressure solve's
    // preconditioner (same matrix).
    density_potential_.setZero(static_cast<Eigen::Index>(roles_.unknowns));
    const auto [pressure, density] = linear_->solve_two(matrix_, rhs_, solution_, density_excess_, density_potential_, kDensityTolerance);
    last_solve_ = pressure;
    density_iterations_ += density.iterations;
  } else {
    last_solve_ = linear_->solve(matrix_, rhs_, solution_);
  }
  ++solves_;
  iterations_ += last_solve_.iterations;
  if (!last_solve_.converged) failure_ = unconverged_solve_message(last_solve_, time_);
  take_pressure_solution(P, roles_, solution_, lists_, conductance_, rho_g, gates_);
}

}  // namespace lcmsph
