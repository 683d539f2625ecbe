#pragma once
// The paper's weakly compressible SPH solver (sections 2-4) as one object that owns its state: no
// globals, so several simulations can run in one process. One call to step() advances the
// predictor-corrector scheme of eqs. (15)-(17) by dt; everything else (outputs, stopping) is the caller's.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "boundary/air_lattice.hpp"
#include "boundary/gate_inflow.hpp"
#include "boundary/vent_outflow.hpp"
#include "case/case.hpp"
#include "geometry/mold.hpp"
#include "physics/flow_fields.hpp"
#include "solvers/derived_parameters.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

struct FlowDiagnostics {
  double time = 0.0;
  double filled_fraction = 0.0;      // sum of m/rho of the resin in the mold / cavity area
  double resin_volume = 0.0;         // m^2 per unit depth
  double front_xmin = 0.0, front_xmax = 0.0, front_ymin = 0.0, front_ymax = 0.0;  // extent incl. dx/2
  double max_density_variation = 0.0;  // max |rho - rho0| / rho0 over the resin
  double max_speed = 0.0;
  std::vector<double> gate_pressures;  // Pa, one per gate
  double injected_volume = 0.0;        // m^2: sum of m/rho of the particles that crossed a gate line
  double vented_volume = 0.0;
  std::size_t resin_particles = 0, total_particles = 0, leaked_particles = 0;
  Vec2 last_leak{0.0, 0.0};          // where the last leaked particle was found
};

class WcsphSolver {
 public:
  explicit WcsphSolver(const Case& c);

  void step();
  // NaN or a density variation beyond `limit`: returns the reason, empty when the state is sound.
  std::string check_health(double density_limit) const;

  double time() const { return time_; }
  long long steps() const { return steps_; }
  double time_step() const { return dt_; }
  const Particles& particles() const { return particles_; }
  const Mold& mold() const { return mold_; }
  const DerivedParameters& derived() const { return derived_; }
  const GateInflow& gates() const { return *inflow_; }
  FlowDiagnostics diagnostics() const;
  double filled_fraction() const;  // the cheap part of diagnostics(), for every step

  // Puts resin at rest on every cavity lattice node (a mold already full: benchmarks, and tests of
  // the steady state).
  void fill_cavity_with_resin();

  // Restores a state saved with particles() (the last good state after a divergence).
  void restore(const Particles& state, double time, long long steps);

 private:
  bool needs_air_lattice() const;
  void rebuild_neighbours();
  void evaluate_rates();  // accelerations and density rates of the current state into fields_
  void handle_inflow_outflow();

  Mold mold_;
  DerivedParameters derived_;
  Kernel kernel_;
  std::unique_ptr<GateInflow> inflow_;
  AirLattice air_;
  Particles particles_;  // walls first (never moved or removed), then gate buffer and resin
  std::vector<Vec2> wall_normals_;
  NeighbourLists lists_;
  PairKernels pair_kernels_;
  FlowFields fields_;
  OutflowTotals outflow_;
  std::vector<double> x0_, y0_, vx0_, vy0_, rho0_;  // state at the start of the step
  double dt_ = 0.0;
  double time_ = 0.0;
  long long steps_ = 0;
  double skin_ = 0.0;
  double shifting_coefficient_ = 0.0;  // A of particle_shifting.hpp; 0 switches shifting off
  double drift_since_rebuild_ = 0.0;  // upper bound of any particle's displacement since the lists were built
  bool lists_stale_ = true;
  double injected_volume_ = 0.0;
  double particle_volume_ = 0.0;  // dx^2
};

}  // namespace lcmsph
