#pragma once
// What both Darcy solvers do with a pressure solve's result: every particle's pressure from its unknown
// and known offset, each gate column's pressure from its unknown, the pressure gates' fluxes from the
// new field; the message of a solve that did not converge; and the step length from the front's speed.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "boundary/darcy_gates.hpp"
#include "common/vec2.hpp"
#include "physics/darcy_pressure_system.hpp"
#include "physics/trapped_air.hpp"
#include "solvers/linear_solver.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

void take_pressure_solution(Particles& particles, const PressureRoles& roles, const Eigen::VectorXd& solution,
                            const NeighbourLists& lists, const PairConductances& conductance, Vec2 rho_g,
                            DarcyGates& gates);

// What limits a Darcy step besides the speed each solver takes for it.
struct DarcyStepLimits {
  double courant_h = 0.0;                // darcy.courant h
  double scheduled_gate_speed = 0.0;     // half the fastest gate's velocity where gates open, close or ramp later, else 0
  std::optional<double> max_time_step;   // darcy.max_time_step
  double time = 0.0, end_time = 0.0;
};

// The step's length for the speed `speed` that the solver's rule gives and the front's speed
// `front_speed`: C h / speed (never slower than a gate schedule, so that a gate ramping up from rest is
// not stepped over to the end time; darcy.max_time_step, else 1 ms, while nothing moves); a body of
// trapped air's front moves at most 1 % of its depth a step (at rest the front's speed is the
// particles' noise, and C h a step would move it whatever the balance: a 1D strip's last centimetre of
// air, a 0.9 bar gate into a 0.1 bar vacuum, then swung by 4 % of its volume from step to step); at
// most darcy.max_time_step; landing on the end time instead of stepping past it.
double darcy_step_length(double speed, double front_speed, const TrappedAir& trapped_air, const DarcyStepLimits& limits);

// Empty when the solve converged; else the one-line reason, at simulated time `time`.
std::string unconverged_solve_message(const LinearSolveReport& report, double time);

}  // namespace lcmsph
