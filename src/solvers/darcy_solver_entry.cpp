// The Darcy-projection solver's entry in the solver registry (solvers/solver_registry.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geometry/seeding.hpp"
#include "physics/directional_mobility.hpp"
#include "solvers/darcy_solver.hpp"
#include "solvers/solver_registry.hpp"
#include "sph/kernel.hpp"

namespace lcmsph {

namespace {

// The anisotropic Laplacian needs directional weights that reproduce each tensor on the particle
// lattice (physics/directional_mobility.hpp); beyond about K1/K2 = 10 there are none.
std::vector<GeometryProblem> check_anisotropy(const Case& c) {
  std::vector<GeometryProblem> problems;
  const Kernel kernel(c.sph.kernel, c.sph.smoothing_ratio * c.sph.spacing, 2);
  auto check = [&](const PreformProperties& p, const std::string& key) {
    if (p.isotropic()) return;
    const Tensor2 k = principal_tensor(p.permeability, p.permeability_2, p.angle_deg);
    if (calibrate_directional_mobility(kernel, c.sph.spacing, k)) return;
    problems.push_back({key, fmt::format("K1/K2 = {:.3g} is too anisotropic for the particle lattice's directions at "
                                         "sph.smoothing_ratio = {:g} (K1/K2 between 1/10 and 10 works at any angle)",
                                         p.permeability / p.permeability_2, c.sph.smoothing_ratio)});
  };
  check(c.preform, "preform.permeability_2");
  for (const ZoneSpec& z : c.zones) check(z.preform, "zone." + z.name);
  return problems;
}

// The same seeding functions as the solver's count the walls and the gate buffers (rings for a hole
// gate), without building its matrix.
SeededParticles seed_for_check(const Case& c) {
  const Mold mold(c.mold, c.gates, c.vents);
  SeededParticles s{derive_parameters(c, mold)};
  const Lattice lattice = make_lattice(mold, c.sph.spacing);
  s.walls = seed_wall_particles(mold, lattice, s.derived.wall_layers).size();
  for (const Opening& g : mold.gates()) s.gate_buffer += seed_gate_buffer(g, lattice, s.derived.inlet_layers).size();
  return s;
}

// No sound speed: the solver is incompressible; its step follows the front's speed.
void print_stepping(const Case& c, const DerivedParameters& d) {
  fmt::print("  time step dt       about {:.4g} s (darcy.courant h / {}{}); the solver follows the front's "
             "speed (and half the largest)\n", d.darcy_time_step, d.has_pressure_gates ? "U" : "(U / 2)",
             c.darcy.max_time_step ? ", at most darcy.max_time_step" : "");
  fmt::print("  steps to end time  about {:.3g} (end time {:.4g} s; the run stops when the mold is full)\n",
             c.simulation.end_time / d.darcy_time_step, c.simulation.end_time);
}

std::string divergence_advice(const Case& c, const FillSolver&, const std::string& problem) {
  return fmt::format("{}: the run went unstable; lower darcy.courant (now {:.3g}) or darcy.tolerance, or refine "
                     "sph.spacing", problem, c.darcy.courant);
}

}  // namespace

const SolverEntry& darcy_solver_entry() {
  static const SolverEntry entry{
      .kind = SolverKind::darcy,
      .description = "darcy (Darcy projection: one pressure solve per step)",
      .gates = {.pressure = true, .hole = true, .limits = {}},
      // Peak memory: the panel at 2 mm, 128,000 particles, 651 MB (5.1 kB each). A velocity-gate fill
      // takes about twice the lower bound (case 1: 4.4 s for 2.4 s), and the run stops when the mold is
      // full. The cost per particle-step grows as N^0.18 (a matrix and an AMG hierarchy built every
      // step): 2.27 us at 1,900 particles per step, 2.96 at 6,900, 3.75 at 26,000, 4.06 at 66,000
      // (docs/performance.md).
      .cost = {.bytes_per_particle = 5000.0,
               .seconds_per_particle_step = [](double n) { return 2.3e-6 * std::pow(std::max(n, 1000.0) / 2000.0, 0.18); },
               .fill_factor = 2.0,
               .time_step = [](const DerivedParameters& d) { return d.darcy_time_step; },
               .fixed_step_key = nullptr},
      .check_case = check_anisotropy,
      .seed_for_check = seed_for_check,
      .print_stepping = print_stepping,
      .print_capillary = nullptr,  // capillary.method is the weakly compressible solver's
      .divergence_advice = divergence_advice,
      .make = [](const Case& c) -> std::unique_ptr<FillSolver> { return std::make_unique<DarcySolver>(c); },
  };
  return entry;
}

}  // namespace lcmsph
