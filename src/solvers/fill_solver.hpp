#pragma once
// What the simulation loop (run_simulation) and the observers see of a solver: a state that advances
// one step at a time and reports its diagnostics. The weakly compressible solver (wcsph_solver) and the
// Darcy-projection solver (darcy_solver) both implement it; make_fill_solver() picks one from the case.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "boundary/gate_schedule.hpp"
#include "boundary/trapped_air.hpp"
#include "case/case.hpp"
#include "geometry/mold.hpp"
#include "solvers/derived_parameters.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

class StateWriter;
class StateReader;

struct FlowDiagnostics {
  double time = 0.0;
  double filled_fraction = 0.0;      // wetted preform area (sum of particle volumes) / cavity area
  double resin_volume = 0.0;         // m^2 per unit depth
  double front_xmin = 0.0, front_xmax = 0.0, front_ymin = 0.0, front_ymax = 0.0;  // extent incl. dx/2
  double max_density_variation = 0.0;  // max |rho - rho0| / rho0 over the resin (0: incompressible)
  double max_speed = 0.0;
  std::vector<double> gate_pressures;  // Pa relative to ambient, one per gate
  std::vector<double> gate_flow_rates; // m^2/s: resin volume per unit depth and time through each gate
  double injected_volume = 0.0;        // m^2: sum of m/rho of the particles that crossed a gate line
  double vented_volume = 0.0;
  std::size_t resin_particles = 0, total_particles = 0, leaked_particles = 0;
  Vec2 last_leak{0.0, 0.0};          // where the last leaked particle was found
  // Mass balance, kg per unit depth: initial + injected = resin + vented + leaked, exactly (particles
  // carry their mass; only the gates add resin and only the vents and the leak check remove it).
  double initial_resin_mass = 0.0, injected_mass = 0.0, resin_mass = 0.0, vented_mass = 0.0, leaked_mass = 0.0;
  // (initial + injected - resin - vented - leaked) / (initial + injected); 0 before any resin.
  double mass_balance_error() const {
    const double in = initial_resin_mass + injected_mass;
    return in > 0.0 ? (in - resin_mass - vented_mass - leaked_mass) / in : 0.0;
  }
};

class FillSolver {
 public:
  virtual ~FillSolver() = default;

  virtual void step() = 0;
  // NaN, a density variation beyond `limit` (compressible solvers), a failed pressure solve: the
  // reason; empty when the state is sound.
  virtual std::string check_health(double density_limit) const = 0;

  virtual double time() const = 0;
  virtual long long steps() const = 0;
  virtual double time_step() const = 0;      // of the last step
  virtual const Particles& particles() const = 0;
  virtual const Mold& mold() const = 0;
  virtual const DerivedParameters& derived() const = 0;
  virtual FlowDiagnostics diagnostics() const = 0;
  virtual double filled_fraction() const = 0;  // the cheap part of diagnostics(), for every step
  // Added to the particles' pressures for output (the solver's pressure datum; 0 for gauge pressures).
  virtual double output_pressure_datum() const = 0;
  // The gates' states for the coming steps (one per gate, boundary/gate_schedule): open or closed and
  // the drive's value. Without a call every gate stays open at its constant drive.
  virtual void set_gates(const std::vector<GateState>& states) = 0;
  // The air trapped in dry spots and its pressure (off when the case lets it escape).
  virtual const TrappedAir& trapped_air() const = 0;
  // Solver-specific numbers for summary.json (an object).
  virtual nlohmann::json summary_json() const = 0;

  // Checkpoints, and the last good state a diverged run goes back to: everything the coming steps
  // depend on. load_state, on a solver built from the same
  // case, makes it continue bit for bit as the one that saved it would have (solvers/*_state.cpp).
  // load_state throws CheckpointError on a state of another layout or another case's sizes.
  virtual void save_state(StateWriter& out) const = 0;
  virtual void load_state(StateReader& in) = 0;
};

// The resin's part of FlowDiagnostics, which both solvers share: particle count, volume, extent (the
// centres +- spacing / 2; NaN without resin), largest speed and density variation, filled fraction.
// The solver adds its time, gates and totals.
FlowDiagnostics resin_diagnostics(const Particles& particles, double spacing, double rest_density, double cavity_area);

// "wcsph" or "darcy" (simulation.solver).
std::unique_ptr<FillSolver> make_fill_solver(const Case& c);

}  // namespace lcmsph
