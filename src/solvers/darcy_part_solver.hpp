#pragma once
// The fixed-particle Darcy solver (darcy_cv_solver.hpp) on a 3D part read from a CAD file
// (simulation.dimension = 3): the same model and the same step on the part's cubic lattice. The cavity
// nodes carry a fill fraction; each step solves div(k grad p) = 0 over the filled nodes with the SPH
// Laplacian of physics/part_laplacian (the 2D one's pairs and normalisation in 3D), p = p_c at the
// nodes not yet full, the gates' buffers behind their surfaces, 0 behind the vents, the walls as the
// preform mirrored; the flux out of the filled nodes fills the front, f += dt Q / (eps dx^3).
// The boundary conditions in 3D:
// - a gate's buffer continues the field behind its surface with the gate's normal gradient
//   G = Q / (A k_n) (the flux of the last step, or eps U A for a velocity gate): linearly behind a face,
//   p = P + s G at depth s; as 1/r inside a port, p = P + G r0 (r0 / r - 1), the field of a point source
//   in 3D (2D's continues as r0 ln(r0 / r));
// - a velocity gate's buffer is in columns normal to its surface, each one unknown pressure with its
//   share of the flux eps U A the source (a port is one column); a pressure gate's buffer is known;
// - a vent's ambient nodes hold p = 0, or, once the resin is at their mirror image across the vent's
//   surface, that node's pressure with its sign turned, scaled by the depths (as in 2D).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "boundary/gate_schedule.hpp"
#include "boundary/vent_outflow.hpp"
#include "case/case.hpp"
#include "common/phase_timer.hpp"
#include "geometry/part_boundary.hpp"
#include "geometry/part_openings.hpp"
#include "geometry/part_seeding.hpp"
#include "output/part_run_output.hpp"
#include "physics/darcy_pressure_system.hpp"
#include "physics/pair_pressure_system.hpp"
#include "physics/part_laplacian.hpp"
#include "solvers/front_share.hpp"
#include "solvers/linear_solver.hpp"
#include "sph/kernel.hpp"
#include "sph/lattice_neighbours.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

class DarcyPartSolver {
 public:
  // Reads, checks and seeds c.mold.file (throws PartError).
  explicit DarcyPartSolver(const Case& c);
  // On a part seeded already (the tests' surfaces built in code).
  DarcyPartSolver(const Case& c, SeededPart part);

  void step();
  double time() const { return time_; }
  long long steps() const { return steps_; }
  double time_step() const { return dt_; }
  const Particles& particles() const { return particles_; }
  const std::vector<LatticeIndex>& nodes() const { return nodes_; }
  const SeededPart& part() const { return part_; }
  const PartOpenings& openings() const { return openings_; }
  // Per particle: the fill fraction of a cavity node (0 for every other particle).
  const std::vector<double>& fill() const { return fill_; }
  double spacing() const { return dx_; }
  double cavity_volume() const { return cavity_volume_; }       // m^3: cavity nodes x dx^3
  double resin_volume() const;                                   // m^3, summed in storage order
  double filled_fraction() const { return resin_volume() / cavity_volume_; }
  double injected_volume() const { return injected_volume_; }   // m^3 of the part filled by the gates
  double vented_volume() const { return vented_volume_; }       // m^3 of it that left through the vents
  // Per gate: its pressure (Pa) and flux (m^3/s of resin) in the last step.
  const std::vector<double>& gate_pressures() const { return gate_pressure_; }
  const std::vector<double>& gate_flow_rates() const { return gate_flux_; }
  void set_gates(const std::vector<GateState>& states);
  // Vent `vent` (the case's order) is clamped shut now: its ambient nodes are walls from the next step.
  void close_vent(std::size_t vent);
  // Per vent: what left through it (m^3 of the part's volume), when resin first did, when it closed.
  const std::vector<VentRecord>& vent_records() const { return vent_records_; }
  PartDiagnostics diagnostics() const;
  // The cavity node nearest to p among the 27 round its lattice cell; nullopt outside the part.
  std::optional<std::uint32_t> cavity_node_near(Vec3 p) const;
  // Per [[sensor]], in the case's order: the cavity node it reads.
  const std::vector<std::uint32_t>& sensor_nodes() const { return sensor_nodes_; }
  static constexpr std::int32_t kCavityTag = -3;  // tag of a cavity node (kind resin once it holds some)
  // Non-finite values or a failed pressure solve: the reason; empty when sound.
  std::string check_health() const;
  const LinearSolveReport& last_solve() const { return last_solve_; }
  const PhaseTimes& phase_times() const { return phase_times_; }
  long long pressure_solves() const { return solves_; }
  long long linear_iterations() const { return iterations_; }
  std::string linear_solver_name() const { return linear_->name(); }

