#pragma once
// What the observers of a run (time series, snapshots, fill-time map, sensors, dry spots, summary) see
// of the simulation: its state, read-only. The solvers implement it (solvers/fill_solver.hpp); the
// observers need nothing else of them.
#include <vector>

#include "boundary/vent_outflow.hpp"
#include "geometry/mold.hpp"
#include "output/flow_diagnostics.hpp"
#include "physics/model_parameters.hpp"
#include "physics/trapped_air.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

class RunView {
 public:
  virtual ~RunView() = default;

  virtual double time() const = 0;
  virtual long long steps() const = 0;
  virtual double time_step() const = 0;  // of the last step
  virtual const Particles& particles() const = 0;
  virtual const Mold& mold() const = 0;
  virtual const ModelParameters& model() const = 0;  // spacing, sound speed, ...
  virtual double kernel_support() const = 0;         // 2h, m
  virtual FlowDiagnostics diagnostics() const = 0;
  // Added to the particles' pressures for output (the solver's pressure datum; 0 for gauge pressures).
  virtual double output_pressure_datum() const = 0;
  // The air trapped in dry spots and its pressure (off when the case lets it escape).
  virtual const TrappedAir& trapped_air() const = 0;
  // Per vent, in the case's order: what left through it, when resin reached it and when it closed.
  virtual const std::vector<VentRecord>& vent_records() const = 0;
};

}  // namespace lcmsph
