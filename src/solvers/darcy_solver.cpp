#include "solvers/darcy_solver.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <fmt/format.h>

#include "boundary/darcy_ghosts.hpp"
#include "solvers/darcy_preform_setup.hpp"
#include "geometry/seeding.hpp"
#include "physics/capillary_csf.hpp"
#include "physics/darcy_velocity.hpp"
#include "physics/darcy_shifting.hpp"

namespace lcmsph {

namespace {

constexpr int kLeakCheckEvery = 20;    // steps between searches for resin that went through a wall
constexpr double kGateSlopeRelaxation = 0.5;  // of a pressure gate's ghost gradient, per step
constexpr double kDensityTolerance = 1e-4;  // relative residual of the density correction's solve
constexpr int kFirstSolveIterations = 4;  // the ghosts' gradients start from rest: iterate them in
constexpr double kTrappedAirStep = 0.01;  // of a trapped body's depth (area / front length), per step

}  // namespace

DarcySolver::DarcySolver(const Case& c)
    : mold_(c.mold, c.gates, c.vents),
      derived_(derive_parameters(c, mold_)),
      kernel_(c.sph.kernel, derived_.model.smoothing_length, 2),
      preform_(c.preform, c.zones, c.resin.viscosity),
      region_directional_(calibrated_directions(preform_, kernel_, derived_.model.spacing)),
      gate_preform_(gate_preforms(mold_, preform_, derived_.model.spacing)),
      gates_(mold_.gates(), c.gates, make_lattice(mold_, derived_.model.spacing), derived_.inlet_layers,
             gate_preform_, derived_.model.capillary_pressure) {
  const ModelParameters& model = derived_.model;
  const double dx = model.spacing;
  capillary_pressure_ = model.capillary_pressure;
  for (std::size_t r = 0; r < preform_.regions().size(); ++r)
    region_capillary_.push_back(preform_capillary_pressure(c, preform_.map().properties(r)));
  if (std::all_of(region_capillary_.begin(), region_capillary_.end(), [&](double p) { return p == capillary_pressure_; }))
    region_capillary_.clear();
  courant_ = c.darcy.courant;
  scheduled_gates_ = !gates_are_constant(c.gates);
  for (const ZoneSpec& z : c.zones) porosity_varies_ = porosity_varies_ || z.preform.porosity != c.preform.porosity;
  shifting_ = c.darcy.shifting;
  max_time_step_ = c.darcy.max_time_step;
  end_time_ = c.simulation.end_time;
  kappa_ = laplacian_normalisation(kernel_, dx);
  wall_pull_ = 1.02 * first_row_wall_pull(kernel_, dx, derived_.wall_layers);
  lattice_density_ = lattice_kernel_sum(kernel_, dx);

  const Lattice lattice = make_lattice(mold_, dx);
  for (const Vec2& w : seed_wall_particles(mold_, lattice, derived_.wall_layers))
    particles_.push_back(w.x, w.y, 0.0, 0.0, model.rest_density, model.rest_density * dx * dx, ParticleKind::wall, -1);
  preform_.set_walls(particles_, mold_);
  set_gates(initial_gate_states(c.gates));  // a gate that opens later starts closed
  gates_.seed(particles_, model.rest_density);
  air_ = make_air_lattice(mold_, lattice, static_cast<int>(std::ceil(kernel_.support() / dx)) + 1);
  trapped_air_ = make_trapped_air(c.air, air_, preform_, kernel_.support());
  const std::size_t expected = seed_cavity_nodes(mold_, lattice).size() + particles_.size();
  linear_ = make_linear_solver(c.darcy.linear_solver, c.darcy.tolerance, expected);
  initial_resin_mass_ = resin_diagnostics(particles_, dx, model.rest_density, derived_.cavity_area).resin_mass;
  handle_inflow_outflow();  // pressure gates start with a row of resin inside
}

void DarcySolver::assign_roles() {
  const Particles& P = particles_;
  const std::size_t n = P.size();
  roles_.unknown.assign(n, -1);
  roles_.offset.assign(n, 0.0);
  std::size_t u = 0;
  // Unknowns in storage order, which sort_by_lattice_row made the lattice's row order.
  for (std::size_t i = 0; i < n; ++i) {
    const bool takes_part = P.kind[i] == ParticleKind::resin || (P.kind[i] == ParticleKind::wall && lists_.count(i) > 0) ||
                            (P.kind[i] == ParticleKind::air && P.tag[i] == kFillerTag);
    if (takes_part) roles_.unknown[i] = static_cast<int>(u++);
  }
  // One unknown per constant-velocity column: its pressure at the gate line. A column whose buffer sees
  // neither resin nor the front's ghosts (a gate opened later, before its first row is in) takes no
  // part: its flux would go into a cluster of buffer unknowns with no pressure given anywhere.
  const std::vector<GateColumn>& columns = gates_.columns();
  std::vector<char> column_connected(columns.size(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::inlet) continue;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const ParticleKind other = P.kind[lists_.indices[k]];
      if (conductance_[k] != 0.0 && (other == ParticleKind::resin || other == ParticleKind::air)) {
        column_connected[static_cast<std::size_t>(P.tag[i])] = 1;
        break;
      }
    }
  }
  std::vector<int> column_unknown(columns.size(), -1);
  roles_.source.assign(u, 0.0);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (gates_.pressure_driven(k) || !column_connected[k]) continue;
    column_unknown[k] = static_cast<int>(u++);
    roles_.source.push_back(columns[k].flux);  // eps U w_col
  }
  roles_.unknowns = u;

  const ModelParameters& model = derived_.model;
  const Vec2 rho_g = model.rest_density * model.gravity;
  // Pressure gates continue the resin's field behind the line with the gate's mean gradient of the last
  // solve: a column's own flux would feed back on itself (a column that took more would steepen its
  // ghosts and take more still), the gate's mean only through the front's distance, weakly.
  // The lag is a feedback (more flux, steeper ghosts, more flux), so the slope is relaxed by half each
  // step and never steeper than the drop to p_c over one spacing (the front is never nearer).
  const std::vector<double> gate_flux = gates_.gate_flow_rates();
  std::vector<double> gate_width(gates_.gate_count(), 0.0);
  for (const GateColumn& col : columns) gate_width[col.gate] += col.width;
  gate_slope_.resize(gates_.gate_count(), -1.0);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const std::size_t g = columns[k].gate;
    if (!gates_.pressure_driven(k)) continue;
    const double lowest_front = region_capillary_.empty()
                                    ? capillary_pressure_
                                    : *std::min_element(region_capillary_.begin(), region_capillary_.end());
    const double steepest = std::max(columns[k].pressure - lowest_front, 0.0) / model.spacing;
    const double measured = std::clamp(gate_flux[g] / gate_width[g] / gate_preform_[g].mobility, 0.0, steepest);
    if (gate_slope_[g] < 0.0) gate_slope_[g] = measured;
    else if (k == 0 || columns[k - 1].gate != g) gate_slope_[g] += kGateSlopeRelaxation * (measured - gate_slope_[g]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] == ParticleKind::air && P.tag[i] != kFillerTag) {
      roles_.offset[i] = P.p[i];
    } else if (P.kind[i] == ParticleKind::inlet) {
      const auto k = static_cast<std::size_t>(P.tag[i]);
      const GateColumn& col = columns[k];
      const double s = gates_.continuation_depth(k, {P.x[i], P.y[i]});
      // The normal gradient behind the gate: -dp/dn = q / (k w) - rho g.n (Darcy), the column's flux q
      // being imposed (velocity gates) or the last solve's (pressure gates).
      const double slope = (gates_.pressure_driven(k) ? gate_slope_[col.gate] : col.flux / col.width / gate_preform_[col.gate].mobility) -
                           dot(rho_g, col.normal);
      roles_.unknown[i] = column_unknown[k];
      if (!gates_.pressure_driven(k) && column_unknown[k] < 0) {  // not connected yet: the front's pressure
        roles_.offset[i] = capillary_pressure_;
        continue;
      }
      roles_.offset[i] = (column_unknown[k] >= 0 ? 0.0 : col.pressure) + s * slope;
    }
  }
  tie_ghosts_to_trapped_air(roles_.unknowns);  // one more unknown per body of trapped air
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

