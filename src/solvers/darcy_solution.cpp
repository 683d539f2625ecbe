#include "solvers/darcy_solution.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace lcmsph {

void take_pressure_solution(Particles& P, const PressureRoles& roles, const Eigen::VectorXd& solution,
                            const NeighbourLists& lists, const PairConductances& conductance, Vec2 rho_g,
                            DarcyGates& gates) {
  std::vector<GateColumn>& columns = gates.columns();
  for (std::size_t i = 0; i < P.size(); ++i) {
    const int u = roles.unknown[i];
    P.p[i] = (u >= 0 ? solution[u] : 0.0) + roles.offset[i];
    if (P.kind[i] == ParticleKind::inlet && u >= 0) columns[static_cast<std::size_t>(P.tag[i])].pressure = solution[u];
  }
  const std::vector<double> flux = flux_from_kind(P, lists, conductance, rho_g, ParticleKind::inlet, columns.size());
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (gates.pressure_driven(k)) columns[k].flux = flux[k];
  gates.update_velocities();
}

std::string unconverged_solve_message(const LinearSolveReport& report, double time) {
  if (report.converged) return {};
  return fmt::format("the pressure solve did not converge at t = {:.6g} s ({} iterations, relative residual {:.3g}, {})",
                     time, report.iterations, report.relative_residual, report.method);
}

double darcy_step_length(double speed, double front_speed, const TrappedAir& trapped_air, const DarcyStepLimits& limits) {
  constexpr double kTrappedAirStep = 0.01;  // of a trapped body's depth (area / front length), per step
  if (limits.scheduled_gate_speed > 0.0) speed = std::max(speed, limits.scheduled_gate_speed);
  double dt = speed > 0.0 ? limits.courant_h / speed : (limits.max_time_step ? *limits.max_time_step : 1e-3);
  if (front_speed > 0.0 && trapped_air.live_bodies() > 0)
    dt = std::min(dt, kTrappedAirStep * trapped_air.smallest_depth() / front_speed);
  if (limits.max_time_step) dt = std::min(dt, *limits.max_time_step);
  const double left = limits.end_time - limits.time;
  if (left > 0.0 && dt > left) dt = left;
  return dt;
}

}  // namespace lcmsph
