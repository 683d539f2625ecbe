#include "solvers/darcy_solver.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <fmt/format.h>

#include "boundary/darcy_ghosts.hpp"
#include "solvers/darcy_preform_setup.hpp"
#include "solvers/darcy_solution.hpp"
#include "geometry/seeding.hpp"
#include "physics/capillary_csf.hpp"
#include "physics/darcy_velocity.hpp"
#include "physics/darcy_shifting.hpp"

namespace lcmsph {

namespace {

constexpr int kLeakCheckEvery = 20;    // steps between searches for resin that went through a wall
constexpr int kFirstSolveIterations = 4;  // the ghosts' gradients start from rest: iterate them in

}  // namespace

DarcySolver::DarcySolver(const Case& c)
    : SolverCore(c),
      region_directional_(calibrated_directions(preform_, kernel_, derived_.model.spacing)),
      gates_(mold_.gates(), c.gates, make_lattice(mold_, derived_.model.spacing), derived_.inlet_layers,
             gate_preforms(mold_, preform_, derived_.model.spacing), derived_.model.capillary_pressure) {
  const ModelParameters& model = derived_.model;
  const double dx = model.spacing;
  capillary_pressure_ = model.capillary_pressure;
  courant_ = c.darcy.courant;
  gate_ends_inside_edges_ = gate_ends_inside_edges();
  scheduled_gates_ = !gates_are_constant(c.gates);
  shifting_ = c.darcy.shifting;
  max_time_step_ = c.darcy.max_time_step;
  end_time_ = c.simulation.end_time;
  kappa_ = laplacian_normalisation(kernel_, dx);
  wall_pull_ = 1.02 * first_row_wall_pull(kernel_, dx, derived_.wall_layers);
  lattice_density_ = lattice_kernel_sum(kernel_, dx);

  const Lattice lattice = make_lattice(mold_, dx);
  for (const Vec2& w : seed_wall_particles(mold_, lattice, derived_.wall_layers))
    particles_.push_back(w.x, w.y, 0.0, 0.0, model.rest_density, model.rest_density * dx * dx, ParticleKind::wall, kWallTag);
  preform_.set_walls(particles_, mold_);
  set_gates(initial_gate_states(c.gates));  // a gate that opens later starts closed
  gates_.seed(particles_, model.rest_density);
  air_ = make_air_lattice(mold_, lattice, static_cast<int>(std::ceil(kernel_.support() / dx)) + 1);
  trapped_air_ = make_trapped_air(c.air, air_, preform_, kernel_.support());
  const std::size_t expected = seed_cavity_nodes(mold_, lattice).size() + particles_.size();
  linear_ = make_linear_solver(c.darcy.linear_solver, c.darcy.tolerance, expected);
  totals_.initial_mass = resin_diagnostics(particles_, dx, model.rest_density, derived_.cavity_area).resin_mass;
  handle_inflow_outflow();  // pressure gates start with a row of resin inside
}

// Particles stored row by row of the lattice (walls, buffers, resin and ghosts mixed), re-sorted every
// step as they move and enter: the unknowns, numbered in storage order, then give a banded matrix,
// which the incomplete Cholesky factor approximates far better (41 -> 35 mean CG iterations in case 1
// against walls-first, new-resin-last numbering); every pair loop reads its neighbours nearly in
// order, and the neighbour lists, sorted by index, come out sorted by unknown for the CSR assembly.
void DarcySolver::sort_by_lattice_row() {
  Particles& P = particles_;
  const std::size_t n = P.size();
  const double inv_dx = 1.0 / derived_.model.spacing;
  std::vector<std::int64_t>& key = order_key_;
  key.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    key[i] = static_cast<std::int64_t>(std::floor(P.y[i] * inv_dx)) * (std::int64_t{1} << 32) +
             static_cast<std::int64_t>(std::floor(P.x[i] * inv_dx));
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[i] = static_cast<std::uint32_t>(i);
  std::sort(order_.begin(), order_.end(), [&key](std::uint32_t a, std::uint32_t b) { return key[a] < key[b] || (key[a] == key[b] && a < b); });
  P.permute(order_);
}

// The largest speed of a resin particle at the front (one with an air ghost in its support).
void DarcySolver::mark_front() {
  const Particles& P = particles_;
  const std::size_t n = P.size();
  at_front_.assign(n, 0);
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    bool at_front = false;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1] && !at_front; ++k) {
      const std::uint32_t j = lists_.indices[k];
      at_front = P.kind[j] == ParticleKind::air && P.tag[j] != kFillerTag;
    }
    at_front_[i] = at_front;
  }
}

