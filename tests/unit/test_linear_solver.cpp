// The pressure linear solvers (src/solvers/linear_solver.hpp): Eigen CG and, when built with hypre,
// AMG-PCG, on 2D 9-point Poisson systems whose exact discrete solution is known (b = A u).
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <omp.h>

#include "common/state_stream.hpp"
#include "solvers/linear_solver.hpp"

namespace lcmsph {
namespace {

struct PoissonProblem {
  SparseMatrixRM A;
  Eigen::VectorXd u;  // the exact discrete solution
  Eigen::VectorXd b;  // A u
};

// -Laplacian, 9-point stencil on the rows x cols interior nodes of a grid of spacing h = 1 / (cols + 1),
// Dirichlet boundary (eliminated): SPD, with an SPH-like stencil of neighbours in every direction.
// Node (i, j) is unknown i * cols + j.
PoissonProblem poisson_9point(int rows, int cols) {
  const double h = 1.0 / (cols + 1);
  const double scale = 1.0 / (6.0 * h * h);
  std::vector<Eigen::Triplet<double>> entries;
  PoissonProblem p;
  p.u.resize(rows * cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const double x = (i + 1) * h, y = (j + 1) * h;
      p.u[i * cols + j] = 1.0 + x + 2.0 * y * y + x * x * y;  // smooth, not an eigenvector of A
      for (int di = -1; di <= 1; ++di) {
        for (int dj = -1; dj <= 1; ++dj) {
          const int a = i + di, c = j + dj;
          if (a < 0 || c < 0 || a >= rows || c >= cols) continue;
          const double w = (di == 0 && dj == 0) ? 20.0 : (di == 0 || dj == 0) ? -4.0 : -1.0;
          entries.emplace_back(i * cols + j, a * cols + c, w * scale);
        }
      }
    }
  }
  p.A.resize(rows * cols, rows * cols);
  p.A.setFromTriplets(entries.begin(), entries.end());
  p.b = p.A * p.u;
  return p;
}

PoissonProblem poisson_9point(int m) { return poisson_9point(m, m); }

std::vector<LinearSolverKind> available_kinds() {
  std::vector<LinearSolverKind> kinds = {LinearSolverKind::cg};
  if (amg_available()) kinds.push_back(LinearSolverKind::amg);
  return kinds;
}

double max_error(const Eigen::VectorXd& x, const Eigen::VectorXd& u) { return (x - u).lpNorm<Eigen::Infinity>(); }

TEST(LinearSolver, SolvesPoissonToTolerance) {
  const PoissonProblem p = poisson_9point(60);
  const double tolerance = 1e-10;
  for (LinearSolverKind kind : available_kinds()) {
    auto solver = make_linear_solver(kind, tolerance, p.b.size());
    Eigen::VectorXd x;
    const LinearSolveReport r = solver->solve(p.A, p.b, x);
    SCOPED_TRACE(r.method);
    EXPECT_TRUE(r.converged);
    EXPECT_LE(r.relative_residual, tolerance);
    EXPECT_NEAR(r.relative_residual, (p.b - p.A * x).norm() / p.b.norm(), 1e-14);
    EXPECT_GT(r.iterations, 0);
    // cond(A) ~ 1.6e3 here, so the error is at most ~1e-7 relative; |u| <= 5.
    EXPECT_LT(max_error(x, p.u), 1e-6);
  }
}

TEST(LinearSolver, WarmStartFromTheSolutionTakesAtMostOneIteration) {
  const PoissonProblem p = poisson_9point(40);
  for (LinearSolverKind kind : available_kinds()) {
    auto solver = make_linear_solver(kind, 1e-8, p.b.size());
    Eigen::VectorXd x = p.u;
    const LinearSolveReport r = solver->solve(p.A, p.b, x);
    SCOPED_TRACE(r.method);
    EXPECT_TRUE(r.converged);
    EXPECT_LE(r.iterations, 1);
    EXPECT_LT(max_error(x, p.u), 1e-9);
  }
}

// Two systems on one matrix at once (the Darcy step's pressure and density correction): each to its own
// tolerance, the same as one solve and a solve_again in turn, on one thread or two.
TEST(LinearSolver, SolveTwoMatchesSolveThenSolveAgain) {
  const PoissonProblem p = poisson_9point(50);
  const Eigen::VectorXd u2 = Eigen::VectorXd::LinSpaced(p.b.size(), -1.0, 2.0);
  const Eigen::VectorXd b2 = p.A * u2;
  const int default_threads = omp_get_max_threads();
  for (LinearSolverKind kind : available_kinds()) {
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      auto solver = make_linear_solver(kind, 1e-10, p.b.size());
      Eigen::VectorXd x, x2;
      const auto [first, second] = solver->solve_two(p.A, p.b, x, b2, x2, 1e-4);
      SCOPED_TRACE(first.method + ", threads " + std::to_string(threads));
      EXPECT_TRUE(first.converged);
      EXPECT_TRUE(second.converged);
      EXPECT_LE(first.relative_residual, 1e-10);
      EXPECT_LE(second.relative_residual, 1e-4);
      EXPECT_NEAR(second.relative_residual, (b2 - p.A * x2).norm() / b2.norm(), 1e-14);
      EXPECT_LT(max_error(x, p.u), 1e-6);
      auto sequential = make_linear_solver(kind, 1e-10, p.b.size());
      Eigen::VectorXd y, y2;
      sequential->solve(p.A, p.b, y);
      const LinearSolveReport again = sequential->solve_again(b2, y2, 1e-4);
      EXPECT_EQ(second.iterations, again.iterations);
      EXPECT_LT((x2 - y2).lpNorm<Eigen::Infinity>(), 1e-12 * (1.0 + y2.lpNorm<Eigen::Infinity>()));
      // A zero second right-hand side gives zero, at once.
      Eigen::VectorXd z, z2 = Eigen::VectorXd::Ones(p.b.size());
      const auto zero = solver->solve_two(p.A, p.b, z, Eigen::VectorXd::Zero(p.b.size()), z2, 1e-4).second;
      EXPECT_TRUE(zero.converged);
      EXPECT_EQ(z2.lpNorm<Eigen::Infinity>(), 0.0);
    }
  }
  omp_set_num_threads(default_threads);
}

