#pragma once
// The sparse SPD linear solver behind the Darcy projection's pressure Poisson system, solved once per
// time step: Eigen's preconditioned CG, or hypre's BoomerAMG-preconditioned CG when built with hypre.
#include <Eigen/Sparse>

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "case/case.hpp"
#include "common/linear_operator.hpp"
#include "common/state_stream.hpp"

namespace lcmsph {

struct LinearSolveReport {
  int iterations = 0;
  double relative_residual = 0.0;  // |b - A x| / |b| at the end (0 when b = 0)
  bool converged = false;
  std::string method;              // "cg+ic", "amg-pcg", ...
};

class PressureLinearSolver {       // one per simulation; not thread-safe; no global state besides MPI init
 public:
  virtual ~PressureLinearSolver() = default;
  // A: symmetric positive definite, CSR (row-major) with sorted column indices; its size and pattern
  // change from call to call (particles move). x: warm start on entry (resized with zeros if its size
  // differs from A's), solution on exit.
  virtual LinearSolveReport solve(const SparseMatrixRM& A, const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  // Another right-hand side for the matrix of the last solve(), which must still be alive and
  // unchanged: reuses its preconditioner (the incomplete factor, the AMG hierarchy), to `tolerance`.
  virtual LinearSolveReport solve_again(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) = 0;
  // solve(A, b, x), and for the same A what solve_again(b2, x2, tolerance2) would give, the two at once
  // where the solver can (the incomplete Cholesky CG runs them on two threads): the Darcy step's
  // pressure and density-correction systems share their matrix.
  virtual std::pair<LinearSolveReport, LinearSolveReport> solve_two(const SparseMatrixRM& A, const Eigen::VectorXd& b,
                                                                    Eigen::VectorXd& x, const Eigen::VectorXd& b2,
                                                                    Eigen::VectorXd& x2, double tolerance2) {
    LinearSolveReport first = solve(A, b, x);
    return {first, solve_again(b2, x2, tolerance2)};
  }
  // solve(A, b, x) for a system that continues an earlier one: ids[u] names unknown u (the same id for
  // the same unknown from call to call, below ids_end), as where the operator stays and only its domain
  // grows (the fixed-particle Darcy solver). A solver that can keeps the preconditioner of an earlier
  // system while it still works, for the unknowns it knew, and a diagonal one for the new, and uses A
  // only through its action and rows (an operator need not hold the matrix); the default solves
  // A.matrix() from scratch.
  virtual LinearSolveReport solve_continued(const LinearOperator& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                            const std::vector<int>& ids, int ids_end) {
    (void)ids;
    (void)ids_end;
    return solve(A.matrix(), b, x);
  }
  virtual std::string name() const = 0;
  // Frees what it keeps for solve_again and solve_continued (a factor, a hierarchy), as when another
  // solver takes over: its next solve starts afresh.
  virtual void release() {}
  // Checkpoints: what a later solve depends on (solve_continued's kept preconditioner); nothing for a
  // solver whose every solve starts afresh.
  virtual void serialise(StateArchive& a) { (void)a; }
};

// tolerance: relative residual target. automatic: CG where `unknowns` (the largest system expected)
// stays at most 25,000; else, built with hypre, CG for each system up to 25,000 unknowns and AMG above.
// Throws std::runtime_error with a clear one-line message if kind == amg and hypre is not available.
std::unique_ptr<PressureLinearSolver> make_linear_solver(LinearSolverKind kind, double tolerance, std::size_t unknowns);
bool amg_available();  // true when built with hypre

}  // namespace lcmsph