double DarcySolver::front_speed() const {
  const Particles& P = particles_;
  double speed2 = 0.0;
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static, 256) reduction(max : speed2)
  for (std::size_t i = 0; i < n; ++i)
    if (at_front_[i]) speed2 = std::max(speed2, P.vx[i] * P.vx[i] + P.vy[i] * P.vy[i]);
  return std::sqrt(speed2);
}

// The ends of the gates that end inside an edge, each with the disc around it that the interior's speed
// limit leaves out. Where such a gate meets the wall that continues its line the flux jumps, the flow
// turns round the end and its speed is singular, growing as log(1/r): in case 1 (U = 50 mm/s) the
// largest resin speed is 81 -> 98 -> 105 mm/s at 1, 0.5, 0.25 mm. Held to 2 C h it made the steps to
// 99 % grow 2.36x per halving of dx (416, 981, 2,272). A disc of one support left out shrinks with dx,
// and the speed on its rim still grows as log(1/dx) (steps 311, 686, 1,532: 2.2x per halving). The disc
// is therefore a size of the flow, an eighth of the gate's width, or a support where that is larger:
// 311, 609, 1,233 steps (1.96x, 2.02x), the fill times at 90 and 95 % within 0.5 % of before. A gate
// that ends at a corner (a strip's) has no such end.
std::vector<DarcySolver::GateEnd> DarcySolver::gate_ends_inside_edges() const {
  const double tolerance2 = 1e-6 * derived_.model.spacing * derived_.model.spacing;
  auto at_a_vertex = [&](Vec2 e) {
    auto in = [&](const Polygon& polygon) {
      return std::any_of(polygon.points.begin(), polygon.points.end(), [&](Vec2 v) { return dot(v - e, v - e) < tolerance2; });
    };
    return in(mold_.outline()) || std::any_of(mold_.polygon_holes().begin(), mold_.polygon_holes().end(), in);
  };
  std::vector<GateEnd> ends;
  for (const Opening& g : mold_.gates()) {
    if (g.is_circle()) continue;
    const double reach = std::max(kernel_.support(), 0.125 * g.width);
    for (Vec2 e : {g.from, g.to})
      if (!at_a_vertex(e)) ends.push_back({e, reach * reach});
  }
  return ends;
}

// The largest resin speed outside the discs round the gates' ends (gate_ends_inside_edges).
double DarcySolver::speed_away_from_gate_ends() const {
  const Particles& P = particles_;
  const std::vector<GateEnd>& ends = gate_ends_inside_edges_;
  double speed2 = 0.0;
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static, 256) reduction(max : speed2)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const Vec2 x{P.x[i], P.y[i]};
    if (std::any_of(ends.begin(), ends.end(), [&](const GateEnd& e) { return dot(x - e.at, x - e.at) < e.reach2; })) continue;
    speed2 = std::max(speed2, P.vx[i] * P.vx[i] + P.vy[i] * P.vy[i]);
  }
  return std::sqrt(speed2);
}