TEST(LinearSolver, SizeAndPatternMayChangeBetweenCalls) {
  for (LinearSolverKind kind : available_kinds()) {
    auto solver = make_linear_solver(kind, 1e-10, 0);
    Eigen::VectorXd x;  // carried from call to call: resized with zeros when the size changes
    for (int m : {30, 45, 20, 45}) {
      const PoissonProblem p = poisson_9point(m);
      const LinearSolveReport r = solver->solve(p.A, p.b, x);
      SCOPED_TRACE(r.method + " m=" + std::to_string(m));
      ASSERT_EQ(x.size(), p.b.size());
      EXPECT_TRUE(r.converged);
      EXPECT_LT(max_error(x, p.u), 1e-6);
    }
  }
}

// A matrix still in Eigen's uncompressed (insertion) mode has gaps between its rows.
TEST(LinearSolver, AcceptsUncompressedMatrix) {
  const PoissonProblem p = poisson_9point(20);
  SparseMatrixRM A = p.A;
  A.reserve(Eigen::VectorXi::Constant(A.rows(), 2));
  ASSERT_FALSE(A.isCompressed());
  for (LinearSolverKind kind : available_kinds()) {
    auto solver = make_linear_solver(kind, 1e-10, p.b.size());
    Eigen::VectorXd x;
    const LinearSolveReport r = solver->solve(A, p.b, x);
    SCOPED_TRACE(r.method);
    EXPECT_TRUE(r.converged);
    EXPECT_LT(max_error(x, p.u), 1e-6);
  }
}

TEST(LinearSolver, ZeroRightHandSideGivesZero) {
  const PoissonProblem p = poisson_9point(10);
  for (LinearSolverKind kind : available_kinds()) {
    auto solver = make_linear_solver(kind, 1e-8, p.b.size());
    Eigen::VectorXd x = Eigen::VectorXd::Ones(p.b.size());
    const LinearSolveReport r = solver->solve(p.A, Eigen::VectorXd::Zero(p.b.size()), x);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.relative_residual, 0.0);
    EXPECT_EQ(x.norm(), 0.0);
  }
}