void DarcySolver::solve_pressure(bool with_density_correction) {
  Particles& P = particles_;
  const ModelParameters& model = derived_.model;
  const Vec2 rho_g = model.rest_density * model.gravity;
  {
    ScopedPhase timer(phase_times_, "ghost_pressures");
    SurfacePressure surface{capillary_pressure_, model.spacing, model.darcy_coefficient(), rho_g};
    if (!preform_.uniform() || preform_.anisotropic()) surface.resistance = &preform_fields_.resistance;
    if (trapped_air_.live_bodies() > 0) surface.trapped_air = &trapped_air_;
    if (!region_capillary_.empty()) {
      surface.region_capillary = &region_capillary_;
      surface.region = &preform_fields_.region;
    }
    set_surface_ghost_pressures(P, lists_, mold_, surface);
  }
  {
    ScopedPhase timer(phase_times_, "roles");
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
  if (!last_solve_.converged)
    failure_ = fmt::format("the pressure solve did not converge at t = {:.6g} s ({} iterations, relative residual "
                           "{:.3g}, {})", time_, last_solve_.iterations, last_solve_.relative_residual,
                           last_solve_.method);

  for (std::size_t i = 0; i < P.size(); ++i) {
    const int u = roles_.unknown[i];
    P.p[i] = (u >= 0 ? solution_[u] : 0.0) + roles_.offset[i];
    if (P.kind[i] == ParticleKind::inlet && u >= 0) columns[static_cast<std::size_t>(P.tag[i])].pressure = solution_[u];
  }
  const std::vector<double> flux = flux_from_kind(P, lists_, conductance_, rho_g, ParticleKind::inlet, columns.size());
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (gates_.pressure_driven(k)) columns[k].flux = flux[k];
  gates_.update_velocities();
}

// Density invariance, the second step of Hu & Adams (2007)'s projection: the divergence-free velocity
// keeps the particles' volumes only to the accuracy of the SPH divergence, and nothing in it undoes a
// bunching once it has happened (the new rows at a gate, while the resin is thin, leave slower than the
// buffer brings them, and a bunched region, conducting more, keeps the low gradient that bunched it).
// So after each pressure solve the resin is displaced by d = -k grad phi, with phi from the same
// operator, sum_j g_ij (phi_i - phi_j) = V_i (sigma_i / sigma_0 - 1): the displacement's divergence is
// the particle's excess kernel-sum density sigma_i = sum_j V_j W_ij (over resin, walls, ghosts, buffers)
// relative to the lattice's sigma_0, with phi = 0 at the front and vents and no displacement through
// walls or constant-velocity gates. It is a geometric correction: it does not enter the pressure, which
// stays that of the divergence-free flow (a density source in the pressure equation instead would turn
// a mean density error delta into a gate-pressure error of order delta L / (U dt)).
// The right-hand side of the density correction (see correct_density), from the kernels of the start
// of the step, so that its solve can run beside the pressure's.
void DarcySolver::compute_density_excess() {
  const Particles& P = particles_;
  const std::size_t n = P.size();
  Eigen::VectorXd& excess = density_excess_;
  excess = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(roles_.unknowns));
  const double self = kernel_.value(0.0);
  const double full_ghost_mass = derived_.model.rest_density * derived_.model.spacing * derived_.model.spacing;
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const double vi = P.m[i] / P.rho[i];
    double sigma = vi * self;
    bool at_surface = false;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      // Fillers stand in for missing resin in the pressure solve; here their gap is what is corrected.
      if (P.kind[j] == ParticleKind::air && P.tag[j] == kFillerTag) continue;
      sigma += P.m[j] / P.rho[j] * pair_kernels_.w[k];
      at_surface = at_surface || (P.kind[j] == ParticleKind::air && P.m[j] >= 0.99 * full_ghost_mass && pair_kernels_.w[k] != 0.0);
    }
    // Within a support of the front (an empty node) the ghosts' volumes are the air lattice's cloud-in-
    // cell deposits, which smear the edge over a spacing: sigma there reads low or high by a few per
    // cent depending on where the front is between two nodes, and correcting it would hold the front
    // back. Those rows move only with the interior's displacement. Partly empty nodes inside the resin
    // (where it has thinned) do not exempt a particle: that thinning is what the correction undoes.
    if (!at_surface) excess[roles_.unknown[i]] = vi * (sigma / lattice_density_ - 1.0);
  }
}

