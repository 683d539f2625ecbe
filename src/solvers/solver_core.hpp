#pragma once
// What both solvers hold and answer alike: the mold, the derived numbers, the kernel, the preform per
// particle and each region's front pressure (built first from the case), the particles, time and step,
// the trapped air, and the resin that came in and went out. The solvers add their own state and steps.
#include <vector>

#include "boundary/vent_outflow.hpp"
#include "case/case.hpp"
#include "geometry/mold.hpp"
#include "physics/particle_preform.hpp"
#include "physics/trapped_air.hpp"
#include "solvers/derived_parameters.hpp"
#include "solvers/fill_solver.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

// The resin that came in and went out, for the mass balance of FlowDiagnostics.
struct ResinTotals {
  double initial_mass = 0.0;     // kg per unit depth: resin in the mold at the start
  double injected_volume = 0.0;  // m^2: sum of m/rho of the particles that crossed a gate line
  double injected_mass = 0.0;    // kg per unit depth
  OutflowTotals outflow;         // vented and leaked
  void inject(double volume, double mass) {
    injected_volume += volume;
    injected_mass += mass;
  }
};

class SolverCore : public FillSolver {
 public:
  double time() const final { return time_; }
  long long steps() const final { return steps_; }
  double time_step() const final { return dt_; }
  const Particles& particles() const final { return particles_; }
  const Mold& mold() const final { return mold_; }
  const DerivedParameters& derived() const final { return derived_; }
  const TrappedAir& trapped_air() const final { return trapped_air_; }
  // Resin volume over the cavity area, summed in storage order (a parallel sum would add in an order
  // that depends on the thread count, and the fill's end, and every output, would then too).
  // With a vent buffer, the volume straddling the vent lines counts by its share inside (vent_straddle).
  double filled_fraction() const final;
  const std::vector<VentRecord>& vent_records() const final { return vent_records_; }
  void close_vent(std::size_t vent) final;

 protected:
  explicit SolverCore(const Case& c);

  // The solver's part of closing vent `vent`: its walls, and what it built from the open vent. `open`:
  // the mold as it was.
  virtual void vent_closed(std::size_t vent, const Mold& open) = 0;
  // After a checkpoint is read: what the solver builds from the mold, for the vents closed by then
  // (their walls are among the particles read).
  virtual void vents_restored() = 0;
  // The vents' records; reading, closes the vents they say are closed (then vents_restored()).
  void serialise_vents(StateArchive& a);

  // The resin's part (resin_diagnostics) and the totals; the solver adds its time, gates and density.
  FlowDiagnostics resin_and_totals() const;

  Mold mold_;
  DerivedParameters derived_;
  Kernel kernel_;
  ParticlePreform preform_;
  // Per region (the bulk, then each zone): p_c at a front there (capillary "auto" gives each region its
  // own, from its K and eps); empty when every region has the bulk's.
  std::vector<double> region_front_pressure_;
  bool porosity_varies_ = false;  // a zone's porosity differs from the bulk's
  Particles particles_;
  TrappedAir trapped_air_;
  double dt_ = 0.0, time_ = 0.0;
  long long steps_ = 0;
  ResinTotals totals_;
  std::vector<VentRecord> vent_records_;
  bool vent_buffer_ = false;  // resin beyond a vent line lives on as outlet particles (the WCSPH solver)
};

}  // namespace lcmsph
