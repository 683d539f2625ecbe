#include "solvers/wcsph_solver.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "boundary/wall_boundary.hpp"
#include "geometry/wall_normals.hpp"
#include "geometry/seeding.hpp"
#include "physics/body_forces.hpp"
#include "physics/capillary_csf.hpp"
#include "physics/continuity.hpp"
#include "physics/darcy_drag.hpp"
#include "physics/density_diffusion.hpp"
#include "physics/density_filter.hpp"
#include "physics/equation_of_state.hpp"
#include "physics/particle_shifting.hpp"
#include "physics/pressure_gradient.hpp"
#include "physics/smooth_preform.hpp"
#include "physics/trapped_air_force.hpp"
#include "physics/viscous_stress.hpp"
#include "solvers/predictor_corrector.hpp"

namespace lcmsph {

namespace {
constexpr long long kTrappedAirEvery = 100;  // steps between searches for trapped air (the front moves
                                             // hundredths of a spacing over them)
}  // namespace

WcsphSolver::WcsphSolver(const Case& c)
    : SolverCore(c), porous_(!preform_.uniform() || preform_.anisotropic()) {
  trapped_air_wanted_ = c.air.models_trapped_air();
  vent_buffer_ = true;
  for (double p : region_front_pressure_) zone_capillary_jump_.push_back(p - derived_.model.capillary_pressure);
  const ModelParameters& model = derived_.model;
  // Zoned porosity without a jump at the front: the consistent pressure gradient, which needs the
  // density diffusion (pressure_gradient.hpp). A CSF jump keeps the symmetric form, and so does the
  // air of a dry spot while one lives: the consistent interior next to the symmetric front layer
  // carried a zone's capillary jump 6-25 % high.
  const bool front_jump = model.capillary_jump() != 0.0 || !zone_capillary_jump_.empty();
  consistent_gradient_ = c.sph.pressure_gradient == PressureGradientForm::consistent ||
                         (c.sph.pressure_gradient == PressureGradientForm::automatic && porosity_varies_ && !front_jump);
  density_diffusion_ = c.sph.density_diffusion.value_or(consistent_gradient_ ? 0.1 : 0.0) * model.smoothing_length * model.sound_speed;
  // The bulk's Darcy pressure drop over a support at the fastest gate (pressure_gradient.hpp).
  ordering_pressure_ = model.darcy_coefficient() * derived_.max_gate_velocity * kernel_.support();
  const double dx = model.spacing;
  particle_volume_ = dx * dx;
  dt_ = derived_.time_step;
  // Every pass over the pairs reads the skin's pairs too, at zero weight: 0.1 dx lists 6 % fewer pairs
  // than 0.2 dx, for twice the rebuilds (lists valid while no particle moved skin/2). Case 1 to 0.3 s
  // on two threads ran 3-4 % faster, the strip at 0.1 m/s the same, both with byte-identical outputs.
  skin_ = 0.1 * dx;
  shifting_coefficient_ = c.sph.shifting;
  density_filter_ = c.sph.density_filter;
  density_filter_every_ = c.sph.density_filter_every;
  front_force_ = front_jump;

  std::vector<double> velocities;
  for (const GateSpec& g : c.gates) velocities.push_back(g.velocity);
  const Lattice lattice = make_lattice(mold_, dx);
  inflow_ = std::make_unique<GateInflow>(mold_.gates(), velocities, lattice, derived_.inlet_layers);

  const std::vector<Vec2> walls = seed_wall_particles(mold_, lattice, derived_.wall_layers);
  wall_normals_ = wall_normals(mold_, walls);
  for (const Vec2& w : walls)
    particles_.push_back(w.x, w.y, 0.0, 0.0, model.rest_density, model.rest_density * particle_volume_,
                         ParticleKind::wall, kWallTag);
  preform_.set_walls(particles_, mold_);
  if (!preform_.uniform()) smooth_preform_ = SmoothPreform(preform_.map(), preform_.regions(), kernel_, dx, mold_.lower(), mold_.upper());
  inflow_->seed(particles_, model.rest_density);
  set_gates(initial_gate_states(c.gates));  // a gate that opens later starts closed
  if (porous_) {  // rho* = s rho0 and m = rho* V at rest (the buffer's follow its pressure from the first step)
    refresh_preform();
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      particles_.rho[i] *= fields_.porosity_scale[i];
      particles_.m[i] *= fields_.porosity_scale[i];
    }
  }
  totals_.initial_mass = resin_diagnostics(particles_, dx, model.rest_density, derived_.cavity_area).resin_mass;
  if (needs_air_lattice() || trapped_air_wanted_)
    air_ = make_air_lattice(mold_, lattice, static_cast<int>(std::ceil(kernel_.support() / dx)) + 1);
  trapped_air_ = make_trapped_air(c.air, air_, preform_, kernel_.support());
}

