#include <fmt/format.h>

#include <cmath>

#include "app/commands.hpp"
#include "app/load_validated_case.hpp"
#include "solvers/wcsph_solver.hpp"

namespace lcmsph::app {

int check_command(const std::string& case_file, const std::vector<std::string>& overrides) {
  const std::optional<Case> c = load_validated_case(case_file, overrides);
  if (!c) return 2;
  const WcsphSolver solver(*c);  // seeds walls and gate buffers; runs nothing
  const DerivedParameters& d = solver.derived();
  const ModelParameters& m = d.model;
  std::size_t walls = 0, inlet = 0;
  for (ParticleKind k : solver.particles().kind) (k == ParticleKind::wall ? walls : inlet) += 1;
  const double resin_full = d.cavity_area / (m.spacing * m.spacing);

  fmt::print("case {}: valid\n", case_file);
  fmt::print("  particles          {} wall, {} gate buffer, about {:.0f} resin when full ({} in all)\n", walls, inlet,
             resin_full, walls + inlet + static_cast<std::size_t>(resin_full));
  fmt::print("  spacing dx         {:.4g} m; smoothing length h = {:.4g} m ({:.3g} dx), support {:.4g} m\n", m.spacing,
             m.smoothing_length, m.smoothing_length / m.spacing, d.support);
  fmt::print("  kernel moment      {:.4f} on the lattice (pressure gradient scaled by {:.4f})\n", d.gradient_moment,
             m.gradient_correction);
  fmt::print("  wall layers        {}; gate buffer layers {}\n", d.wall_layers, d.inlet_layers);
  fmt::print("  sound speed c_s    {:.4g} m/s ({})\n", m.sound_speed, d.sound_speed_source);
  fmt::print("  time step dt       {:.4g} s (limited by {}); Darcy relaxation time {:.3g} s\n", d.time_step,
             d.time_step_limit, d.darcy_relaxation_time);
  fmt::print("  steps to end time  {} (end time {:.4g} s)\n", d.steps_to_end, c->simulation.end_time);
  fmt::print("  cavity area        {:.6g} m^2; fill rate sum(U w) {:.6g} m^2/s\n", d.cavity_area, d.fill_rate);
  fmt::print("  fill time          >= {:.4g} s (A / sum(U w), without venting loss)\n", d.fill_time_lower_bound);
  fmt::print("  flow length L      {:.4g} m; Darcy pressure scale eps U mu L / K = {:.4g} Pa\n", d.flow_length,
             d.darcy_pressure_scale);
  fmt::print("  Reynolds number    {:.3g} (rho eps U sqrt(K) / mu, U = {:.4g} m/s)\n", d.reynolds_number,
             d.max_gate_velocity);
  fmt::print("  pore radius r_c    {:.4g} m (eq. 4, sqrt(8 K / eps))\n", d.pore_radius);
  if (c->resin.surface_tension > 0.0) {
    fmt::print("  capillary number   {:.3g} (mu U / gamma)\n", d.capillary_number);
    fmt::print("  Bond number        {:.3g} (rho g r_c^2 / gamma, L = r_c, g = {:.3g} m/s^2)\n", d.bond_number,
               std::hypot(c->simulation.gravity.x, c->simulation.gravity.y) > 0
                   ? std::hypot(c->simulation.gravity.x, c->simulation.gravity.y)
                   : 9.81);
  } else {
    fmt::print("  capillary, Bond    not defined (resin.surface_tension = 0)\n");
  }
  fmt::print("  capillary p_c      {:.4g} Pa{}\n", m.capillary_pressure,
             c->capillary.mode == CapillaryMode::off ? " (capillary.pressure = \"off\")"
             : c->capillary.mode == CapillaryMode::automatic ? " (eqs. 3-4)" : " (imposed)");
  if (m.capillary_pressure != 0.0) {
    if (c->capillary.method == CapillaryMethod::background)
      fmt::print("  capillary method   background: solver pressure measured from p_c, no CSF force needed\n");
    else
      fmt::print("  capillary method   csf: CSF force 2 p_c n at the front, resin in tension by {:.4g} Pa\n",
                 m.capillary_pressure);
  }
  return 0;
}

}  // namespace lcmsph::app
