// The Darcy-projection solver's checkpoint state (FillSolver::serialise). Everything else it holds
// (lists, matrix, ghosts, the air lattice) is rebuilt from the particles every step.
#include "common/state_stream.hpp"
#include "solvers/darcy_solver.hpp"

namespace lcmsph {

void DarcySolver::serialise(StateArchive& a) {
  a.section("darcy");
  particles_.serialise(a);
  gates_.serialise(a);
  a.value(totals_);
  serialise_vents(a);
  for (double* v : {&dt_, &time_}) a.value(*v);
  for (long long* v : {&steps_, &solves_, &iterations_, &density_iterations_}) a.value(*v);
  a.value(first_solve_);
  a.text(failure_);
  a.value(last_solve_.iterations);
  a.value(last_solve_.relative_residual);
  a.value(last_solve_.converged);
  if (a.loading()) last_solve_.method = linear_->name();  // not part of the state: the solver's name
  phase_times_.serialise(a);
  trapped_air_.serialise(a);
}

}  // namespace lcmsph
