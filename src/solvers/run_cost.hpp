#pragma once
// What a run will cost before it starts: particles, steps, memory, wall time and output volume,
// estimated from the case alone (no seeding: a case of 10^9 particles must be refused before it
// allocates them), and the refusals of `lcmsph check` and `lcmsph run` for a case beyond the machine
// (overridden by --force). Estimates, within a factor of about three: the per-particle memory and the
// throughput of each solver (its SolverCost in solvers/solver_registry) were measured on the 2-core
// reference machine (docs/reliability.md).
#include <string>
#include <vector>

#include "case/case.hpp"
#include "solvers/derived_parameters.hpp"

namespace lcmsph {

struct RunCost {
  double particles = 0.0;        // cavity lattice + walls + gate buffers
  double simulated_time = 0.0;   // s: the end time, or, for a solver that stops when full, its fill_factor fill estimates
  double steps = 0.0;
  double particle_steps = 0.0;
  double memory_bytes = 0.0;     // peak
  double wall_seconds = 0.0;     // at the reference throughput on 2 cores
  double output_bytes = 0.0;     // time series rows and snapshots
};

RunCost estimate_run_cost(const Case& c, const DerivedParameters& d);

struct CostRefusal {
  std::string key;      // the case key that sets the cost ("sph.spacing", "simulation.end_time", ...)
  std::string message;  // what it would cost and what this machine has
};

// The reasons to refuse the run: memory beyond 80 % of `memory_available` bytes, more than a week
// of wall time, an end time beyond 1000 fill-time estimates, output beyond `disk_available` bytes
// (<= 0: not checked).
std::vector<CostRefusal> cost_refusals(const Case& c, const DerivedParameters& d, const RunCost& cost,
                                       double memory_available, double disk_available);

// This machine's physical memory, bytes; the free space of the file system holding `path` (or its
// nearest existing parent), bytes, or -1 when unknown.
double physical_memory_bytes();
double free_disk_bytes(const std::string& path);

// "1.2 GB", "340 MB", "3.5 days", "2 h 10 min", ...
std::string human_bytes(double bytes);
std::string human_duration(double seconds);

}  // namespace lcmsph
