#include "solvers/darcy_cv_solver.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>

#include "boundary/gate_schedule.hpp"
#include "geometry/seeding.hpp"
#include "solvers/darcy_preform_setup.hpp"
#include "sph/pair_kernels.hpp"

namespace lcmsph {

namespace {


std::int64_t lattice_key(double x, double y, double inv_dx) {
  return static_cast<std::int64_t>(std::floor(y * inv_dx)) * (std::int64_t{1} << 32) +
         static_cast<std::int64_t>(std::floor(x * inv_dx));
}


}  // namespace

DarcyCvSolver::DarcyCvSolver(const Case& c)
    : SolverCore(c),
      gates_(mold_.gates(), c.gates, make_lattice(mold_, derived_.model.spacing), derived_.inlet_layers,
             gate_preforms(mold_, preform_, derived_.model.spacing), derived_.model.capillary_pressure),
      gate_preform_(gate_preforms(mold_, preform_, derived_.model.spacing)),
      region_directional_(calibrated_directions(preform_, kernel_, derived_.model.spacing)) {
  const ModelParameters& model = derived_.model;
  const double dx = model.spacing;
  const double rho0 = model.rest_density;
  cell_area_ = dx * dx;
  courant_ = c.darcy.courant;
  max_time_step_ = c.darcy.max_time_step;
  end_time_ = c.simulation.end_time;
  scheduled_gates_ = !gates_are_constant(c.gates);

  const Lattice lattice = make_lattice(mold_, dx);
  for (const Vec2& w : seed_wall_particles(mold_, lattice, derived_.wall_layers))
    particles_.push_back(w.x, w.y, 0.0, 0.0, rho0, rho0 * cell_area_, ParticleKind::wall, kWallTag);
  preform_.set_walls(particles_, mold_);
  set_gates(initial_gate_states(c.gates));
  gates_.seed(particles_, rho0);
  // The buffers stand still behind their gate lines: a pressure gate's first row, seeded inside, is
  // the cavity's own nodes here.
  std::vector<std::uint32_t> keep;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particles_.kind[i] != ParticleKind::inlet ||
        gates_.depth(static_cast<std::size_t>(particles_.tag[i]), {particles_.x[i], particles_.y[i]}) > 0.0)
      keep.push_back(static_cast<std::uint32_t>(i));
  if (keep.size() != particles_.size()) {
    std::vector<char> drop(particles_.size(), 1);
    for (std::uint32_t i : keep) drop[i] = 0;
    particles_.remove_if([&drop](std::size_t i) { return drop[i] != 0; });
  }
  for (const Vec2& p : seed_cavity_nodes(mold_, lattice))
    particles_.push_back(p.x, p.y, 0.0, 0.0, rho0, 0.0, ParticleKind::air, kCavityNodeTag);
  // The ambient nodes behind each vent, at p = 0, where they are not walls already.
  const int margin = static_cast<int>(std::ceil(kernel_.support() / dx)) + 1;
  air_ = make_air_lattice(mold_, lattice, margin);
  const double inv_dx = 1.0 / dx;
  std::unordered_set<std::int64_t> taken;
  for (std::size_t i = 0; i < particles_.size(); ++i) taken.insert(lattice_key(particles_.x[i], particles_.y[i], inv_dx));
  for (long j = 0; j < air_.ny(); ++j)
    for (long i = 0; i < air_.nx(); ++i) {
      const Vec2 p = air_.node(i, j);
      if (air_.is_cavity(i, j) || taken.count(lattice_key(p.x, p.y, inv_dx))) continue;
      const int vent = mold_.vent_region(p, margin * dx);
      if (vent >= 0) particles_.push_back(p.x, p.y, 0.0, 0.0, rho0, rho0 * cell_area_, ParticleKind::air, vent);
    }
  trapped_air_ = make_trapped_air(c.air, air_, preform_, kernel_.support());
  fill_.assign(particles_.size(), 0.0);
  sort_by_lattice_row();
  build_operator();
  linear_ = make_linear_solver(c.darcy.linear_solver, c.darcy.tolerance, particles_.size());
  show_fill();
}

// Row by row of the lattice, once: the unknowns, numbered in storage order, give a banded matrix (see
// DarcySolver::sort_by_lattice_row), and the neighbour lists come out sorted.
void DarcyCvSolver::sort_by_lattice_row() {
  Particles& P = particles_;
  const std::size_t n = P.size();
  const double inv_dx = 1.0 / derived_.model.spacing;
  std::vector<std::int64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) key[i] = lattice_key(P.x[i], P.y[i], inv_dx);
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  std::sort(order.begin(), order.end(), [&key](std::uint32_t a, std::uint32_t b) { return key[a] < key[b] || (key[a] == key[b] && a < b); });
  P.permute(order);
  const std::vector<double> old = fill_;
  for (std::size_t i = 0; i < n; ++i) fill_[i] = old[order[i]];
}

