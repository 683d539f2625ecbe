#include "solvers/derived_parameters.hpp"

#include <algorithm>
#include <cmath>

#include "physics/capillary_csf.hpp"
#include "sph/kernel.hpp"

namespace lcmsph {

int support_layers(const SphSettings& sph) {
  const double support = 2.0 * (sph.smoothing_ratio * sph.spacing);  // 2 h, as DerivedParameters::support
  return static_cast<int>(std::ceil(support / sph.spacing - 1e-9));
}

int wall_layers(const SphSettings& sph) { return sph.wall_layers > 0 ? sph.wall_layers : support_layers(sph); }

double lattice_gradient_moment(KernelType type, double ratio) {
  const Kernel kernel(type, ratio, 2);  // dx = 1
  const int reach = static_cast<int>(std::ceil(2.0 * ratio)) + 1;
  double moment = 0.0;
  for (int a = -reach; a <= reach; ++a) {
    for (int b = -reach; b <= reach; ++b) {
      if (a == 0 && b == 0) continue;
      const double r = std::hypot(a, b);
      // (x_j - x_i)_x = a, d W_ij / d x_i = W'(r) (x_i - x_j)_x / r = -W'(r) a / r
      moment += a * (-kernel.derivative(r) * a / r);
    }
  }
  return moment;
}

namespace {

// Eq. (14): c_s^2 ~ max(U^2/zeta, mu U/(rho L zeta), F L/zeta) with the body force F covering the Darcy
// drag eps mu U/(K rho) and gravity, plus |p_c - datum|/(rho zeta) so that the capillary tension that the
// CSF force carries stays within zeta (zero with the background-pressure method).
void choose_sound_speed(const Case& c, DerivedParameters& d) {
  if (c.sph.sound_speed) {
    d.model.sound_speed = *c.sph.sound_speed;
    d.sound_speed_source = "case";
    return;
  }
  const double zeta = c.sph.max_density_variation, U = d.max_gate_velocity, L = d.flow_length;
  const double rho = c.resin.density, mu = c.resin.viscosity;
  const double body_force = d.max_darcy_coefficient * U / rho + norm(c.simulation.gravity);
  struct Term { double c2; const char* name; };
  const Term terms[] = {
      {U * U / zeta, "eq. (14) velocity term U^2/zeta"},
      {mu * U / (rho * L * zeta), "eq. (14) viscous term mu U/(rho L zeta)"},
      {body_force * L / zeta, "eq. (14) body-force term F L/zeta (Darcy drag)"},
      {std::abs(d.model.capillary_jump()) / (rho * zeta), "capillary term |p_c|/(rho zeta)"},
  };
  const Term* best = std::max_element(std::begin(terms), std::end(terms),
                                      [](const Term& a, const Term& b) { return a.c2 < b.c2; });
  d.model.sound_speed = std::sqrt(best->c2);
  d.sound_speed_source = best->name;
}

// Velocity scale and fill rate of each gate; the rates add. A velocity gate U of width w (2 pi r for a
// hole gate) wets U w of area per unit time. A pressure gate P has no fixed speed: the 1D Darcy front
// at x moves at K (P - p_c) / (eps mu x) (the front sits at p_c), so it reaches the flow length L at
// t_P = eps mu L^2 / (2 K (P - p_c)), moving then at K (P - p_c) / (eps mu L). That end speed is its
// velocity scale, and A / t_P its fill rate, so that one pressure gate alone gives the fill time t_P.
void estimate_fill(const Case& c, const Mold& mold, DerivedParameters& d) {
  const ModelParameters& m = d.model;
  const double L = d.flow_length;
  for (std::size_t i = 0; i < c.gates.size(); ++i) {
    const GateSpec& g = c.gates[i];
    if (g.drive == GateDrive::velocity) {
      d.max_gate_velocity = std::max(d.max_gate_velocity, g.velocity);
      d.fill_rate += g.velocity * mold.gates().at(i).width;
      continue;
    }
    d.has_pressure_gates = true;
    const double drive = g.pressure - m.capillary_pressure;  // > 0: checked when the case is read
    d.max_gate_velocity = std::max(d.max_gate_velocity, drive / (d.min_darcy_coefficient * L));
    d.fill_rate += d.cavity_area * 2.0 * drive / (m.darcy_coefficient() * L * L);
  }
  d.fill_time_lower_bound = d.cavity_area / d.fill_rate;
}

void choose_time_step(const Case& c, DerivedParameters& d) {
  if (c.sph.time_step) {
    d.time_step = *c.sph.time_step;
    d.time_step_limit = "case";
    return;
  }
  const double h = d.model.smoothing_length, rho = c.resin.density, mu = c.resin.viscosity;
  const double acceleration = d.max_darcy_coefficient * d.max_gate_velocity / rho +
                              norm(c.simulation.gravity) +
                              2.0 * std::abs(d.model.capillary_jump()) / (rho * h);
  struct Limit { double dt; const char* name; };
  const Limit limits[] = {
      {c.sph.cfl * h / (d.model.sound_speed + d.max_gate_velocity), "CFL"},
      {0.125 * h * h * rho / mu, "viscous"},
      {acceleration > 0.0 ? 0.25 * std::sqrt(h / acceleration) : 1e300, "force"},
      // explicit drag: the midpoint rule is stable for dt < 2 tau; keep a factor 2 of margin
      {d.darcy_relaxation_time, "drag"},
  };
  const Limit* best = std::min_element(std::begin(limits), std::end(limits),
                                       [](const Limit& a, const Limit& b) { return a.dt < b.dt; });
  d.time_step = best->dt;
  d.time_step_limit = best->name;
}

}  // namespace

DerivedParameters derive_parameters(const Case& c, const Mold& mold) {
  DerivedParameters d;
  ModelParameters& m = d.model;
  m.rest_density = c.resin.density;
  m.viscosity = c.resin.viscosity;
  m.porosity = c.preform.porosity;
  m.permeability = c.preform.permeability;
  m.forchheimer = c.preform.forchheimer;
  m.spacing = c.sph.spacing;
  m.smoothing_length = c.sph.smoothing_ratio * c.sph.spacing;
  m.gravity = c.simulation.gravity;
  m.darcy = c.sph.darcy;
  m.viscous = c.sph.viscosity;
  m.capillary_pressure = case_capillary_pressure(c);
  m.pressure_datum = c.capillary.method == CapillaryMethod::background ? m.capillary_pressure : 0.0;
  d.gradient_moment = lattice_gradient_moment(c.sph.kernel, c.sph.smoothing_ratio);
  m.gradient_correction = 1.0 / d.gradient_moment;

  d.support = 2.0 * m.smoothing_length;
  d.wall_layers = wall_layers(c.sph);
  d.inlet_layers = support_layers(c.sph) + 1;

  // The preform's extremes over the bulk and the zones, each region by its smaller principal value for
  // the drag (the stiffest: sound speed, time step) and its larger for the fastest flow (velocity scale).
  d.max_darcy_coefficient = d.min_darcy_coefficient = m.darcy_coefficient();
  if (!c.zones.empty() || !c.preform.isotropic()) {
    auto consider = [&](const PreformProperties& p) {
      const double k_min = std::min(p.permeability, p.permeability_2), k_max = std::max(p.permeability, p.permeability_2);
      d.max_darcy_coefficient = std::max(d.max_darcy_coefficient, p.porosity * m.viscosity / k_min);
      d.min_darcy_coefficient = std::min(d.min_darcy_coefficient, p.porosity * m.viscosity / k_max);
    };
    consider(c.preform);
    for (const ZoneSpec& z : c.zones) consider(z.preform);
  }
  d.flow_length = mold.max_flow_length();
  d.cavity_area = mold.cavity_area();
  estimate_fill(c, mold, d);
  d.darcy_pressure_scale = m.darcy_coefficient() * d.max_gate_velocity * d.flow_length;
  d.darcy_relaxation_time = c.resin.density / d.max_darcy_coefficient;

  d.pore_radius = std::sqrt(8.0 * m.permeability / m.porosity);
  d.reynolds_number = c.resin.density * m.porosity * d.max_gate_velocity * std::sqrt(m.permeability) / m.viscosity;
  if (c.resin.surface_tension > 0.0) {
    d.capillary_number = m.viscosity * d.max_gate_velocity / c.resin.surface_tension;
    const double g = norm(c.simulation.gravity) > 0.0 ? norm(c.simulation.gravity) : 9.81;
    d.bond_number = c.resin.density * g * d.pore_radius * d.pore_radius / c.resin.surface_tension;
  }

  choose_sound_speed(c, d);
  choose_time_step(c, d);
  // The solver holds the front to C h a step and the rest of the resin to 2 C h, so a velocity gate's
  // U (its buffer's speed, about the fastest resin away from a gate's ends) gives C h / (U / 2); a
  // pressure gate's velocity scale is the front's speed at the end of its fill, slower than before.
  const double step_speed = d.has_pressure_gates ? d.max_gate_velocity : 0.5 * d.max_gate_velocity;
  const double courant_step = c.darcy.courant * m.smoothing_length / step_speed;
  d.darcy_time_step = c.darcy.max_time_step ? std::min(courant_step, *c.darcy.max_time_step) : courant_step;
  // Clamped: an absurd end time or step (which run_cost refuses) must not overflow the conversion.
  d.steps_to_end = static_cast<long long>(std::min(std::ceil(c.simulation.end_time / d.time_step), 9.0e18));
  return d;
}

}  // namespace lcmsph
