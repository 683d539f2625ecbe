#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "app/commands.hpp"
#include "app/load_validated_case.hpp"
#include "physics/capillary_csf.hpp"
#include "solvers/solver_registry.hpp"

namespace lcmsph::app {

namespace {

void print_gates(const Case& c) {
  for (const GateSpec& g : c.gates) {
    const std::string drive = g.drive == GateDrive::pressure
                                  ? fmt::format("pressure {:.4g} Pa (relative to ambient)", g.pressure)
                                  : fmt::format("velocity {:.4g} m/s", g.velocity);
    std::string place;
    if (g.hole >= 0) {
      const Circle& hole = c.mold.circle_holes.at(static_cast<std::size_t>(g.hole));
      place = fmt::format("round circle hole '{}' (r = {:.4g} m, w = 2 pi r = {:.4g} m)", hole.name, hole.radius,
                          2.0 * std::numbers::pi * hole.radius);
    } else {
      place = fmt::format("on the outline (w = {:.4g} m)", std::hypot(g.to.x - g.from.x, g.to.y - g.from.y));
    }
    fmt::print("  {:<19}{}, {}\n", fmt::format("gate '{}'", g.name), drive, place);
  }
}

// Each vent, and when it closes. Every vent closing while a velocity gate feeds on can seal the mold.
void print_vents(const Case& c) {
  bool all_close = !c.vents.empty();
  for (const VentSpec& v : c.vents) {
    const std::string closes = v.close_at ? fmt::format(", closes at t = {:.4g} s", *v.close_at)
                               : v.close_when == kVentArrival ? std::string(", closes when resin reaches it")
                               : !v.close_when.empty() ? fmt::format(", closes when sensor '{}' is wetted", v.close_when)
                                                       : std::string();
    fmt::print("  {:<19}on the outline (w = {:.4g} m){}\n", fmt::format("vent '{}'", v.name),
               std::hypot(v.to.x - v.from.x, v.to.y - v.from.y), closes);
    all_close = all_close && v.closes();
  }
  if (!all_close) return;
  for (const GateSpec& g : c.gates)
    if (g.drive == GateDrive::velocity && !g.close_at && g.close_when.empty()) {
      fmt::print("  {:<19}every vent closes while gate '{}' feeds at a velocity: should the mold hold no air by "
                 "then, the run ends with status \"sealed\"\n", "note", g.name);
      return;
    }
}

// The preform and each zone: porosity and permeability (principal values and angle when anisotropic).
void print_preform(const Case& c) {
  const auto describe = [&c](const PreformProperties& p) {
    const std::string k = p.isotropic() ? fmt::format("K = {:.4g} m^2", p.permeability)
                                        : fmt::format("K1 = {:.4g} m^2 at {:.4g} deg, K2 = {:.4g} m^2 (K1/K2 = {:.3g})",
                                                      p.permeability, p.angle_deg, p.permeability_2,
                                                      p.permeability / p.permeability_2);
    // Capillary "auto" gives each zone's front its own p_c (eqs. 3-4 from its K and eps).
    const std::string pc = c.capillary.mode == CapillaryMode::automatic && !c.zones.empty()
                               ? fmt::format(", p_c = {:.4g} Pa", preform_capillary_pressure(c, p))
                               : std::string();
    return fmt::format("eps = {:.4g}, {}{}", p.porosity, k, pc);
  };
  fmt::print("  preform            {}\n", describe(c.preform));
  for (const ZoneSpec& z : c.zones)
    fmt::print("  {:<19}{} ({} points{})\n", fmt::format("zone '{}'", z.name), describe(z.preform), z.outline.points.size(),
               z.holes.empty() ? std::string() : fmt::format(", {} hole(s)", z.holes.size()));
  if (!c.zones.empty()) fmt::print("  {:<19}where zones overlap the later one wins\n", "");
}

}  // namespace

int check_command(const std::string& case_file, const std::vector<std::string>& overrides, bool force,
                  const std::string& seeding_dir) {
  const std::optional<Case> c = load_validated_case(case_file, overrides);
  if (!c) return 2;
  if (c->simulation.dimension == 3) return check_part_command(*c, case_file, overrides, seeding_dir, force);
  if (!seeding_dir.empty()) {
    fmt::print(stderr, "error: --write-seeding {}: only for a 3D part (simulation.dimension = 3); a 2D run's "
                       "particles are in its snapshots\n", seeding_dir);
    return 2;
  }
  bool refused = false;
  const RunCost cost = costly_case_check(*c, case_file, overrides, "", force, refused);  // before seeding anything
  if (refused) return 2;
  const SolverEntry& solver = solver_entry(c->simulation.solver);
  const SeededParticles seeded = solver.seed_for_check(*c);
  const DerivedParameters& d = seeded.derived;
  const ModelParameters& m = d.model;
  const std::size_t walls = seeded.walls, inlet = seeded.gate_buffer;
  const double resin_full = d.cavity_area / (m.spacing * m.spacing);

  fmt::print("case {}: valid\n", case_file);
  fmt::print("  solver             {}\n", solver.description);
  print_gates(*c);
  print_vents(*c);
  print_preform(*c);
  fmt::print("  particles          {} wall, {} gate buffer, about {:.0f} resin when full ({} in all)\n", walls, inlet,
             resin_full, walls + inlet + static_cast<std::size_t>(resin_full));
  fmt::print("  spacing dx         {:.4g} m; smoothing length h = {:.4g} m ({:.3g} dx), support {:.4g} m\n", m.spacing,
             m.smoothing_length, m.smoothing_length / m.spacing, d.support);
  fmt::print("  kernel moment      {:.4f} on the lattice (pressure gradient scaled by {:.4f})\n", d.gradient_moment,
             m.gradient_correction);
  fmt::print("  wall layers        {}; gate buffer layers {}\n", d.wall_layers, d.inlet_layers);
  solver.print_stepping(*c, d);
  if (d.has_pressure_gates) {
    fmt::print("  cavity area        {:.6g} m^2; fill rate {:.6g} m^2/s (U w per velocity gate, "
               "2 K (P - p_c) A / (eps mu L^2) per pressure gate)\n", d.cavity_area, d.fill_rate);
    fmt::print("  fill time          about {:.4g} s (an estimate: one pressure gate alone fills in "
               "eps mu L^2 / (2 K (P - p_c)), the 1D fill over L)\n", d.fill_time_lower_bound);
    fmt::print("  flow length L      {:.4g} m; Darcy pressure scale {:.4g} Pa (P - p_c, or eps U mu L / K for a "
               "velocity gate)\n", d.flow_length, d.darcy_pressure_scale);
    fmt::print("  Reynolds number    {:.3g} (rho eps U sqrt(K) / mu, U = {:.4g} m/s; for a pressure gate "
               "K (P - p_c) / (eps mu L), the front speed at L)\n", d.reynolds_number, d.max_gate_velocity);
  } else {
    fmt::print("  cavity area        {:.6g} m^2; fill rate sum(U w) {:.6g} m^2/s\n", d.cavity_area, d.fill_rate);
    fmt::print("  fill time          >= {:.4g} s (A / sum(U w), without venting loss)\n", d.fill_time_lower_bound);
    fmt::print("  flow length L      {:.4g} m; Darcy pressure scale eps U mu L / K = {:.4g} Pa\n", d.flow_length,
               d.darcy_pressure_scale);
    fmt::print("  Reynolds number    {:.3g} (rho eps U sqrt(K) / mu, U = {:.4g} m/s)\n", d.reynolds_number,
               d.max_gate_velocity);
  }
  fmt::print("  estimated cost     {:.3g} steps, {:.3g} particle-steps: about {} of wall time on 2 cores, {} of "
             "memory, {} of output\n", cost.steps, cost.particle_steps, human_duration(cost.wall_seconds),
             human_bytes(cost.memory_bytes), human_bytes(cost.output_bytes));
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
  if (solver.print_capillary != nullptr) solver.print_capillary(*c, d);
  return 0;
}

}  // namespace lcmsph::app