// The Laplacian of the full preform, every cavity node counted as resin at rest: the conductances of
// the pairs do not depend on the fill (a dry node is a known pressure, not a missing particle).
void DarcyCvSolver::build_operator() {
  Particles& P = particles_;
  const std::size_t n = P.size();
  const ModelParameters& model = derived_.model;
  const double dx = model.spacing;
  for (std::size_t i = 0; i < n; ++i)
    if (P.tag[i] == kCavityNodeTag) {
      P.kind[i] = ParticleKind::resin;
      P.m[i] = P.rho[i] * cell_area_;
    }
  preform_.set_walls(P, mold_);
  preform_.update(P, preform_fields_);
  if (!preform_.uniform()) {
    const double scale = model.rest_density / preform_.bulk_porosity();
    for (std::size_t i = 0; i < n; ++i)
      if (P.tag[i] == kCavityNodeTag) {
        P.rho[i] = scale * preform_fields_.porosity[i];
        P.m[i] = P.rho[i] * cell_area_;
      }
  }
  NeighbourSearchOptions options;
  options.radius = kernel_.support();
  options.cell_size = dx;
  options.group.resize(n);
  options.wants_list.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    options.group[i] = P.kind[i] == ParticleKind::wall ? 1 : 0;
    options.wants_list[i] = is_ambient_node(i) ? 0 : 1;
  }
  lists_ = find_neighbours(P.x, P.y, options);
  std::vector<double> volume;
  laplacian_volumes(P, lists_, kernel_, lattice_kernel_sum(kernel_, dx), volume);
  std::vector<Tensor2> directional;
  if (!region_directional_.empty()) {
    directional.resize(n);
    for (std::size_t i = 0; i < n; ++i) directional[i] = region_directional_[preform_fields_.region[i]];
  }
  pair_conductances(P, lists_, kernel_, preform_fields_.mobility, directional, {}, volume,
                    laplacian_normalisation(kernel_, dx), conductance_);
  // From here on only the regions and porosities are read (the velocities take K from the region): the
  // per-particle copies of the regions' tensors would be a twentieth of a large run's memory.
  for (auto* v : {&preform_fields_.mobility_tensor, &preform_fields_.resistance}) std::vector<Tensor2>().swap(*v);
  std::vector<double>().swap(preform_fields_.mobility);
  gates_.cut_pairs_outside_gates(P, lists_, conductance_);
  drop_pairs_without_conductance(lists_, conductance_);  // 8 of an interior node's 28 (the quartic's tail)
  filled_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) filled_[i] = P.tag[i] == kCavityNodeTag && fill_[i] >= kFullNode;
  inflow_.assign(n, 0.0);
  find_vent_mirrors();
  darcy_velocities_from_pressure();  // and the gradients that the front's pressures continue
}

// Each ambient node's mirror image across its vent line, on the lattice: the node whose pressure, with
// the sign turned, the ambient node continues (see assign_roles).
void DarcyCvSolver::find_vent_mirrors() {
  const Particles& P = particles_;
  const std::size_t n = P.size();
  const double inv_dx = 1.0 / derived_.model.spacing;
  std::unordered_map<std::int64_t, std::int32_t> cavity_node;
  for (std::size_t i = 0; i < n; ++i)
    if (P.tag[i] == kCavityNodeTag) cavity_node.emplace(lattice_key(P.x[i], P.y[i], inv_dx), static_cast<std::int32_t>(i));
  vent_mirrors_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_ambient_node(i)) continue;
    const Opening& vent = mold_.vents()[static_cast<std::size_t>(P.tag[i])];
    const Vec2 x{P.x[i], P.y[i]};
    const double depth = -dot(x - vent.from, vent.inward_normal);  // > 0 behind the line
    if (!(depth > 0.0)) continue;
    const Vec2 image = x + (2.0 * depth) * vent.inward_normal;
    const auto found = cavity_node.find(lattice_key(image.x, image.y, inv_dx));
    if (found == cavity_node.end()) continue;
    const auto r = static_cast<std::size_t>(found->second);
    const double mirror_depth = dot(Vec2{P.x[r], P.y[r]} - vent.from, vent.inward_normal);
    if (!(mirror_depth > 0.0)) continue;
    vent_mirrors_.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(r), depth / mirror_depth});
  }
}

// What the observers see: a cavity node is resin of area f dx^2 once it holds some, air before.
void DarcyCvSolver::show_fill(bool update_trapped_air) {
  Particles& P = particles_;
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (P.tag[i] != kCavityNodeTag) continue;
    P.kind[i] = fill_[i] > 0.0 ? ParticleKind::resin : ParticleKind::air;
    P.m[i] = P.rho[i] * fill_[i] * cell_area_;
  }
  if (!trapped_air_.enabled()) return;
  air_.update(P);
  if (update_trapped_air) trapped_air_.update(air_, time_);
}