bool WcsphSolver::needs_air_lattice() const {
  return derived_.model.capillary_jump() != 0.0 || !zone_capillary_jump_.empty() || shifting_coefficient_ > 0.0;
}

void WcsphSolver::rebuild_neighbours() {
  Particles& P = particles_;
  remove_leaked_resin(P, mold_, 0.25 * derived_.model.spacing, totals_.outflow);
  // The positions the lists are built from are part of a checkpoint: lists rebuilt from the current
  // ones would hold other pairs (the skin) in another order, and the sums would differ in the last bits.
  rebuild_x_ = P.x;
  rebuild_y_ = P.y;
  build_lists();
}

void WcsphSolver::build_lists() {
  const Particles& P = particles_;
  NeighbourSearchOptions options;
  options.radius = kernel_.support() + skin_;
  options.group.resize(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) options.group[i] = P.kind[i] == ParticleKind::wall ? 1 : 0;
  lists_ = find_neighbours(rebuild_x_, rebuild_y_, options);
  fields_.resize(P.size());
  for (auto* v : {&x0_, &y0_, &vx0_, &vy0_, &rho0_}) v->resize(P.size());
  drift_since_rebuild_ = 0.0;
  lists_stale_ = false;
}

void WcsphSolver::evaluate_rates() {
  Particles& P = particles_;
  FlowFields& F = fields_;
  const ModelParameters& model = derived_.model;
  const std::size_t n = P.size();
  // Symmetric unless the consistent form is on; it joins the first pass over the pairs.
  const bool symmetric_pressure = !(consistent_gradient_ && trapped_air_.live_bodies() == 0);
  // Called inside step()'s parallel region: each pass below is an orphaned `omp for` (with its
  // barrier), so the threads are started once a step, not once per pass.
#pragma omp single nowait
  indices_of(P, ParticleKind::resin, resin_);
#pragma omp for schedule(static) nowait  // the kernels' first barrier ends it: they read no pressure
  for (std::size_t i = 0; i < n; ++i) {
    F.ax[i] = F.ay[i] = F.drho[i] = 0.0;
    if (P.kind[i] != ParticleKind::resin) continue;
    P.p[i] = pressure_from_density(F.porous() ? P.rho[i] / F.porosity_scale[i] : P.rho[i], model.rest_density,
                                   model.sound_speed);
    F.visc_vx[i] = P.vx[i];
    F.visc_vy[i] = P.vy[i];
    set_pair_factors(P, F, i);  // the boundary particles' with their updates below
  }
  compute_pair_kernels(P, lists_, kernel_, pair_kernels_);
  inflow_->update_buffer(P, lists_, pair_kernels_, model, F);  // from resin only; no barrier (the vents' ends it)
  update_vent_buffer(P, lists_, pair_kernels_, model, mold_.vents(), F);
  update_wall_particles(P, lists_, pair_kernels_, model, particle_volume_, wall_normals_, F);  // from resin and buffer

  // The sums that read only the state, in one pass (sph/pair_sum.hpp); the strain rate also when the
  // viscous term is off (it is then not read).
  const PairKernels& K = pair_kernels_;
  if (symmetric_pressure)
    sum_pairs(resin_, lists_, K, ContinuityTerm{P, F},
              SymmetricPressureTerm{P, F, porosity_varies_ ? 1.0 : model.gradient_correction}, StrainRateTerm{P, F});
  else
    sum_pairs(resin_, lists_, K, ContinuityTerm{P, F}, StrainRateTerm{P, F});
  if (density_diffusion_ > 0.0) {
    renormalised_density_gradient(P, lists_, K, model.gradient_correction, F);
    add_density_diffusion(P, lists_, K, density_diffusion_, F);
  }
  if (!symmetric_pressure)
    add_consistent_pressure_gradient(P, lists_, K, model.gradient_correction, ordering_pressure_, F);
  else if (porosity_varies_)
    correct_pressure_gradient_by_moments(P, lists_, K, model.gradient_correction, F);
  if (model.capillary_jump() != 0.0 || !zone_capillary_jump_.empty())
    compute_colour_gradients(P, air_, kernel_, model.gradient_correction, F);
  // The viscous force needs its neighbours' strain rates: a second pass, which the drag joins.
  const DarcyDragTerm darcy_drag(P, model, kernel_.value(0.0), F);
  if (model.viscous == ViscosityForm::strain_rate)
    sum_pairs(resin_, lists_, K, ViscousForceTerm{P, F, model.viscosity}, darcy_drag);
  else
    sum_pairs(resin_, lists_, K, darcy_drag);
  add_forchheimer_drag(P, model, F);
  if (F.porous()) {
    add_capillary_force(P, model.capillary_jump(), F);
    add_zone_capillary_force(P, preform_fields_.region, zone_capillary_jump_, F);
    add_trapped_air_force(P, air_, trapped_air_, kernel_, model.gradient_correction, F);
    scale_to_intrinsic_density(P, F);
    add_gravity(P, model.gravity, F);
  } else {
    add_gravity(P, model.gravity, F);
    add_capillary_force(P, model.capillary_jump(), F);
    add_zone_capillary_force(P, preform_fields_.region, zone_capillary_jump_, F);
    add_trapped_air_force(P, air_, trapped_air_, kernel_, model.gradient_correction, F);
  }
}

