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

constexpr double kTrappedAirStep = 0.01;  // of a trapped body's depth (area / front length), per step
constexpr double kFull = 1.0 - 1e-9;      // a node this full joins the pressure domain
constexpr int kSpillPasses = 8;

std::int64_t lattice_key(double x, double y, double inv_dx) {
  return static_cast<std::int64_t>(std::floor(y * inv_dx)) * (std::int64_t{1} << 32) +
         static_cast<std::int64_t>(std::floor(x * inv_dx));
}

bool is_ambient(const Particles& P, std::size_t i) { return P.kind[i] == ParticleKind::air && P.tag[i] >= 0; }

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
    options.wants_list[i] = is_ambient(P, i) ? 0 : 1;
  }
  lists_ = find_neighbours(P.x, P.y, options);
  PairKernels kernels;
#pragma omp parallel
  compute_pair_kernels(P, lists_, kernel_, kernels);
  std::vector<double> volume;
  laplacian_volumes(P, lists_, kernels, kernel_.value(0.0), lattice_kernel_sum(kernel_, dx), volume);
  std::vector<Tensor2> directional;
  if (!region_directional_.empty()) {
    directional.resize(n);
    for (std::size_t i = 0; i < n; ++i) directional[i] = region_directional_[preform_fields_.region[i]];
  }
  pair_conductances(P, lists_, kernels, preform_fields_.mobility, directional, {}, volume,
                    laplacian_normalisation(kernel_, dx), conductance_);
  gates_.cut_pairs_outside_gates(P, lists_, conductance_);
  filled_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) filled_[i] = P.tag[i] == kCavityNodeTag && fill_[i] >= kFull;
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
  vent_mirror_.assign(n, -1);
  vent_mirror_ratio_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_ambient(P, i)) continue;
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
    vent_mirror_[i] = found->second;
    vent_mirror_ratio_[i] = depth / mirror_depth;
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


// dt = C h / |v|front, the front's speed being a node's fill rate times dx: the fastest node of the
// front fills at most C h / dx of itself per step.
double DarcyCvSolver::time_step(double fastest_fill_rate) const {
  const double dx = derived_.model.spacing;
  double speed = fastest_fill_rate * dx;
  if (scheduled_gates_) speed = std::max(speed, 0.5 * derived_.max_gate_velocity);
  double dt = speed > 0.0 ? courant_ * kernel_.h() / speed : (max_time_step_ ? *max_time_step_ : 1e-3);
  if (speed > 0.0 && trapped_air_.live_bodies() > 0)
    dt = std::min(dt, kTrappedAirStep * trapped_air_.smallest_depth() / speed);
  if (max_time_step_) dt = std::min(dt, *max_time_step_);
  const double left = end_time_ - time_;
  if (left > 0.0 && dt > left) dt = left;
  return dt;
}

// The flux out of the pressure domain: into the nodes of the front (not yet full, with a filled node
// or a gate buffer among their eight nearest), and into the ambient nodes behind
// the vents (vented). The Laplacian's support reaches three spacings: what a wet particle sends to dry
// nodes beyond the front goes to its front nodes instead, in proportion to what they take, so that the
// resin does not run a trickle ahead of its front (a 1D strip's front extent ran 2.8 dx ahead, and the
// mass held there put the front's isobar dx / 2 behind the resin: its gate pressure 2.6 % low).
// One explicit step of the fill, with the step length from the fastest node.
void DarcyCvSolver::fill_front() {
  ScopedPhase timer(phase_times_, "fill");
  const Particles& P = particles_;
  const std::size_t n = P.size();
  const Vec2 rho_g = derived_.model.rest_density * derived_.model.gravity;
  const std::vector<double>& eps = preform_fields_.porosity;
  const double near2 = 2.25 * cell_area_;  // (1.5 dx)^2: the eight nearest nodes
  auto pair_flux = [&](std::size_t from, std::uint32_t k, std::uint32_t to) {
    return conductance_[k] * (P.p[from] - P.p[to] - (rho_g.x * (P.x[from] - P.x[to]) + rho_g.y * (P.y[from] - P.y[to])));
  };
  auto dry = [&](std::size_t j) { return P.tag[j] == kCavityNodeTag && !filled_[j]; };
  auto distance2 = [&](std::size_t i, std::size_t j) {
    const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i];
    return dx * dx + dy * dy;
  };
  at_front_.assign(n, 0);
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (!dry(i)) continue;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1] && !at_front_[i]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      at_front_[i] = conductance_[k] != 0.0 && (filled_[j] || P.kind[j] == ParticleKind::inlet) && distance2(i, j) <= near2;
    }
  }
  // Per wet particle, what it sends to the dry nodes, all told, goes to the front nodes of its support
  // in proportion to what each of them takes from it (or, taking nothing, to their conductances; a
  // wall with no front node in reach shares it among its dry nodes by conductance).
  front_scale_.assign(n, 0.0);
  front_share_.assign(n, ShareBy::front_flux);
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (!wet(i)) continue;
    double total = 0.0, by_flux = 0.0, by_front_conductance = 0.0, by_conductance = 0.0;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      if (conductance_[k] == 0.0 || !dry(j)) continue;
      const double q = pair_flux(i, k, j);
      total += q;
      by_conductance += conductance_[k];
      if (!at_front_[j]) continue;
      by_flux += std::max(q, 0.0);
      by_front_conductance += conductance_[k];
    }
    if (total == 0.0) continue;
    if (by_flux > 0.0) {
      front_scale_[i] = total / by_flux;
    } else if (by_front_conductance > 0.0) {
      front_share_[i] = ShareBy::front_conductance;
      front_scale_[i] = total / by_front_conductance;
    } else {
      front_share_[i] = ShareBy::conductance;
      front_scale_[i] = total / by_conductance;
    }
  }
  double fastest = 0.0;