 private:
  void seed(const std::vector<BoundaryNode>& boundary);
  void build_operator();
  void build_gate_columns();
  void cut_pairs_outside_gates();
  void find_vent_mirrors();
  void assign_roles();
  double continuation(std::size_t gate, std::size_t i) const;
  Vec3 upstream_gradient(std::size_t i) const;
  void continue_front_pressures();  // the buffer's pressure above its gate's
  void solve_pressure();
  void fill_front();
  void mark_front_nodes();
  void share_flux_to_the_front();
  double front_inflows();
  void vent_and_inject();
  void spill_overfill();
  void darcy_velocities_from_pressure();
  double pair_flux(std::size_t from, std::uint32_t k, std::size_t to) const {
    return conductance_[k] * (particles_.p[from] - particles_.p[to]);
  }
  bool cavity(std::size_t i) const { return particles_.tag[i] == kCavityTag; }
  bool dry(std::size_t i) const { return cavity(i) && !filled_[i]; }
  // Takes the front's flux: a dry node, or a wall mirroring one (whose inflow is its image's).
  bool takes_inflow(std::size_t i) const { return dry(i) || dry_wall_[i]; }
  bool ambient(std::size_t i) const { return particles_.kind[i] == ParticleKind::air && particles_.tag[i] >= 0; }
  bool wet(std::size_t i) const;  // conducts in the pressure solve: filled, a buffer, a wall taking part
  // |offset|^2 in spacings of list entry k of i (the lattice's integer offsets)
  int offset_squared(std::size_t i, std::size_t j) const {
    const LatticeIndex& a = nodes_[i];
    const LatticeIndex& b = nodes_[j];
    const int di = b[0] - a[0], dj = b[1] - a[1], dk = b[2] - a[2];
    return di * di + dj * dj + dk * dk;
  }

  SeededPart part_;
  PartOpenings openings_;
  std::vector<GateSpec> gate_specs_;
  double dx_ = 0.0, eps_ = 0.0, front_pressure_ = 0.0, courant_ = 0.25, end_time_ = 0.0;
  std::optional<double> max_time_step_;
  Kernel kernel_;
  PartConductivity conductivity_;
  Tensor3 mobility_tensor_;  // K / mu
  Particles particles_;
  std::vector<LatticeIndex> nodes_;  // per particle
  std::vector<float> depth_;         // per particle: a buffer's or ambient node's depth behind its surface, m
  std::vector<Vec3> inward_;         // per particle: ... and its unit direction towards the part
  NeighbourLists lists_;
  std::vector<float> conductance_;
  std::vector<double> fill_, inflow_;
  std::vector<Vec3> pressure_gradient_;  // grad p of the last step at the nodes holding resin
  std::vector<std::uint8_t> filled_, at_front_;
  FrontShares front_;
  struct VentMirror {
    std::uint32_t ambient, mirror;
    double ratio;
  };
  std::vector<VentMirror> vent_mirrors_;
  std::vector<VentRecord> vent_records_;
  std::vector<std::uint32_t> sensor_nodes_;
  // Per particle: a wall's mirror image across the part's surface, the cavity node there (-1: none).
  std::vector<std::int32_t> wall_mirror_;
  std::vector<std::uint8_t> dry_wall_;  // per particle: a wall whose image is not full (see assign_roles)
  std::vector<GateState> gate_state_;
  std::vector<double> gate_pressure_, gate_flux_;
  // A velocity gate's columns (build_gate_columns): per particle its column (-1: none), per column its
  // gate, unknown and pressure, per gate its number of columns.
  std::vector<std::int32_t> column_of_;
  std::vector<std::uint32_t> column_gate_;
  std::vector<int> column_unknown_;
  std::vector<double> column_pressure_;
  std::vector<std::size_t> gate_columns_;
  PressureRoles roles_;
  PairPressureSystem system_;
  Eigen::VectorXd rhs_, solution_;
  std::vector<int> unknown_id_;
  std::unique_ptr<PressureLinearSolver> linear_;
  LinearSolveReport last_solve_;
  PhaseTimes phase_times_;
  double cavity_volume_ = 0.0, injected_volume_ = 0.0, vented_volume_ = 0.0;
  double dt_ = 0.0, time_ = 0.0;
  long long steps_ = 0, solves_ = 0, iterations_ = 0;
  bool scheduled_gates_ = false;
  double max_gate_velocity_ = 0.0, rest_density_ = 0.0;
  std::string failure_;
};

}  // namespace lcmsph
