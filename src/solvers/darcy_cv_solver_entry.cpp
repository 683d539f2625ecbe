// The fixed-particle Darcy solver's entry in the solver registry (solvers/solver_registry.hpp): the Darcy
// projection's checks and seeding (the same walls, buffers and lattice), its own step and costs.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "solvers/darcy_cv_solver.hpp"
#include "solvers/darcy_solver.hpp"

namespace lcmsph {

namespace {

// The front moves at most darcy.courant h per step: at the start at about U, over a fill across the
// flow length L in about 1.2 L / (C h) steps.
void print_stepping(const Case& c, const DerivedParameters& d) {
  const double courant_h = c.darcy.courant * d.model.smoothing_length;
  const double step = courant_h / std::max(d.max_gate_velocity, 1e-300);
  const double dt = c.darcy.max_time_step ? std::min(step, *c.darcy.max_time_step) : step;
  fmt::print("  time step dt       about {:.4g} s at the start (darcy.courant h / U{}); the solver follows the "
             "front's speed\n", dt, c.darcy.max_time_step ? ", at most darcy.max_time_step" : "");
  fmt::print("  steps              about {:.3g} over a fill (1.2 L / (darcy.courant h), L = {:.4g} m); the run stops "
             "when the mold is full or at the end time, {:.4g} s\n", 1.2 * d.flow_length / courant_h, d.flow_length,
             c.simulation.end_time);
}

}  // namespace

const SolverEntry& darcy_cv_solver_entry() {
  static const SolverEntry entry = [] {
    SolverEntry e = darcy_solver_entry();
    e.kind = SolverKind::darcy_cv;
    e.description = "darcy_cv (Darcy on fixed particles: a fill fraction per node, one pressure solve per step)";
    // Every node is a particle from the start. Measured (docs/performance.md): 0.48 us per node-step at
    // 3,300 nodes, 0.65 at 42,000 and 0.67 at 130,000; peak memory 133 MB at 130,000 nodes and 485 MB
    // at 510,000 (0.95 kB each).
    e.cost.fixed_particles = true;
    e.cost.bytes_per_particle = 1000.0;
    e.cost.seconds_per_particle_step = [](double n) { return 0.48e-6 * std::pow(std::max(n, 1000.0) / 3300.0, 0.09); };
    // The front moves C h a step at its fastest and crosses the flow length L over the fill: about
    // 1.2 L / (C h) steps (case 1: 144 at 1 mm, 1.3 L / (C h); the panel at 2 mm: 1,346, 1.0), a fill
    // lasting about fill_factor times its lower bound.
    e.cost.time_step = [](const DerivedParameters& d) {
      const double courant_h = d.darcy_time_step * (d.has_pressure_gates ? 1.0 : 0.5) * d.max_gate_velocity;
      const double fill = darcy_solver_entry().cost.fill_factor * d.fill_time_lower_bound;
      return d.flow_length > 0.0 && std::isfinite(fill) && fill > 0.0 ? courant_h * fill / (1.2 * d.flow_length)
                                                                       : d.darcy_time_step;
    };
    e.print_stepping = print_stepping;
    e.make = [](const Case& c) -> std::unique_ptr<FillSolver> { return std::make_unique<DarcyCvSolver>(c); };
    return e;
  }();
  return entry;
}

}  // namespace lcmsph