TEST(LinearSolver, UnreachableToleranceReportsNotConvergedInsteadOfThrowing) {
  const PoissonProblem p = poisson_9point(12);
  for (LinearSolverKind kind : available_kinds()) {
    auto solver = make_linear_solver(kind, 1e-30, p.b.size());
    Eigen::VectorXd x;
    LinearSolveReport r;
    ASSERT_NO_THROW(r = solver->solve(p.A, p.b, x));
    SCOPED_TRACE(r.method);
    EXPECT_FALSE(r.converged);
    EXPECT_LT(max_error(x, p.u), 1e-8);  // still the best it could do
  }
}

TEST(LinearSolver, AutomaticPicksCgForSmallAndAmgForLargeSystems) {
  EXPECT_EQ(make_linear_solver(LinearSolverKind::automatic, 1e-8, 5000)->name(), "cg+ic");
  EXPECT_EQ(make_linear_solver(LinearSolverKind::automatic, 1e-8, 200000)->name(),
            amg_available() ? "cg+ic / amg-pcg" : "cg+ic");
  EXPECT_EQ(make_linear_solver(LinearSolverKind::cg, 1e-8, 200000)->name(), "cg+ic");
}

// A filling run's system grows: "auto" for a large mold picks per solve, CG up to 25,000 unknowns and
// AMG above, and solve_again goes to the one that solved last.
TEST(LinearSolver, AutomaticChoosesBySizeOfEachSystem) {
  if (!amg_available()) GTEST_SKIP() << "built without hypre";
  auto solver = make_linear_solver(LinearSolverKind::automatic, 1e-10, 200000);
  for (int side : {40, 170}) {  // 1,600 and 28,900 unknowns
    const PoissonProblem p = poisson_9point(side);
    Eigen::VectorXd x, x2;
    const LinearSolveReport first = solver->solve(p.A, p.b, x);
    EXPECT_EQ(first.method, side == 40 ? "cg+ic" : "amg-pcg");
    EXPECT_TRUE(first.converged);
    EXPECT_LT(max_error(x, p.u), 1e-6);
    const LinearSolveReport again = solver->solve_again(p.b, x2, 1e-4);
    EXPECT_EQ(again.method, first.method);
    EXPECT_TRUE(again.converged);
    const auto [pressure, density] = solver->solve_two(p.A, p.b, x, p.b, x2, 1e-4);
    EXPECT_EQ(pressure.method, first.method);
    EXPECT_EQ(density.method, first.method);
  }
}

// A domain that grows a row at a time under the same operator (the fixed-particle Darcy solver's
// systems): solve_continued, each unknown named by its grid node, converges to the tolerance every
// time, from the last solution, whichever preconditioner it keeps.
TEST(LinearSolver, ContinuedSolvesOfAGrowingDomainConvergeToTolerance) {
  for (const LinearSolverKind kind : available_kinds()) {
    const double tolerance = 1e-8;
    auto solver = make_linear_solver(kind, tolerance, 40000);
    Eigen::VectorXd x;
    std::vector<int> iterations;
    constexpr int cols = 160;
    for (int rows = 150; rows <= 170; ++rows) {
      const PoissonProblem p = poisson_9point(rows, cols);
      std::vector<int> ids(static_cast<std::size_t>(rows * cols));
      for (std::size_t u = 0; u < ids.size(); ++u) ids[u] = static_cast<int>(u);
      Eigen::VectorXd guess = Eigen::VectorXd::Zero(rows * cols);
      guess.head(x.size()) = x;  // the last solution on the rows it had
      x = guess;
      const LinearSolveReport r = solver->solve_continued(CsrOperator(p.A), p.b, x, ids, 170 * cols);
      ASSERT_TRUE(r.converged) << solver->name() << " at " << rows << " rows: " << r.relative_residual;
      EXPECT_LE((p.b - p.A * x).norm() / p.b.norm(), tolerance * (1 + 1e-9)) << solver->name();
      iterations.push_back(r.iterations);
    }
    std::printf("[ %s ] continued solves' iterations:", solver->name().c_str());
    for (int it : iterations) std::printf(" %d", it);
    std::printf("\n");
  }
}