void WcsphSolver::step() {
  Particles& P = particles_;
  if (lists_stale_ || drift_since_rebuild_ > 0.5 * skin_) rebuild_neighbours();
  if (porous_) refresh_preform();
  // The air's regions change over many of these steps (a sound crossing of a spacing each): they are
  // found again every kTrappedAirEvery steps; the air's volumes, which its force reads, every step
  // while a body of trapped air lasts.
  const bool find_trapped_air = trapped_air_.enabled() && steps_ % kTrappedAirEvery == 0;
  if (needs_air_lattice() || find_trapped_air || trapped_air_.live_bodies() > 0) air_.update(P);
  if (find_trapped_air) trapped_air_.update(air_, time_);
  const std::size_t n = P.size();
  const double dt = dt_;

  double max_speed = 0.0;
  // One parallel region for both evaluations and both updates: on this 2-core VM a region costs 3-5 µs
  // to start, a barrier 2 µs.
#pragma omp parallel
  {
  // Eq. (15): predictor to the half step with the rates at t.
  evaluate_rates();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] == ParticleKind::wall) continue;
    x0_[i] = P.x[i]; y0_[i] = P.y[i]; vx0_[i] = P.vx[i]; vy0_[i] = P.vy[i]; rho0_[i] = P.rho[i];
    // The gate buffer moves at the fixed infusion velocity (zero rate).
    const bool resin = P.kind[i] == ParticleKind::resin;
    predict_half_step(P.x[i], P.vx[i], resin ? fields_.ax[i] : 0.0, dt);
    predict_half_step(P.y[i], P.vy[i], resin ? fields_.ay[i] : 0.0, dt);
    if (resin) predict_half_step(P.rho[i], fields_.drho[i], dt);
  }

  // Eqs. (16)-(17): rates at the half step, corrected half-step state, then u(t+dt) = 2 u_c - u(t),
  // x(t+dt) = 2 x_c - x(t).
  evaluate_rates();
#pragma omp for schedule(static) reduction(max : max_speed)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] == ParticleKind::wall) continue;
    const bool resin = P.kind[i] == ParticleKind::resin;
    const double vcx = correct_full_step(x0_[i], vx0_[i], resin ? fields_.ax[i] : 0.0, dt, P.x[i], P.vx[i]);
    const double vcy = correct_full_step(y0_[i], vy0_[i], resin ? fields_.ay[i] : 0.0, dt, P.y[i], P.vy[i]);
    if (resin) correct_full_step(rho0_[i], fields_.drho[i], dt, P.rho[i]);
    max_speed = std::max(max_speed, std::hypot(vcx, vcy));
  }
  }  // omp parallel
  // Kernels of the half step: the positions differ by |v| dt / 2, 1e-4 of a spacing.
  if ((steps_ + 1) % density_filter_every_ == 0)
    filter_density(P, lists_, pair_kernels_, kernel_.value(0.0), density_filter_, fields_, front_force_);
  double shift = 0.0;
  if (shifting_coefficient_ > 0.0) {
    // Gradient from the half-step kernels (positions differ by |v| dt / 2, 1e-4 of a spacing).
    compute_shifting_gradient(P, lists_, pair_kernels_, air_, kernel_, fields_);
    shift = apply_particle_shifting(P, fields_, shifting_coefficient_, kernel_.h(), dt, 0.01 * derived_.model.spacing);
  }
  // Predicted positions lie up to dt/2 further; keep a margin of one step.
  drift_since_rebuild_ += 2.0 * max_speed * dt + shift;
  time_ += dt;
  ++steps_;
  handle_inflow_outflow();
}

void WcsphSolver::handle_inflow_outflow() {
  const Conversion converted = inflow_->convert_and_refill(particles_, derived_.model.rest_density);
  if (converted.particles > 0) lists_stale_ = true;
  totals_.inject(converted.volume, converted.mass);
  convert_vented_resin(particles_, mold_.vents(), derived_.model.spacing, totals_.outflow, vent_records_);
  record_vent_arrivals(vent_records_, time_);
  if (remove_spent_outlets(particles_, mold_.vents(), kernel_.support()) > 0) lists_stale_ = true;
}

