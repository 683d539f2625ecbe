#pragma once
// The simulation loop on a 3D part (simulation.dimension = 3): steps the part's Darcy solver until the
// part is filled, the end time is reached, the state goes bad or the user interrupts, and writes the
// run's results (output/part_run_output: timeseries.csv with the 3D names, particles.pvd and its
// snapshots, fill_time.csv and .vtp, surface_fill_time.json, summary.json). No checkpoints yet.
#include "solvers/darcy_part_solver.hpp"
#include "solvers/run_simulation.hpp"

namespace lcmsph {

// Throws OutputError when a result cannot be written.
RunOutcome run_part_simulation(const Case& c, DarcyPartSolver& solver, const RunOptions& options);

}  // namespace lcmsph
