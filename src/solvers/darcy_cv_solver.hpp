#pragma once
// The fixed-particle Darcy solver (simulation.solver = "darcy_cv"): the Darcy limit of the Darcy
// projection (darcy_solver.hpp), with the particles held on the lattice they are seeded on and the resin
// carried by a fill fraction f in [0, 1] per cavity node, as the finite-element/control-volume codes
// of mold filling (PAM-RTM, LIMS) carry it per control volume. Each step solves
// div(k (grad p - rho g)) = 0 over the filled nodes (f = 1) with the same SPH Laplacian and boundary
// particles as the Darcy projection (physics/darcy_pressure_system): p = p_c (plus a dry spot's air) on
// the nodes not yet full, 0 on the nodes behind an open vent, the gates' columns (boundary/darcy_gates)
// behind the gate lines, walls as the preform mirrored. The flux that leaves the filled nodes fills the
// nodes of the front, f += dt Q / (eps dx^2), and a node that reaches 1 joins the pressure domain.
// Why: nothing moves, so the neighbour lists and the pairs' conductances are built once; the step needs
// no ghosts, no sort, no shifting and no density correction (the particles cannot disorder); the
// pressure of the last step is a close first guess (the operator no longer changes under it); and the
// step follows only the front, dt = C h / |v|front, with no limit from the interior's speed.
#include <memory>
#include <string>
#include <vector>

#include "boundary/darcy_gates.hpp"
#include "common/phase_timer.hpp"
#include "physics/darcy_pressure_system.hpp"
#include "physics/pair_pressure_system.hpp"
#include "physics/particle_preform.hpp"
#include "solvers/front_share.hpp"
#include "solvers/linear_solver.hpp"
#include "solvers/solver_core.hpp"
#include "solvers/solver_registry.hpp"
#include "sph/air_lattice.hpp"
#include "sph/neighbour_search.hpp"

namespace lcmsph {

inline constexpr std::int32_t kCavityNodeTag = -3;  // tag of a cavity node (kind resin once it holds some)
inline constexpr double kFullNode = 1.0 - 1e-9;      // a cavity node this full joins the pressure domain

class DarcyCvSolver final : public SolverCore {
 public:
  explicit DarcyCvSolver(const Case& c);

  void step() override;
  std::string check_health(double density_limit) const override;
  FlowDiagnostics diagnostics() const override;
  double output_pressure_datum() const override { return 0.0; }  // gauge pressures
  nlohmann::json summary_json() const override;
  void set_gates(const std::vector<GateState>& states) override;
  void serialise(StateArchive& a) override;

  const DarcyGates& gates() const { return gates_; }
  const LinearSolveReport& last_solve() const { return last_solve_; }
  // Per particle: the fill fraction of a cavity node (0 for every other particle).
  const std::vector<double>& fill() const { return fill_; }

 private:
  // Neighbour lists, preform and conductances of the fixed particles (again after a vent closes).
  void build_operator();
  void sort_by_lattice_row();
  void find_vent_mirrors();
  // Kind and mass of the cavity nodes from fill_, the air lattice and (when asked) the trapped air.
  void show_fill(bool update_trapped_air = true);
  void assign_roles();
  void tie_dry_nodes_to_trapped_air();
  int body_near(std::size_t i) const;
  void solve_pressure();
  void fill_front();  // the front's fluxes, the step length, the fill, the vents' outflow
  void mark_front_nodes();
  void share_flux_to_the_front();
  double front_inflows();
  void vent_and_inject();
  double pair_flux(std::size_t from, std::uint32_t k, std::size_t to) const;  // Q of list entry k
  bool dry(std::size_t i) const { return particles_.tag[i] == kCavityNodeTag && !filled_[i]; }
  bool is_ambient_node(std::size_t i) const { return particles_.kind[i] == ParticleKind::air && particles_.tag[i] >= 0; }
  double time_step(double fastest_fill_rate) const;
  void spill_overfill();
  void darcy_velocities_from_pressure();
  bool wet(std::size_t i) const;  // takes part in the pressure solve as conducting preform
  void vent_closed(std::size_t vent, const Mold& open) override;
  void vents_restored() override;

  DarcyGates gates_;
  std::vector<DarcyGates::GatePreform> gate_preform_;
  std::vector<Tensor2> region_directional_;
  AirLattice air_;
  NeighbourLists lists_;
  PairConductances conductance_;
  ParticlePreformFields preform_fields_;
  std::vector<double> fill_, inflow_;  // per particle
  std::vector<std::uint8_t> at_front_;
  FrontShares front_;  // see fill_front
  std::vector<double> pressure_gradient_;  // |grad p| of the last step at the nodes holding resin
  std::vector<std::uint8_t> filled_;   // per particle: a cavity node with f = 1
  // Each ambient node behind a vent with a cavity node at its mirror image across the vent line: the
  // two, and the ratio of their depths, s_ambient / s_mirror (a list: per particle it was 12 bytes a
  // node for the few behind the vents).
  struct VentMirror {
    std::uint32_t ambient, mirror;
    double ratio;
  };
  std::vector<VentMirror> vent_mirrors_;
  std::vector<int> body_unknown_;
  std::size_t first_body_unknown_ = 0;  // this step's unknowns from here on are bodies of trapped air
  PressureRoles roles_;
  PairPressureSystem system_;
  Eigen::VectorXd rhs_, solution_;
  std::vector<int> unknown_id_;  // per unknown: its id for PressureLinearSolver::solve_continued
  std::unique_ptr<PressureLinearSolver> linear_;
  LinearSolveReport last_solve_;
  PhaseTimes phase_times_;
  std::optional<double> max_time_step_;
  double courant_ = 0.25, end_time_ = 0.0, cell_area_ = 0.0;
  bool scheduled_gates_ = false;
  long long solves_ = 0, iterations_ = 0;
  std::string failure_;
};

const SolverEntry& darcy_cv_solver_entry();

}  // namespace lcmsph