void DarcySolver::correct_density() {
  ScopedPhase timer(phase_times_, "density_correction");
  Particles& P = particles_;
  const std::size_t n = P.size();
  if (density_excess_.size() == 0 || density_excess_.norm() == 0.0) return;
  std::vector<double>& phi = scratch_field_;
  phi.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (roles_.unknown[i] >= 0) phi[i] = density_potential_[roles_.unknown[i]];
  corrected_gradients(P, lists_, pair_kernels_, phi, gradient_x_, gradient_y_);
  const double cap = 0.25 * derived_.model.spacing;
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const Tensor2& k = preform_fields_.mobility_tensor[i];
    double dx = -(k.xx * gradient_x_[i] + k.xy * gradient_y_[i]), dy = -(k.xy * gradient_x_[i] + k.yy * gradient_y_[i]);
    remove_push_into_gates({P.x[i], P.y[i]}, dx, dy);
    const double len = std::sqrt(dx * dx + dy * dy);
    if (len > cap) {
      dx *= cap / len;
      dy *= cap / len;
    }
    P.x[i] += dx;
    P.y[i] += dy;
  }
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

// dt = C h / max(|v|front, |v|max / 2): the front moves at most C h per step, where the free surface
// is found again; the interior, which runs faster where the flow converges on a gate, at most 2 C h.
// In 1D the front is the fastest and this is C h / |v|max; in case 1 it halves the steps (at 1 mm the
// gate pressure stays within 0.7 % of the finite-volume oracle); C = 0.5 everywhere instead let the
// 1D front run 2-3 % ahead.
double DarcySolver::next_time_step(double max_speed, double max_front_speed) const {
  double speed = std::max(max_front_speed, 0.5 * std::max(max_speed, gates_.max_velocity()));
  // Gates that open, close or ramp later: the step must not outrun the schedule (a gate ramping up
  // from rest would otherwise be stepped over in one step to the end time).
  if (scheduled_gates_) speed = std::max(speed, 0.5 * derived_.max_gate_velocity);
  double dt = speed > 0.0 ? courant_ * kernel_.h() / speed : (max_time_step_ ? *max_time_step_ : 1e-3);
  // Trapped air: its front moves at most a small fraction of each body's depth per step. At rest the
  // front's speed is the particles' noise, and the Courant step, C h / |v|, would move it C h every step
  // whatever the balance: a 1D strip's last centimetre of air (a 0.9 bar gate into a 0.1 bar vacuum)
  // then swung by 4 % of its volume from step to step.
  if (max_front_speed > 0.0 && trapped_air_.live_bodies() > 0)
    dt = std::min(dt, kTrappedAirStep * trapped_air_.smallest_depth() / max_front_speed);
  if (max_time_step_) dt = std::min(dt, *max_time_step_);
  // Land on the end time instead of stepping past it.
  const double left = end_time_ - time_;
  if (left > 0.0 && dt > left) dt = left;
  return dt;
}