#pragma omp parallel for schedule(static, 256) reduction(max : fastest)
  for (std::size_t i = 0; i < n; ++i) {
    inflow_[i] = 0.0;
    if (!dry(i)) continue;
    double q = 0.0;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      if (conductance_[k] == 0.0 || front_scale_[j] == 0.0) continue;
      switch (front_share_[j]) {
        case ShareBy::front_flux:
          if (at_front_[i]) q += front_scale_[j] * std::max(pair_flux(j, k, i), 0.0);
          break;
        case ShareBy::front_conductance:
          if (at_front_[i]) q += front_scale_[j] * conductance_[k];
          break;
        case ShareBy::conductance: q += front_scale_[j] * conductance_[k]; break;
      }
    }
    inflow_[i] = q / (eps[i] * cell_area_);  // of the node's area per second
    fastest = std::max(fastest, inflow_[i]);
  }
  dt_ = time_step(fastest);

  // Vented: what the wet particles send into the ambient nodes, in storage order (deterministic).
  for (std::size_t i = 0; i < n; ++i) {
    if (!wet(i) || P.kind[i] == ParticleKind::inlet) continue;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      if (conductance_[k] == 0.0 || !is_ambient(P, j)) continue;
      const double q = conductance_[k] * (P.p[i] - P.p[j] - (rho_g.x * (P.x[i] - P.x[j]) + rho_g.y * (P.y[i] - P.y[j])));
      const double area = q * dt_ / eps[i];
      totals_.outflow.vented_volume += area;
      totals_.outflow.vented_mass += area * derived_.model.rest_density * eps[i] / preform_.bulk_porosity();
      vent_records_[static_cast<std::size_t>(P.tag[j])].vented_volume += area;
    }
  }
  record_vent_arrivals(vent_records_, time_ + dt_);
  // Injected: the columns' fluxes (imposed, or solved for a pressure gate) over the gate's porosity.
  for (const GateColumn& col : gates_.columns()) {
    const DarcyGates::GatePreform& g = gate_preform_[col.gate];
    const double area = col.flux * dt_ / g.porosity;
    totals_.inject(area, area * derived_.model.rest_density * g.mass_scale);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (dry(i)) fill_[i] = std::max(0.0, fill_[i] + dt_ * inflow_[i]);
  spill_overfill();
  for (std::size_t i = 0; i < n; ++i)
    if (P.tag[i] == kCavityNodeTag && !filled_[i] && fill_[i] >= kFull) filled_[i] = 1;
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
    const Tensor2& k = preform_fields_.mobility_tensor[i];
    const double inv_eps = 1.0 / preform_fields_.porosity[i];
    P.vx[i] = -inv_eps * (k.xx * ex + k.xy * ey);
    P.vy[i] = -inv_eps * (k.xy * ex + k.yy * ey);
  }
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
  for (std::size_t i = 0; i < P.size(); ++i) drop[i] = is_ambient(P, i) && static_cast<std::size_t>(P.tag[i]) == vent;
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
  particles_.serialise(a);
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
