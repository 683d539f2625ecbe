// The fixed-particle Darcy solver's pressure solve (darcy_cv_solver.hpp): who is an unknown this step,
// what the others hold, the solve from the last step's pressures, and the gates' fluxes from it.
#include <cmath>

#include "solvers/darcy_cv_solver.hpp"
#include "solvers/darcy_solution.hpp"

namespace lcmsph {

// The reach, in spacings, of the pairs the AMG preconditioner is built from. At 1.5 (the offsets (1,0)
// and (1,1) only) a new hierarchy needed 10 iterations instead of 3; at 2.1 it needs 3.4, for 13 entries
// a row instead of 21.
constexpr double kPreconditionerReach = 2.1;

// Unknowns in storage order (the lattice's rows): the filled nodes and the walls next to them or to a
// gate buffer; then one per column of a gate that is not pressure-driven (its flux the source); then
// one per body of trapped air that the resin touches. Known: the nodes not yet full at the front's
// pressure p_c (of their region) plus their dry spot's air, the ambient nodes behind the vents (0 on
// the vent line), the pressure gates' buffers.
void DarcyCvSolver::assign_roles() {
  const Particles& P = particles_;
  const std::size_t n = P.size();
  roles_.unknown.assign(n, kKnown);
  roles_.offset.assign(n, 0.0);
  auto touches_wet = [&](std::size_t i) {
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      if (conductance_[k] != 0.0 && (filled_[j] || P.kind[j] == ParticleKind::inlet)) return true;
    }
    return false;
  };
  std::size_t u = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (filled_[i] || (P.kind[i] == ParticleKind::wall && touches_wet(i))) roles_.unknown[i] = static_cast<int>(u++);
  roles_.source.assign(u, 0.0);
  std::vector<GateColumn>& columns = gates_.columns();
  std::vector<int> column_unknown(columns.size(), kKnown);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (gates_.pressure_driven(k)) continue;
    column_unknown[k] = static_cast<int>(u++);
    roles_.source.push_back(columns[k].flux);
  }
  roles_.unknowns = u;
  const ModelParameters& model = derived_.model;
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] == ParticleKind::inlet) {
      // The preform continued behind the gate line with the gate's normal gradient (darcy_gates.hpp).
      const auto k = static_cast<std::size_t>(P.tag[i]);
      const GateColumn& col = columns[k];
      roles_.unknown[i] = column_unknown[k];
      const double slope = gates_.normal_gradient(k) - dot(model.rest_density * model.gravity, col.normal);
      const double depth = gates_.continuation_depth(k, {P.x[i], P.y[i]});
      roles_.offset[i] = (column_unknown[k] != kKnown ? 0.0 : col.pressure) + depth * slope;
    } else if (P.tag[i] == kCavityNodeTag && !filled_[i]) {
      const double front = region_front_pressure_.empty() ? model.capillary_pressure
                                                          : region_front_pressure_[preform_fields_.region[i]];
      const int body = trapped_air_.live_bodies() > 0 ? body_near(i) : -1;
      roles_.offset[i] = front + (body >= 0 ? trapped_air_.bodies()[static_cast<std::size_t>(body)].pressure : 0.0);
      // A node of the front holds the isobar p_c inside its cell, (f - 1/2) dx ahead of its centre
      // along the flow: its pressure continues the field from there (the last step's gradient). At p_c
      // itself the gate pressure of a 1D strip rose in steps, a node at a time, dx / 2 low on average.
      if (fill_[i] > 0.0) roles_.offset[i] += (fill_[i] - 0.5) * model.spacing * pressure_gradient_[i];
    }
  }
  // Behind a vent the resin has reached, the field continues through the line, where p = 0: the mirror
  // node's last pressure, its sign turned, scaled by the depths (p = 0 on the ambient nodes themselves
  // would put the isobar about a spacing behind the line and hold back the outflow).
  for (const VentMirror& v : vent_mirrors_)
    if (filled_[v.mirror]) roles_.offset[v.ambient] = -v.ratio * P.p[v.mirror];
  tie_dry_nodes_to_trapped_air();
}