void DarcySolver::step() {
  Particles& P = particles_;
  const ModelParameters& model = derived_.model;
  const bool any_resin = std::any_of(P.kind.begin(), P.kind.end(), [](ParticleKind k) { return k == ParticleKind::resin; });
  if (!any_resin) {  // only constant-velocity buffers before their first row enters
    dt_ = next_time_step(0.0, 0.0);
    gates_.advance(P, dt_);
    time_ += dt_;
    ++steps_;
    handle_inflow_outflow();
    return;
  }
  {
    ScopedPhase timer(phase_times_, "ghosts");
    if (!preform_.uniform()) refresh_preform();  // the resin's volumes, which the air lattice deposits
    air_.update(P, true);  // the cavity at a gate is the buffer's, never air
    trapped_air_.update(air_, time_);
    append_surface_ghosts(P, air_, mold_, kernel_.support(), model.rest_density, stamp_);
    sort_by_lattice_row();  // ghosts too: the fillers are unknowns (all ghosts go again at the step's end)
  }

  const std::size_t n = P.size();
  std::optional<ScopedPhase> timer(std::in_place, phase_times_, "neighbours");
  NeighbourSearchOptions options;
  options.radius = kernel_.support();
  options.cell_size = model.spacing;  // the cells of sort_by_lattice_row: the lists come out sorted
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
  timer.emplace(phase_times_, "conductances");
  refresh_preform();
  laplacian_volumes(P, lists_, pair_kernels_, kernel_.value(0.0), lattice_density_, volume_);
  if (porosity_varies_) spacing_moments(P, lists_, pair_kernels_, volume_, kappa_, spacing_moment_);
  pair_conductances(P, lists_, pair_kernels_, preform_fields_.mobility, directional_, spacing_moment_, volume_, kappa_,
                    conductance_);
  gates_.cut_pairs_outside_gates(P, lists_, conductance_);
  cut_pairs_between_ghosts();
  timer.reset();

  const Vec2 rho_g = model.rest_density * model.gravity;
  double max_speed = 0.0;
  const int iterations = first_solve_ ? kFirstSolveIterations : 1;
  for (int it = 0; it < iterations; ++it) {
    solve_pressure(it == iterations - 1);
    ScopedPhase velocity_timer(phase_times_, "velocity");
    max_speed = darcy_velocities(P, lists_, pair_kernels_, preform_fields_.mobility_tensor, preform_fields_.porosity, rho_g,
                                 gradient_x_, gradient_y_);
  }
  first_solve_ = false;
  timer.emplace(phase_times_, "move");
  mark_front();
  dt_ = next_time_step(max_speed, front_speed());

  if (shifting_ > 0.0)
    shift_darcy_particles(P, lists_, pair_kernels_, shifting_, kernel_.h(), dt_,
                          model.rest_density * model.spacing * model.spacing, 0.1 * model.spacing, shift_anisotropy_,
                          wall_pull_, gradient_x_, gradient_y_);
  move_particles(dt_);
  timer.reset();
  correct_density();  // on the kernels of the start of the step (the move is a Courant fraction of h)
  timer.emplace(phase_times_, "inflow_outflow");
  keep_resin_in_front_of_gates();
  remove_surface_ghosts(P);
  time_ += dt_;
  ++steps_;
  handle_inflow_outflow();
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

// The density correction sees a pressure gate's buffer as fixed (phi = 0 there: the same matrix as the
// pressure), so it would relieve bunched resin at the gate by pushing it back into the buffer; the
// gate is a wall to that correction: the part of a displacement into a gate within a support of it
// is dropped.
void DarcySolver::remove_push_into_gates(Vec2 x, double& dx, double& dy) const {
  const double reach = kernel_.support();
  for (const Opening& gate : mold_.gates()) {
    Vec2 n;
    if (gate.is_circle()) {
      const double r = norm(x - gate.centre);
      if (r - gate.radius > reach || r == 0.0) continue;
      n = (1.0 / r) * (x - gate.centre);
    } else {
      const double depth = dot(x - gate.from, gate.inward_normal), along = dot(x - gate.from, gate.tangent);
      if (depth > reach || along < 0.0 || along > gate.width) continue;
      n = gate.inward_normal;
    }
    const double into = dx * n.x + dy * n.y;
    if (into < 0.0) {
      dx -= into * n.x;
      dy -= into * n.y;
    }
  }
}

// Resin never goes back through a gate: the density correction and the shifting see the buffer of a
// pressure gate as fixed (phi = 0 there), and near the gate they could push resin behind its line, where
// the leak check would remove it. Such a particle is put back on the line (a fraction of a spacing).
void DarcySolver::keep_resin_in_front_of_gates() {
  Particles& P = particles_;
  const double reach = derived_.inlet_layers * derived_.model.spacing;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const Vec2 x{P.x[i], P.y[i]};
    const int g = mold_.gate_region(x, reach);
    if (g < 0) continue;
    const Opening& gate = mold_.gates()[static_cast<std::size_t>(g)];
    const double depth = gate_depth(gate, x) + 0.01 * derived_.model.spacing;  // behind the line, > 0
    const Vec2 back = x + depth * gate_inward_normal(gate, x);
    P.x[i] = back.x;
    P.y[i] = back.y;
  }
}

