#include "solvers/darcy_solver.hpp"
#include "solvers/wcsph_solver.hpp"

namespace lcmsph {

std::unique_ptr<FillSolver> make_fill_solver(const Case& c) {
  if (c.simulation.solver == "darcy") return std::make_unique<DarcySolver>(c);
  return std::make_unique<WcsphSolver>(c);
}

}  // namespace lcmsph