bool DarcyCvSolver::wet(std::size_t i) const {
  const Particles& P = particles_;
  const int u = roles_.unknown[i];
  return filled_[i] || P.kind[i] == ParticleKind::inlet ||
         (P.kind[i] == ParticleKind::wall && u >= 0 && static_cast<std::size_t>(u) < first_body_unknown_);
}

void DarcyCvSolver::step() {
  {
    ScopedPhase timer(phase_times_, "roles");
    gates_.relax_pressure_gradients(region_front_pressure_.empty()
                                        ? derived_.model.capillary_pressure
                                        : *std::min_element(region_front_pressure_.begin(), region_front_pressure_.end()));
    assign_roles();
  }
  solve_pressure();
  fill_front();
  {
    ScopedPhase timer(phase_times_, "velocity");
    darcy_velocities_from_pressure();
  }
  time_ += dt_;
  ++steps_;
  ScopedPhase timer(phase_times_, "fill_state");
  show_fill();
}


void DarcyCvSolver::set_gates(const std::vector<GateState>& states) {
  for (std::size_t g = 0; g < states.size() && g < gates_.gate_count(); ++g) gates_.set_state(g, states[g]);
}

// A closed vent's ambient nodes go, and walls take its place; the operator is built again.
void DarcyCvSolver::vent_closed(std::size_t vent, const Mold& open) {
  Particles& P = particles_;
  const ModelParameters& model = derived_.model;
  const double dx = model.spacing;
  std::vector<char> drop(P.size(), 0);
  for (std::size_t i = 0; i < P.size(); ++i) drop[i] = is_ambient_node(i) && static_cast<std::size_t>(P.tag[i]) == vent;
  std::size_t out = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (!drop[i]) fill_[out++] = fill_[i];
  fill_.resize(out);
  P.remove_if([&drop](std::size_t i) { return drop[i] != 0; });
  for (const Vec2& w : seed_closed_vent_walls(open, mold_, vent, make_lattice(mold_, dx), derived_.wall_layers)) {
    P.push_back(w.x, w.y, 0.0, 0.0, model.rest_density, model.rest_density * cell_area_, ParticleKind::wall, kWallTag);
    fill_.push_back(0.0);
  }
  sort_by_lattice_row();
  vents_restored();
  build_operator();
  show_fill();
}

void DarcyCvSolver::vents_restored() {
  const double dx = derived_.model.spacing;
  air_ = make_air_lattice(mold_, make_lattice(mold_, dx), static_cast<int>(std::ceil(kernel_.support() / dx)) + 1);
}

std::string DarcyCvSolver::check_health(double) const {
  if (!failure_.empty()) return failure_;
  const Particles& P = particles_;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (!std::isfinite(P.p[i]) || !std::isfinite(fill_[i]))
      return fmt::format("non-finite pressure or fill at ({:.4g}, {:.4g}) m, t = {:.6g} s", P.x[i], P.y[i], time_);
  return {};
}

FlowDiagnostics DarcyCvSolver::diagnostics() const {
  FlowDiagnostics d = resin_and_totals();
  d.max_density_variation = 0.0;
  d.gate_pressures = gates_.gate_pressures();
  d.gate_flow_rates = gates_.gate_flow_rates();
  return d;
}

nlohmann::json DarcyCvSolver::summary_json() const {
  return {{"solver", solver_name(SolverKind::darcy_cv)},
          {"linear_solver", linear_->name()},
          {"pressure_solves", solves_},
          {"mean_linear_iterations", solves_ > 0 ? static_cast<double>(iterations_) / solves_ : 0.0},
          {"courant", courant_},
          {"phase_wall_s", phase_times_.to_json()}};
}

void DarcyCvSolver::serialise(StateArchive& a) {
  a.section("darcy_cv");
  // A fallback (the run's last sound state, kept at each health check) holds of the particles only their
  // pressures: where the nodes sit and what they are stay with the layout (the run loop keeps a new
  // fallback when a vent closes and re-lays them), and loading derives the rest (build_operator,
  // show_fill) as it does for a checkpoint. The whole particles were 61 of its 83 bytes a node.
  std::uint8_t whole_particles = a.loading() ? 0 : a.for_checkpoint();
  a.value(whole_particles);
  if (whole_particles != 0) particles_.serialise(a);
  else a.values(particles_.p, particles_.size(), "a fallback state of another particle layout");
  a.values(fill_, particles_.size(), "fill fractions of another particle count");
  gates_.serialise(a);
  a.value(totals_);
  serialise_vents(a);
  for (double* v : {&dt_, &time_}) a.value(*v);
  for (long long* v : {&steps_, &solves_, &iterations_}) a.value(*v);
  a.text(failure_);
  a.value(last_solve_.iterations);
  a.value(last_solve_.relative_residual);
  a.value(last_solve_.converged);
  phase_times_.serialise(a);
  trapped_air_.serialise(a);
  linear_->serialise(a);
  if (!a.loading()) return;
  last_solve_.method = linear_->name();
  build_operator();
  show_fill(false);  // the trapped air read is that of this fill already
}

}  // namespace lcmsph