// A body of trapped air that the resin touches is one unknown, its pressure, tied to its dry nodes, with
// the storage of the isothermal gas, backward Euler (as in the Darcy projection: C = V / (p_abs dt) on
// its diagonal, the last step's dt).
void DarcyCvSolver::tie_dry_nodes_to_trapped_air() {
  roles_.storage.clear();
  first_body_unknown_ = roles_.unknowns;
  body_unknown_.assign(trapped_air_.bodies().size(), -1);
  if (trapped_air_.live_bodies() == 0 || dt_ <= 0.0) return;
  const Particles& P = particles_;
  const std::vector<TrappedAir::Body>& bodies = trapped_air_.bodies();
  std::vector<int> body_of(P.size(), -1);
  std::vector<char> connected(bodies.size(), 0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.tag[i] != kCavityNodeTag || filled_[i]) continue;
    const int b = body_near(i);
    if (b < 0) continue;
    body_of[i] = b;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1] && !connected[static_cast<std::size_t>(b)]; ++k)
      connected[static_cast<std::size_t>(b)] = conductance_[k] != 0.0 && roles_.unknown[lists_.indices[k]] >= 0;
  }
  const double ambient = trapped_air_.ambient_pressure();
  first_body_unknown_ = roles_.unknowns;
  roles_.storage.assign(roles_.unknowns, 0.0);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (!bodies[b].alive() || !connected[b]) continue;
    const double storage = bodies[b].volume / ((bodies[b].pressure + ambient) * dt_);
    body_unknown_[b] = static_cast<int>(roles_.unknowns++);
    roles_.storage.push_back(storage);
    roles_.source.push_back(storage * bodies[b].pressure);
  }
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (body_of[i] < 0) continue;
    const auto b = static_cast<std::size_t>(body_of[i]);
    if (body_unknown_[b] < 0) continue;
    roles_.unknown[i] = body_unknown_[b];
    roles_.offset[i] -= bodies[b].pressure;
  }
  // The walls that see none of the resin but the body's dry nodes are the preform mirrored round the
  // air: tied to the body too. Held at 0, they drained its pressure through every pair along its
  // outline (a closed plate driven at 1 bar filled until its air was at 1.4 bar, the solved pressure
  // of the air 30 % below its gas law's).
  const ModelParameters& model = derived_.model;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::wall || roles_.unknown[i] != kKnown) continue;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const int b = body_of[lists_.indices[k]];
      if (conductance_[k] == 0.0 || b < 0 || body_unknown_[static_cast<std::size_t>(b)] < 0) continue;
      roles_.unknown[i] = body_unknown_[static_cast<std::size_t>(b)];
      roles_.offset[i] = region_front_pressure_.empty() ? model.capillary_pressure
                                                        : region_front_pressure_[preform_fields_.region[i]];
      break;
    }
  }
}

// The live body of trapped air at a node not yet full, or at one of its eight nearest: a node of the
// front more than half full is resin on the air lattice, outside the body it borders, and would take
// resin at ambient pressure (a closed plate at 1 bar overfilled to 1.46 bar of air).
int DarcyCvSolver::body_near(std::size_t i) const {
  const Particles& P = particles_;
  const double dx = derived_.model.spacing;
  for (int dj = 0; dj <= 2; ++dj)
    for (int di = 0; di <= 2; ++di) {
      const int oi = di == 2 ? -1 : di, oj = dj == 2 ? -1 : dj;  // the node itself first
      const int b = trapped_air_.body_at({P.x[i] + oi * dx, P.y[i] + oj * dx});
      if (b >= 0 && trapped_air_.bodies()[static_cast<std::size_t>(b)].alive()) return b;
    }
  return -1;
}

void DarcyCvSolver::solve_pressure() {
  Particles& P = particles_;
  const ModelParameters& model = derived_.model;
  const Vec2 rho_g = model.rest_density * model.gravity;
  {
    ScopedPhase timer(phase_times_, "assembly");
    // No matrix (see pair_pressure_system.hpp). The AMG preconditioner is built from the pairs closer
    // than 2.1 dx: the lattice's offsets (1,0), (1,1) and (2,0), 12 of the kernel's 20 (see
    // docs/darcy-cv-solver.md for the measurements).
    system_.prepare(P, lists_, conductance_, roles_, rho_g, rhs_, kPreconditionerReach * derived_.model.spacing);
  }
  ScopedPhase timer(phase_times_, "pressure_solve");
  std::vector<GateColumn>& columns = gates_.columns();
  // The last step's pressures: the operator is the same, the domain a few nodes larger.
  solution_.resize(static_cast<Eigen::Index>(roles_.unknowns));
  for (std::size_t i = 0; i < P.size(); ++i) {
    const int u = roles_.unknown[i];
    if (u < 0) continue;
    if (P.kind[i] == ParticleKind::inlet) solution_[u] = columns[static_cast<std::size_t>(P.tag[i])].pressure;
    else if (P.tag[i] == kCavityNodeTag && !filled_[i]) solution_[u] = P.p[i] - roles_.offset[i];  // a body's
    else solution_[u] = P.p[i];
  }
  // Each unknown's id for the linear solver's kept preconditioner: its particle's index, or for the
  // columns and the bodies of air (whose particles change) their own number after the particles'.
  const std::size_t n = P.size();
  unknown_id_.assign(roles_.unknowns, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const int u = roles_.unknown[i];
    if (u < 0 || unknown_id_[static_cast<std::size_t>(u)] >= 0) continue;
    unknown_id_[static_cast<std::size_t>(u)] = static_cast<int>(P.kind[i] == ParticleKind::inlet ? n + static_cast<std::size_t>(P.tag[i]) : i);
  }
  for (std::size_t b = 0; b < body_unknown_.size(); ++b)
    if (body_unknown_[b] >= 0) unknown_id_[static_cast<std::size_t>(body_unknown_[b])] = static_cast<int>(n + columns.size() + b);
  last_solve_ = linear_->solve_continued(system_, rhs_, solution_, unknown_id_,
                                         static_cast<int>(n + columns.size() + body_unknown_.size()));
  ++solves_;
  iterations_ += last_solve_.iterations;
  if (!last_solve_.converged) failure_ = unconverged_solve_message(last_solve_, time_);
  take_pressure_solution(P, roles_, solution_, lists_, conductance_, rho_g, gates_);
}

}  // namespace lcmsph