// dt = C h / max(|v|front, |v|interior / 2): the front moves at most C h per step, where the free surface
// is found again; the interior, which runs faster where the flow converges on a gate, at most 2 C h
// (but beside a gate's ends, above). In 1D the front is the fastest and this is C h / |v|max; in case 1
// it halves the steps (at 1 mm the gate pressure stays within 0.7 % of the finite-volume oracle); C = 0.5
// everywhere instead let the 1D front run 2-3 % ahead.
double DarcySolver::next_time_step(double interior_speed, double max_front_speed) const {
  const double speed = std::max(max_front_speed, 0.5 * std::max(interior_speed, gates_.max_velocity()));
  const DarcyStepLimits limits{courant_ * kernel_.h(), scheduled_gates_ ? 0.5 * derived_.max_gate_velocity : 0.0,
                               max_time_step_, time_, end_time_};
  return darcy_step_length(speed, max_front_speed, trapped_air_, limits);
}

void DarcySolver::step() {
  Particles& P = particles_;
  if (std::none_of(P.kind.begin(), P.kind.end(), [](ParticleKind k) { return k == ParticleKind::resin; })) {
    dt_ = next_time_step(0.0, 0.0);  // only constant-velocity buffers before their first row enters
    gates_.advance(P, dt_);
    time_ += dt_;
    ++steps_;
    handle_inflow_outflow();
    return;
  }
  place_surface_ghosts();
  find_pairs();
  solve_velocities();
  {
    ScopedPhase timer(phase_times_, "move");
    mark_front();
    dt_ = next_time_step(speed_away_from_gate_ends(), front_speed());
    const ModelParameters& model = derived_.model;
    if (shifting_ > 0.0)
      shift_darcy_particles(P, lists_, pair_kernels_, shifting_, kernel_.h(), dt_,
                            model.rest_density * model.spacing * model.spacing, 0.1 * model.spacing, shift_anisotropy_,
                            wall_pull_, gradient_x_, gradient_y_);
    move_particles(dt_);
  }
  correct_density();  // on the kernels of the start of the step (the move is a Courant fraction of h)
  ScopedPhase timer(phase_times_, "inflow_outflow");
  keep_resin_in_front_of_gates();
  remove_surface_ghosts(P);
  time_ += dt_;
  ++steps_;
  handle_inflow_outflow();
}

// The free surface and the vents as ghosts, from the air lattice of the resin as it is now, and the
// bodies of trapped air found on it.
void DarcySolver::place_surface_ghosts() {
  ScopedPhase timer(phase_times_, "ghosts");
  if (!preform_.uniform()) refresh_preform();  // the resin's volumes, which the air lattice deposits
  air_.update(particles_, true);  // the cavity at a gate is the buffer's, never air
  trapped_air_.update(air_, time_);
  append_surface_ghosts(particles_, air_, mold_, kernel_.support(), derived_.model.rest_density, stamp_);
  sort_by_lattice_row();  // ghosts too: the fillers are unknowns (all ghosts go again at the step's end)
}

// The neighbour lists, the pair kernels and the pairs' conductances of the pressure equation.
void DarcySolver::find_pairs() {
  Particles& P = particles_;
  const std::size_t n = P.size();
  {
    ScopedPhase timer(phase_times_, "neighbours");
    NeighbourSearchOptions options;
    options.radius = kernel_.support();
    options.cell_size = derived_.model.spacing;  // the cells of sort_by_lattice_row: the lists come out sorted
    options.group.resize(n);
    options.wants_list.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      options.group[i] = P.kind[i] == ParticleKind::wall ? 1 : 0;  // no wall-wall pairs
      // Fillers are unknowns, and so are the ghosts of trapped air (tied to their body's pressure).
      options.wants_list[i] = P.kind[i] == ParticleKind::air && P.tag[i] != kFillerTag && !is_trapped_ghost(i) ? 0 : 1;
    }
    lists_ = find_neighbours(P.x, P.y, options);
#pragma omp parallel
    compute_pair_kernels(P, lists_, kernel_, pair_kernels_);  // its loop is orphaned: it needs a team
  }
  ScopedPhase timer(phase_times_, "conductances");
  refresh_preform();
  laplacian_volumes(P, lists_, pair_kernels_, kernel_.value(0.0), lattice_density_, volume_);
  if (porosity_varies_) spacing_moments(P, lists_, pair_kernels_, volume_, kappa_, spacing_moment_);
  pair_conductances(P, lists_, pair_kernels_, preform_fields_.mobility, directional_, spacing_moment_, volume_, kappa_,
                    conductance_);
  gates_.cut_pairs_outside_gates(P, lists_, conductance_);
  cut_pairs_between_ghosts();
}

