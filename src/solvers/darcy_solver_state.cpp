// The Darcy-projection solver's checkpoint state (FillSolver::save_state / load_state). Everything
// else it holds (lists, matrix, ghosts, the air lattice) is rebuilt from the particles every step.
#include "checkpoint/particles_state.hpp"
#include "common/state_stream.hpp"
#include "solvers/darcy_solver.hpp"

namespace lcmsph {

void DarcySolver::save_state(StateWriter& out) const {
  out.section("darcy");
  save_particles(out, particles_);
  out.values(gates_.columns());
  out.values(gate_slope_);
  out.value(outflow_);
  for (double v : {dt_, time_, injected_volume_, injected_mass_, initial_resin_mass_}) out.value(v);
  for (long long v : {steps_, solves_, iterations_, density_iterations_}) out.value(v);
  out.value(first_solve_);
  out.text(failure_);
  out.value(last_solve_.iterations);
  out.value(last_solve_.relative_residual);
  out.value(last_solve_.converged);
  save_phase_times(out, phase_times_);
  trapped_air_.save_state(out);
}

void DarcySolver::load_state(StateReader& in) {
  in.section("darcy");
  load_particles(in, particles_);
  std::vector<GateColumn> columns;
  in.values(columns);
  if (columns.size() != gates_.columns().size())
    throw CheckpointError("checkpoint layout: another number of gate columns than this case's");
  gates_.columns() = columns;
  in.values(gate_slope_);
  in.value(outflow_);
  for (double* v : {&dt_, &time_, &injected_volume_, &injected_mass_, &initial_resin_mass_}) in.value(*v);
  for (long long* v : {&steps_, &solves_, &iterations_, &density_iterations_}) in.value(*v);
  in.value(first_solve_);
  failure_ = in.text();
  in.value(last_solve_.iterations);
  in.value(last_solve_.relative_residual);
  in.value(last_solve_.converged);
  last_solve_.method = linear_->name();
  load_phase_times(in, phase_times_);
  trapped_air_.load_state(in);
}

}  // namespace lcmsph
