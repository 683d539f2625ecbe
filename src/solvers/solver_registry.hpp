#pragma once
// One entry per solver: what is decided about a solver before it exists or outside it. The case is
// checked against it after loading (which gates it accepts, its own checks), `lcmsph check` prints
// through it, the cost estimate reads its constants, the run loop asks it for advice when a run
// diverges, and its factory builds it. Adding a solver: a SolverKind and its name
// (case/solver_kind.hpp), its files with their entry, and one line in solver_registry.cpp.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "case/case.hpp"
#include "geometry/mold.hpp"
#include "solvers/derived_parameters.hpp"

namespace lcmsph {

class FillSolver;

// The kinds of gate beyond a constant-velocity segment of the outline.
struct GateSupport {
  bool pressure = false;  // pressure-driven gates
  bool hole = false;      // gates round a circle hole (a central port)
  // Why not, when it lacks one: the end of the error message ("the ... has constant-velocity gates on
  // the outline only").
  std::string_view limits;
};

// The constants of the cost estimate (solvers/run_cost), measured on the 2-core reference machine.
struct SolverCost {
  double bytes_per_particle = 0.0;         // peak resident memory per particle
  // Wall time per particle-step on 2 threads at this many particles (it grows with the size where a
  // linear solve dominates the step).
  double (*seconds_per_particle_step)(double particles) = nullptr;
  // > 0: the run stops when the mold is full, at about this many fill-time estimates; 0: it runs to the
  // end time.
  double fill_factor = 0.0;
  // Every cavity node is a particle from the start (the fixed-particle solver): a step costs the whole
  // mold's particles, however little resin there is.
  bool fixed_particles = false;
  double (*time_step)(const DerivedParameters& d) = nullptr;  // the step it will take, estimated
  // The key that fixes the step when the case gives it (the refusal of a case with too many steps then
  // names it), or null.
  const char* (*fixed_step_key)(const Case& c) = nullptr;
};

// What `lcmsph check` counts of the particles a solver seeds besides the resin.
struct SeededParticles {
  DerivedParameters derived;
  std::size_t walls = 0, gate_buffer = 0;
};

struct SolverEntry {
  SolverKind kind = SolverKind::wcsph;
  std::string_view description;  // `lcmsph check`'s "solver" line
  GateSupport gates;
  SolverCost cost;
  // Checks of a loaded case that only this solver makes (null: none).
  std::vector<GeometryProblem> (*check_case)(const Case& c) = nullptr;
  SeededParticles (*seed_for_check)(const Case& c) = nullptr;
  // `lcmsph check`'s lines on the time stepping, and on how the capillary jump enters (null: none).
  void (*print_stepping)(const Case& c, const DerivedParameters& d) = nullptr;
  void (*print_capillary)(const Case& c, const DerivedParameters& d) = nullptr;
  // The message of a run that went unstable: the problem and what to change.
  std::string (*divergence_advice)(const Case& c, const FillSolver& solver, const std::string& problem) = nullptr;
  std::unique_ptr<FillSolver> (*make)(const Case& c) = nullptr;
};

const SolverEntry& solver_entry(SolverKind kind);
const std::vector<const SolverEntry*>& solver_entries();  // in the order of kSolverNames

// The solver the case names, built.
std::unique_ptr<FillSolver> make_fill_solver(const Case& c);

}  // namespace lcmsph
