#pragma once
// What the simulation loop (run_simulation) sees of a solver: a state that advances one step at a time,
// checks its health, takes the gates' schedule and goes into checkpoints; the observers see only its
// RunView (output/run_view.hpp). The weakly compressible solver (wcsph_solver) and the
// Darcy-projection solver (darcy_solver) both implement it; make_fill_solver() (solver_registry) builds the
// case's.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "boundary/gate_schedule.hpp"
#include "case/case.hpp"
#include "geometry/mold.hpp"
#include "output/run_view.hpp"
#include "solvers/derived_parameters.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

class StateArchive;

class FillSolver : public RunView {
 public:
  virtual void step() = 0;
  // NaN, a density variation beyond `limit` (compressible solvers), a failed pressure solve: the
  // reason; empty when the state is sound.
  virtual std::string check_health(double density_limit) const = 0;

  virtual const DerivedParameters& derived() const = 0;
  const ModelParameters& model() const final { return derived().model; }
  double kernel_support() const final { return derived().support; }
  virtual double filled_fraction() const = 0;  // the cheap part of diagnostics(), for every step
  // The gates' states for the coming steps (one per gate, boundary/gate_schedule): open or closed and
  // the drive's value. Without a call every gate stays open at its constant drive.
  virtual void set_gates(const std::vector<GateState>& states) = 0;
  // Vent `vent` (the case's order) is clamped shut now and is a wall from the next step on.
  virtual void close_vent(std::size_t vent) = 0;
  // Solver-specific numbers for summary.json (an object).
  virtual nlohmann::json summary_json() const = 0;

  // Checkpoints, and the last good state a diverged run goes back to: everything the coming steps
  // depend on, written or read back (solvers/*_state.cpp). Read by a solver built from the same case,
  // it continues bit for bit as the one that wrote it would have; a state of another layout or another
  // case's sizes throws CheckpointError.
  virtual void serialise(StateArchive& a) = 0;
};

// The resin's part of FlowDiagnostics, which both solvers share: particle count, volume, extent (the
// centres +- spacing / 2; NaN without resin), largest speed and density variation, filled fraction.
// The solver adds its time, gates and totals.
FlowDiagnostics resin_diagnostics(const Particles& particles, double spacing, double rest_density, double cavity_area);

}  // namespace lcmsph
