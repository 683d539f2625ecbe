#pragma once
// The Darcy-projection solver (simulation.solver = "darcy"): the filling of the Darcy limit, in which
// the resin's inertia and viscous shear are negligible against the preform's drag (Re << 1; the drag
// relaxes the velocity in rho K / (eps mu), tens of microseconds), so the pressure is quasi-static
// and incompressible: each step solves div(k (grad p - rho g)) = 0 over the resin with p = p_c at the
// front, 0 at vents, the gates' flux or pressure and no flux through walls, then moves the particles
// with v = -(k / eps)(grad p - rho g). No sound waves: the step is limited only by how far the front
// may move, dt = C h / |v|max, some thousand times the weakly compressible solver's.
// Units of the step: ghosts (boundary/darcy_ghosts), gate columns (boundary/darcy_gates), the pressure
// system (physics/darcy_pressure_system), the velocity (physics/darcy_velocity), the linear solver
// (solvers/linear_solver), particle shifting (physics/darcy_shifting).
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "sph/air_lattice.hpp"
#include "boundary/darcy_gates.hpp"
#include "physics/trapped_air.hpp"
#include "boundary/vent_outflow.hpp"
#include "physics/darcy_pressure_system.hpp"
#include "physics/particle_preform.hpp"
#include "solvers/solver_core.hpp"
#include "solvers/solver_registry.hpp"
#include "solvers/linear_solver.hpp"
#include "common/phase_timer.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"

namespace lcmsph {

class DarcySolver final : public SolverCore {
 public:
  explicit DarcySolver(const Case& c);

  void step() override;
  std::string check_health(double density_limit) const override;

  FlowDiagnostics diagnostics() const override;
  double output_pressure_datum() const override { return 0.0; }  // pressures are gauge (ambient = 0)
  nlohmann::json summary_json() const override;
  void set_gates(const std::vector<GateState>& states) override;
  void serialise(StateArchive& a) override;  // in darcy_solver_state.cpp

  const DarcyGates& gates() const { return gates_; }
  const LinearSolveReport& last_solve() const { return last_solve_; }

 private:
  void place_surface_ghosts();
  void find_pairs();
  void solve_velocities();
  // With the ghosts in place and the lists built; with_density_correction: the density correction's
  // potential too (same matrix), for correct_density after the move.
  void solve_pressure(bool with_density_correction);
  void compute_density_excess();
  void assign_roles();
  std::vector<int> number_gate_columns(std::size_t& unknowns);
  void set_buffer_role(std::size_t i, const std::vector<int>& column_unknown);
  // The lowest p_c of any front (the bulk's, or the lowest region's with capillary "auto" in zones).
  double lowest_front_pressure() const {
    return region_front_pressure_.empty() ? capillary_pressure_
                                     : *std::min_element(region_front_pressure_.begin(), region_front_pressure_.end());
  }
  void sort_by_lattice_row();
  void correct_density();
  double next_time_step(double interior_speed, double max_front_speed) const;
  void mark_front();  // at_front_: resin with the unwetted cavity in its support
  double front_speed() const;
  struct GateEnd {
    Vec2 at;
    double reach2;  // the square of the radius of the disc round it that next_time_step leaves out
  };
  std::vector<GateEnd> gate_ends_inside_edges() const;  // outline gates' ends not at a vertex
  double speed_away_from_gate_ends() const;  // the interior's speed that limits the step
  void move_particles(double dt);
  void handle_inflow_outflow();
  void vent_closed(std::size_t vent, const Mold& open) override;
  void vents_restored() override;
  void keep_resin_in_front_of_gates();
  void remove_push_into_gates(Vec2 x, double& dx, double& dy) const;
  // Trapped air (darcy_solver_trapped_air.cpp): the ghosts of a body of trapped air need lists (they
  // are tied to its unknown); no flux between two ghosts; one unknown per body with ghosts in the solve.
  bool is_trapped_ghost(std::size_t i) const;
  void cut_pairs_between_ghosts();
  void tie_ghosts_to_trapped_air(std::size_t& unknowns);
  // The preform at every particle (after a move, ghosts or a sort); resin gets the rest density of its
  // region, rho0 eps / eps_bulk, so that m / rho stays the area of mold it fills.
  void refresh_preform();

  std::vector<Tensor2> region_directional_;  // per region: B of directional_mobility (anisotropic cases)
  DarcyGates gates_;
  AirLattice air_;
  std::vector<int> body_unknown_;  // per body of trapped air: its unknown this step, or -1
  // (particles_: walls, gate buffers and resin, sorted by lattice row every step)
  NeighbourLists lists_;
  PairKernels pair_kernels_;
  ParticlePreformFields preform_fields_;
  std::vector<Tensor2> directional_;  // per particle B (empty when every region is isotropic)
  std::vector<Tensor2> shift_anisotropy_;  // per particle k / sqrt(det k) (empty when all are isotropic)
  std::vector<Tensor2> spacing_moment_;  // per particle (empty unless the porosity varies)
  bool scheduled_gates_ = false;  // some gate opens, closes or ramps (boundary/gate_schedule)
  PairConductances conductance_;
  std::vector<double> volume_;
  PressureRoles roles_;
  PressureMatrix matrix_;
  Eigen::VectorXd rhs_, solution_, density_excess_, density_potential_;
  std::vector<double> gradient_x_, gradient_y_, scratch_field_;
  std::unique_ptr<PressureLinearSolver> linear_;
  LinearSolveReport last_solve_;
  std::vector<std::uint8_t> stamp_, at_front_;
  std::vector<std::uint32_t> order_;  // scratch of sort_by_lattice_row
  std::vector<std::int64_t> order_key_;
  PhaseTimes phase_times_;
  double kappa_ = 1.0;
  double wall_pull_ = 0.0;  // 1.02 x first_row_wall_pull: the shift's guard against sinking into walls
  double lattice_density_ = 1.0;  // sum over the lattice of dx^2 W: sigma of resin at rest

  double capillary_pressure_ = 0.0;
  double courant_ = 0.25, shifting_ = 0.0, end_time_ = 0.0;
  std::vector<GateEnd> gate_ends_inside_edges_;  // where the flow's speed is singular (next_time_step)
  std::optional<double> max_time_step_;
  long long solves_ = 0, iterations_ = 0, density_iterations_ = 0;
  bool first_solve_ = true;
  std::string failure_;
};

// Its entry in the solver registry (darcy_solver_entry.cpp).
const SolverEntry& darcy_solver_entry();

}  // namespace lcmsph
