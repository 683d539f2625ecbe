#include "solvers/solver_registry.hpp"

#include <stdexcept>

#include "solvers/darcy_cv_solver.hpp"
#include "solvers/darcy_solver.hpp"
#include "solvers/wcsph_solver.hpp"

namespace lcmsph {

const std::vector<const SolverEntry*>& solver_entries() {
  static const std::vector<const SolverEntry*> entries = {&wcsph_solver_entry(), &darcy_solver_entry(),
                                                          &darcy_cv_solver_entry()};
  return entries;
}

const SolverEntry& solver_entry(SolverKind kind) {
  for (const SolverEntry* entry : solver_entries())
    if (entry->kind == kind) return *entry;
  throw std::logic_error("no registered solver for simulation.solver = " + std::string(solver_name(kind)));
}

std::unique_ptr<FillSolver> make_fill_solver(const Case& c) { return solver_entry(c.simulation.solver).make(c); }

}  // namespace lcmsph
