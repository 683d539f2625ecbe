#pragma once
// What both Darcy solvers do with a pressure solve's result: every particle's pressure from its unknown
// and known offset, each gate column's pressure from its unknown, the pressure gates' fluxes from the
// new field; and the message of a solve that did not converge.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "boundary/darcy_gates.hpp"
#include "common/vec2.hpp"
#include "physics/darcy_pressure_system.hpp"
#include "solvers/linear_solver.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

void take_pressure_solution(Particles& particles, const PressureRoles& roles, const Eigen::VectorXd& solution,
                            const NeighbourLists& lists, const PairConductances& conductance, Vec2 rho_g,
                            DarcyGates& gates);

// Empty when the solve converged; else the one-line reason, at simulated time `time`.
std::string unconverged_solve_message(const LinearSolveReport& report, double time);

}  // namespace lcmsph