std::string WcsphSolver::check_health(double density_limit) const {
  const Particles& P = particles_;
  const double rho0 = derived_.model.rest_density;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    if (!std::isfinite(P.x[i]) || !std::isfinite(P.y[i]) || !std::isfinite(P.vx[i]) ||
        !std::isfinite(P.vy[i]) || !std::isfinite(P.rho[i]))
      return fmt::format("non-finite state of a resin particle at t = {:.6g} s", time_);
    const double rho = porous_ && i < fields_.porosity_scale.size() ? P.rho[i] / fields_.porosity_scale[i] : P.rho[i];
    const double variation = std::abs(rho - rho0) / rho0;
    if (variation > density_limit)
      return fmt::format("density variation {:.2f} % at t = {:.6g} s exceeds {:.2f} % (resin particle at x = {:.6g}, "
                         "y = {:.6g} m)", 100.0 * variation, time_, 100.0 * density_limit, P.x[i], P.y[i]);
  }
  return {};
}

FlowDiagnostics WcsphSolver::diagnostics() const {
  const Particles& P = particles_;
  FlowDiagnostics d = resin_and_totals();
  if (porous_) {  // of the intrinsic density rho* / s
    const double rho0 = derived_.model.rest_density;
    d.max_density_variation = 0.0;
    for (std::size_t i = 0; i < P.size() && i < fields_.porosity_scale.size(); ++i)
      if (P.kind[i] == ParticleKind::resin)
        d.max_density_variation = std::max(d.max_density_variation, std::abs(P.rho[i] / fields_.porosity_scale[i] - rho0) / rho0);
  }
  d.gate_pressures = inflow_->gate_pressures(P, kernel_, derived_.model, fields_.porous() ? &fields_ : nullptr);
  for (double& p : d.gate_pressures) p += derived_.model.pressure_datum;  // relative to ambient
  // The gate imposes the interstitial velocity U: the resin flow rate is eps U w.
  for (const GateBuffer& b : inflow_->gates()) {
    const Vec2 inside = b.opening.from + (0.5 * b.opening.width) * b.opening.tangent +
                        (0.5 * derived_.model.spacing) * b.opening.inward_normal;
    const double eps = porous_ ? preform_.regions()[preform_.region_at(inside)].porosity : derived_.model.porosity;
    d.gate_flow_rates.push_back(eps * b.velocity * b.opening.width);
  }
  return d;
}

void WcsphSolver::fill_cavity_with_resin() {
  const double rho0 = derived_.model.rest_density;
  for (const Vec2& node : seed_cavity_nodes(mold_, make_lattice(mold_, derived_.model.spacing))) {
    const double s = porous_ ? preform_.regions()[preform_.region_at(node)].porosity / preform_.bulk_porosity() : 1.0;
    particles_.push_back(node.x, node.y, 0.0, 0.0, s * rho0, s * rho0 * particle_volume_, ParticleKind::resin, 0);
  }
  totals_.initial_mass = resin_diagnostics(particles_, derived_.model.spacing, rho0, derived_.cavity_area).resin_mass;
  lists_stale_ = true;
}

void WcsphSolver::refresh_preform() {
  const Particles& P = particles_;
  preform_.update(P, preform_fields_);
  const std::size_t n = P.size();
  FlowFields& F = fields_;
  F.porosity_scale.resize(n);
  F.resistance.resize(n);
  F.forchheimer.resize(n);
  const double bulk = preform_.bulk_porosity();
  const bool smooth = !preform_.uniform();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    // Resin reads the smoothed preform; walls and buffers their region's (their m = rho* V either way).
    const bool smoothed = smooth && P.kind[i] == ParticleKind::resin;
    const double eps = smoothed ? smooth_preform_.porosity({P.x[i], P.y[i]}) : preform_fields_.porosity[i];
    F.porosity_scale[i] = eps / bulk;
    F.resistance[i] = smoothed ? smooth_preform_.resistance({P.x[i], P.y[i]}) : preform_fields_.resistance[i];
    F.forchheimer[i] = preform_.regions()[preform_fields_.region[i]].forchheimer_coefficient;
  }
}

void WcsphSolver::set_gates(const std::vector<GateState>& states) {
  for (std::size_t g = 0; g < states.size() && g < inflow_->gates().size(); ++g)
    inflow_->set_velocity(g, states[g].open ? states[g].value : 0.0, particles_);
}

nlohmann::json WcsphSolver::summary_json() const {
  return {{"solver", solver_name(SolverKind::wcsph)}, {"sound_speed_source", derived_.sound_speed_source},
          {"time_step_limit", derived_.time_step_limit}};
}

}  // namespace lcmsph
