#pragma once
// The paper's weakly compressible SPH solver (sections 2-4) as one object that owns its state: no
// globals, so several simulations can run in one process. One call to step() advances the
// predictor-corrector scheme of eqs. (15)-(17) by dt; everything else (outputs, stopping) is the caller's.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sph/air_lattice.hpp"
#include "boundary/gate_inflow.hpp"
#include "physics/trapped_air.hpp"
#include "boundary/vent_outflow.hpp"
#include "case/case.hpp"
#include "geometry/mold.hpp"
#include "physics/flow_fields.hpp"
#include "physics/particle_preform.hpp"
#include "physics/smooth_preform.hpp"
#include "solvers/derived_parameters.hpp"
#include "solvers/solver_core.hpp"
#include "solvers/solver_registry.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

class WcsphSolver final : public SolverCore {
 public:
  explicit WcsphSolver(const Case& c);

  void step() override;
  // NaN or a density variation beyond `limit`: returns the reason, empty when the state is sound.
  std::string check_health(double density_limit) const override;

  const GateInflow& gates() const { return *inflow_; }
  FlowDiagnostics diagnostics() const override;
  double output_pressure_datum() const override { return derived_.model.pressure_datum; }
  nlohmann::json summary_json() const override;
  void set_gates(const std::vector<GateState>& states) override;

  // Puts resin at rest on every cavity lattice node (a mold already full: benchmarks, and tests of
  // the steady state).
  void fill_cavity_with_resin();

  void serialise(StateArchive& a) override;  // in wcsph_solver_state.cpp

 private:
  bool needs_air_lattice() const;
  void rebuild_neighbours();
  void build_lists();  // from rebuild_x_, rebuild_y_
  // Accelerations and density rates of the current state into fields_; inside a parallel region.
  void evaluate_rates();
  // Zoned or anisotropic preforms: each particle's region and its numbers into fields_ (walls keep
  // theirs), so that the terms read s = eps / eps_bulk, the resistance and the Forchheimer coefficient.
  void refresh_preform();
  void handle_inflow_outflow();
  void vent_closed(std::size_t vent, const Mold& open) override;  // in wcsph_solver_vents.cpp
  void vents_restored() override;
  // The walls' normals and preform regions, and the air lattice, from the mold and the walls as they are.
  void rebuild_wall_geometry();

  ParticlePreformFields preform_fields_;
  bool porous_ = false;  // zones or an anisotropic preform: per-particle preform in fields_
  SmoothPreform smooth_preform_;  // zoned preforms: the porosity and resistance the resin reads
  double density_diffusion_ = 0.0;  // delta h c_s of the density diffusion (0: off)
  DensityFilter density_filter_ = DensityFilter::off;  // physics/density_filter.hpp
  int density_filter_every_ = 30;                      // steps between two filterings
  bool front_force_ = false;  // a capillary force acts at the front (CSF): the filter spares its band
  double ordering_pressure_ = 0.0;  // p_b of the consistent pressure gradient (zoned porosity)
  bool consistent_gradient_ = false;  // zoned porosity, no capillary jump at the front
  std::unique_ptr<GateInflow> inflow_;
  AirLattice air_;
  bool trapped_air_wanted_ = false;  // the case models trapped air (the air lattice is then needed)
  // Per region: its front's p_c less the bulk's (capillary "auto" in zones); empty when all are 0.
  std::vector<double> zone_capillary_jump_;
  // (particles_: walls first, never moved or removed, then gate buffer and resin)
  std::vector<Vec2> wall_normals_;
  NeighbourLists lists_;
  PairKernels pair_kernels_;
  std::vector<std::uint32_t> resin_;  // the resin particles, found at the start of each evaluation
  FlowFields fields_;
  std::vector<double> x0_, y0_, vx0_, vy0_, rho0_;  // state at the start of the step
  double skin_ = 0.0;
  double shifting_coefficient_ = 0.0;  // A of particle_shifting.hpp; 0 switches shifting off
  std::vector<double> rebuild_x_, rebuild_y_;  // positions at the last rebuild of the lists
  double drift_since_rebuild_ = 0.0;  // upper bound of any particle's displacement since the lists were built
  bool lists_stale_ = true;
  double particle_volume_ = 0.0;  // dx^2
};

// Its entry in the solver registry (wcsph_solver_entry.cpp).
const SolverEntry& wcsph_solver_entry();

}  // namespace lcmsph
