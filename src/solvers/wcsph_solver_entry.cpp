// The weakly compressible solver's entry in the solver registry (solvers/solver_registry.hpp).
#include <fmt/format.h>

#include "solvers/solver_registry.hpp"
#include "solvers/wcsph_solver.hpp"

namespace lcmsph {

namespace {

// It seeds its own walls and gate buffers: count what it will run with.
SeededParticles seed_for_check(const Case& c) {
  const WcsphSolver solver(c);  // runs nothing
  SeededParticles s{solver.derived()};
  for (ParticleKind k : solver.particles().kind) (k == ParticleKind::wall ? s.walls : s.gate_buffer) += 1;
  return s;
}

void print_stepping(const Case& c, const DerivedParameters& d) {
  fmt::print("  sound speed c_s    {:.4g} m/s ({})\n", d.model.sound_speed, d.sound_speed_source);
  fmt::print("  time step dt       {:.4g} s (limited by {}); Darcy relaxation time {:.3g} s\n", d.time_step,
             d.time_step_limit, d.darcy_relaxation_time);
  fmt::print("  steps to end time  {} (end time {:.4g} s)\n", d.steps_to_end, c.simulation.end_time);
}

void print_capillary(const Case& c, const DerivedParameters& d) {
  if (d.model.capillary_pressure == 0.0) return;
  if (c.capillary.method == CapillaryMethod::background)
    fmt::print("  capillary method   background: solver pressure measured from p_c, no CSF force needed\n");
  else
    fmt::print("  capillary method   csf: CSF force 2 p_c n at the front, resin in tension by {:.4g} Pa\n",
               d.model.capillary_pressure);
}

std::string divergence_advice(const Case&, const FillSolver& solver, const std::string& problem) {
  return fmt::format("{}: the run went unstable; raise sph.sound_speed (now {:.4g} m/s), lower sph.time_step (now "
                     "{:.4g} s) or sph.cfl, or refine sph.spacing",
                     problem, solver.derived().model.sound_speed, solver.time_step());
}

}  // namespace

const SolverEntry& wcsph_solver_entry() {
  static const SolverEntry entry{
      .kind = SolverKind::wcsph,
      .description = "wcsph (weakly compressible SPH)",
      .gates = {.pressure = false, .hole = false,
                .limits = "the weakly compressible solver has constant-velocity gates on the outline only"},
      // Neighbour lists with a skin and no matrix; measured throughput on two threads since the fused
      // pair passes (docs/performance.md): 5.0-5.3e6 on the full block, 6.8e6 over case 1 to 0.3 s.
      .cost = {.bytes_per_particle = 2048.0, .seconds_per_particle_step = [](double) { return 1.0 / 5.0e6; },
               .fill_factor = 0.0,
               .time_step = [](const DerivedParameters& d) { return d.time_step; },
               .fixed_step_key = [](const Case& c) -> const char* { return c.sph.time_step ? "sph.time_step" : nullptr; }},
      .check_case = nullptr,
      .seed_for_check = seed_for_check,
      .print_stepping = print_stepping,
      .print_capillary = print_capillary,
      .divergence_advice = divergence_advice,
      .make = [](const Case& c) -> std::unique_ptr<FillSolver> { return std::make_unique<WcsphSolver>(c); },
  };
  return entry;
}

}  // namespace lcmsph