void DarcySolver::handle_inflow_outflow() {
  Particles& P = particles_;
  const DarcyConversion converted = gates_.convert_and_refill(P, derived_.model.rest_density);
  injected_volume_ += converted.volume;
  injected_mass_ += converted.mass;
  remove_vented_resin(P, mold_.vents(), derived_.model.spacing, outflow_);
  if (steps_ % kLeakCheckEvery == 0) remove_leaked_resin(P, mold_, 0.25 * derived_.model.spacing, outflow_);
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
  const Particles& P = particles_;
  FlowDiagnostics d = resin_diagnostics(P, derived_.model.spacing, derived_.model.rest_density, derived_.cavity_area);
  d.max_density_variation = 0.0;  // incompressible (with zones, rho is the region's rest density rho0 eps / eps_bulk)
  d.time = time_;
  d.gate_pressures = gates_.gate_pressures();
  d.gate_flow_rates = gates_.gate_flow_rates();
  d.injected_volume = injected_volume_;
  d.initial_resin_mass = initial_resin_mass_;
  d.injected_mass = injected_mass_;
  d.vented_mass = outflow_.vented_mass;
  d.leaked_mass = outflow_.leaked_mass;
  d.vented_volume = outflow_.vented_volume;
  d.leaked_particles = outflow_.leaked_particles;
  d.last_leak = outflow_.last_leak;
  return d;
}

double DarcySolver::filled_fraction() const {
  const Particles& P = particles_;
  double volume = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == ParticleKind::resin) volume += P.m[i] / P.rho[i];
  return volume / derived_.cavity_area;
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