// The pressure and the velocities from its gradient (the first step iterates the ghosts' gradients in
// from rest).
void DarcySolver::solve_velocities() {
  const ModelParameters& model = derived_.model;
  const Vec2 rho_g = model.rest_density * model.gravity;
  const int iterations = first_solve_ ? kFirstSolveIterations : 1;
  for (int it = 0; it < iterations; ++it) {
    solve_pressure(it == iterations - 1);
    ScopedPhase timer(phase_times_, "velocity");
    darcy_velocities(particles_, lists_, pair_kernels_, preform_fields_.mobility_tensor, preform_fields_.porosity,
                     rho_g, gradient_x_, gradient_y_);
  }
  first_solve_ = false;
}

void DarcySolver::move_particles(double dt) {
  Particles& P = particles_;
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    P.x[i] += P.vx[i] * dt;
    P.y[i] += P.vy[i] * dt;
  }
  gates_.advance(P, dt);
}

void DarcySolver::handle_inflow_outflow() {
  Particles& P = particles_;
  const DarcyConversion converted = gates_.convert_and_refill(P, derived_.model.rest_density);
  totals_.inject(converted.volume, converted.mass);
  remove_vented_resin(P, mold_.vents(), derived_.model.spacing, totals_.outflow, vent_records_);
  record_vent_arrivals(vent_records_, time_);
  if (steps_ % kLeakCheckEvery == 0) remove_leaked_resin(P, mold_, 0.25 * derived_.model.spacing, totals_.outflow);
}

// A closed vent becomes wall particles (stored anywhere: the step sorts every particle by lattice row).
void DarcySolver::vent_closed(std::size_t vent, const Mold& open) {
  const ModelParameters& model = derived_.model;
  const double dx = model.spacing;
  const Lattice lattice = make_lattice(mold_, dx);
  for (const Vec2& w : seed_closed_vent_walls(open, mold_, vent, lattice, derived_.wall_layers))
    particles_.push_back(w.x, w.y, 0.0, 0.0, model.rest_density, model.rest_density * dx * dx, ParticleKind::wall, kWallTag);
  vents_restored();
}

void DarcySolver::vents_restored() {
  const double dx = derived_.model.spacing;
  preform_.set_walls(particles_, mold_);
  air_ = make_air_lattice(mold_, make_lattice(mold_, dx), static_cast<int>(std::ceil(kernel_.support() / dx)) + 1);
}

std::string DarcySolver::check_health(double) const {
  if (!failure_.empty()) return failure_;
  const Particles& P = particles_;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    if (!std::isfinite(P.x[i]) || !std::isfinite(P.y[i]) || !std::isfinite(P.vx[i]) || !std::isfinite(P.vy[i]) ||
        !std::isfinite(P.p[i]))
      return fmt::format("non-finite state of a resin particle at t = {:.6g} s", time_);
  }
  return {};
}

FlowDiagnostics DarcySolver::diagnostics() const {
  FlowDiagnostics d = resin_and_totals();
  d.max_density_variation = 0.0;  // incompressible (with zones, rho is the region's rest density rho0 eps / eps_bulk)
  d.gate_pressures = gates_.gate_pressures();
  d.gate_flow_rates = gates_.gate_flow_rates();
  return d;
}

nlohmann::json DarcySolver::summary_json() const {
  return {{"solver", solver_name(SolverKind::darcy)},
          {"linear_solver", linear_->name()},
          {"pressure_solves", solves_},
          {"mean_linear_iterations", solves_ > 0 ? static_cast<double>(iterations_) / solves_ : 0.0},
          {"mean_density_correction_iterations", steps_ > 0 ? static_cast<double>(density_iterations_) / steps_ : 0.0},
          {"courant", courant_},
          {"phase_wall_s", phase_times_.to_json()}};
}

}  // namespace lcmsph