// The AMG solver keeps its hierarchy over continued solves; a checkpoint holds the hierarchy's matrix
// (a resume must be bit-identical), a fallback state does not (it is as large as the rest of a run's
// state, and the run only ends from it): one loaded from it sets up again and still converges.
TEST(LinearSolver, FallbackStateLeavesTheKeptHierarchyOutAndStillSolves) {
  if (!amg_available()) GTEST_SKIP() << "built without hypre";
  const double tolerance = 1e-8;
  auto solver = make_linear_solver(LinearSolverKind::amg, tolerance, 40000);
  const PoissonProblem p = poisson_9point(120, 120);
  std::vector<int> ids(static_cast<std::size_t>(p.A.rows()));
  for (std::size_t u = 0; u < ids.size(); ++u) ids[u] = static_cast<int>(u);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(p.A.rows());
  ASSERT_TRUE(solver->solve_continued(CsrOperator(p.A), p.b, x, ids, static_cast<int>(ids.size())).converged);
  StateArchive checkpoint, fallback(StateArchive::Use::fallback);
  solver->serialise(checkpoint);
  solver->serialise(fallback);
  const std::size_t matrix_bytes = static_cast<std::size_t>(p.A.nonZeros()) * (sizeof(int) + sizeof(double));
  EXPECT_GE(checkpoint.bytes().size(), matrix_bytes);
  EXPECT_LT(fallback.bytes().size(), 1024u);
  for (const std::string& bytes : {checkpoint.bytes(), fallback.bytes()}) {
    auto loaded = make_linear_solver(LinearSolverKind::amg, tolerance, 40000);
    StateArchive in(bytes);
    loaded->serialise(in);
    EXPECT_TRUE(in.at_end());
    Eigen::VectorXd y = Eigen::VectorXd::Zero(p.A.rows());
    const LinearSolveReport r = loaded->solve_continued(CsrOperator(p.A), p.b, y, ids, static_cast<int>(ids.size()));
    EXPECT_TRUE(r.converged);
    EXPECT_LT(max_error(y, p.u), 1e-5 * p.u.lpNorm<Eigen::Infinity>());
  }
}

TEST(LinearSolver, AmgWithoutHypreThrows) {
  if (amg_available()) GTEST_SKIP() << "built with hypre";
  EXPECT_THROW(make_linear_solver(LinearSolverKind::amg, 1e-8, 100), std::runtime_error);
}

TEST(LinearSolver, RejectsToleranceOutsideZeroOne) {
  EXPECT_THROW(make_linear_solver(LinearSolverKind::cg, 0.0, 100), std::invalid_argument);
  EXPECT_THROW(make_linear_solver(LinearSolverKind::cg, 1.5, 100), std::invalid_argument);
}

// Resident memory of this process, in bytes (Linux); 0 where /proc is missing.
long resident_bytes() {
  long pages_total = 0, pages_resident = 0;
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  const int read = std::fscanf(f, "%ld %ld", &pages_total, &pages_resident);
  std::fclose(f);
  return read == 2 ? pages_resident * 4096 : 0;
}

// hypre objects are made and destroyed in every call: repeating a solve must not grow memory.
TEST(LinearSolver, RepeatedAmgSolvesDoNotLeak) {
  if (!amg_available()) GTEST_SKIP() << "built without hypre";
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer holds freed memory in quarantine; LeakSanitizer checks leaks instead";
#endif
  const PoissonProblem p = poisson_9point(30);
  auto solver = make_linear_solver(LinearSolverKind::amg, 1e-8, p.b.size());
  Eigen::VectorXd x;
  for (int k = 0; k < 10; ++k) {  // let the allocator reach its steady state first
    x.resize(0);
    solver->solve(p.A, p.b, x);
  }
  const long before = resident_bytes();
  if (before == 0) GTEST_SKIP() << "no /proc/self/statm: resident memory cannot be measured here";
  for (int k = 0; k < 200; ++k) {
    x.resize(0);
    ASSERT_TRUE(solver->solve(p.A, p.b, x).converged);
  }
  const long growth = resident_bytes() - before;
  // One solve's hypre objects for 900 unknowns take ~0.5 MB: leaking them would add ~100 MB.
  EXPECT_LT(growth, 8L << 20) << "resident memory grew by " << growth << " bytes over 200 solves";
}

}  // namespace
}  // namespace lcmsph
