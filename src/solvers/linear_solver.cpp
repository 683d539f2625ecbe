// Eigen's preconditioned CG, and the factory that picks it or hypre's AMG (hypre_amg_solver.cpp).
#include "solvers/linear_solver.hpp"

#include <Eigen/IterativeLinearSolvers>

#include <cmath>
#include <omp.h>
#include <stdexcept>
#include <utility>

#include "solvers/zero_fill_cholesky.hpp"

namespace lcmsph {

namespace detail {
// Defined in hypre_amg_solver.cpp, only when built with hypre.
std::unique_ptr<PressureLinearSolver> make_hypre_amg_solver(double tolerance);
}  // namespace detail

namespace {

// Above this many unknowns AMG's O(n) iteration count beats CG's O(sqrt n) growth. Chosen per solve:
// a filling run's system grows from a few rows to the full mold's. Measured on two threads (issue 20):
// case 1 at 0.25 mm, 17,000 particles at most, CG 16 % faster; to the full fill (39,000) AMG 136 s
// against CG's 167 s; the panel at 4 mm (33,000 when full, 17,600 on average) CG 48.9 s against AMG
// from the start 54.3 s.
constexpr std::size_t automatic_amg_threshold = 25000;

// Generous: CG with a good preconditioner needs O(sqrt n) iterations on a 2D Laplacian.
int max_cg_iterations(Eigen::Index n) { return static_cast<int>(10.0 * std::sqrt(double(n)) + 1000.0); }

// Incomplete Cholesky in the natural (particle) order, with zero fill (zero_fill_cholesky.hpp); Eigen's
// IncompleteCholesky, which shifts its diagonal until its pivots are positive, where IC(0)'s are not.
// Measured on SPH-like Laplacians (~27 nonzeros per row, 5k-125k unknowns): an incomplete Cholesky
// needs 6x fewer iterations than Jacobi and 1.1-1.8x less time, warm or cold; AMD ordering takes 1.6x
// the iterations of natural.
class EigenCgSolver final : public PressureLinearSolver {
 public:
  explicit EigenCgSolver(double tolerance) : tolerance_(tolerance) {}

  LinearSolveReport solve(const SparseMatrixRM& A, const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    factorize(A, b, x);
    return iterate(b, x, tolerance_);
  }

  std::pair<LinearSolveReport, LinearSolveReport> solve_two(const SparseMatrixRM& A, const Eigen::VectorXd& b,
                                                            Eigen::VectorXd& x, const Eigen::VectorXd& b2,
                                                            Eigen::VectorXd& x2, double tolerance2) override {
    if (omp_get_max_threads() < 2 || omp_in_parallel()) return PressureLinearSolver::solve_two(A, b, x, b2, x2, tolerance2);
    if (b2.size() != A.rows()) throw std::invalid_argument("linear solve: b2 must be the size of A");
    factorize(A, b, x);
    if (x2.size() != A.rows()) x2 = Eigen::VectorXd::Zero(A.rows());
    LinearSolveReport first, second;
    // The factor is only read by both (its solve is const); each CG has its own state.
#pragma omp parallel sections num_threads(2)
    {
#pragma omp section
      first = iterate(b, x, tolerance_);
#pragma omp section
      second = iterate(b2, x2, tolerance2);
    }
    return {first, second};
  }

  LinearSolveReport solve_again(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) override {
    if (matrix_ == nullptr || b.size() != matrix_->rows())
      throw std::invalid_argument("linear solve_again: no matrix of that size was solved before");
    if (x.size() != b.size()) x = Eigen::VectorXd::Zero(b.size());
    return iterate(b, x, tolerance);
  }

  std::string name() const override { return "cg+ic"; }
  void release() override {
    zero_fill_ = ZeroFillCholesky();
    shifted_.reset();
    matrix_ = nullptr;
  }

 private:
  // Checks the sizes, sizes the warm start and computes the incomplete factor of A.
  void factorize(const SparseMatrixRM& A, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    if (A.rows() != A.cols() || b.size() != A.rows())
      throw std::invalid_argument("linear solve: A must be square and b the size of A");
    if (x.size() != A.rows()) x = Eigen::VectorXd::Zero(A.rows());
    zero_fill_.compute(A);
    if (zero_fill_.info() != Eigen::Success) {
      if (!shifted_) shifted_ = std::make_unique<ShiftedCholesky>();
      shifted_->compute(A);
    }
    matrix_ = &A;
  }

  // Eigen's CG routine on the last matrix and its factor, from the guess in x. It stops on its
  // recursively updated residual, which can drift just above the tolerance from the true one; a
  // restart from the current x (at most twice) closes that gap. Const, so that two can run at once.
  LinearSolveReport iterate(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) const {
    return zero_fill_.info() == Eigen::Success ? iterate(b, x, tolerance, zero_fill_)
                                               : iterate(b, x, tolerance, *shifted_);
  }

  template <class Factor>
  LinearSolveReport iterate(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, const Factor& factor) const {
    LinearSolveReport report;
    report.method = name();
    const SparseMatrixRM& A = *matrix_;
    const double b_norm = b.norm();
    if (b_norm == 0.0) {  // the solution of an SPD system with b = 0 is 0
      x.setZero();
      report.converged = true;
      return report;
    }
    if (factor.info() != Eigen::Success) {  // no positive pivot even after Eigen's diagonal shifts
      report.relative_residual = (b - A * x).norm() / b_norm;
      return report;
    }
    const int max_iterations = max_cg_iterations(A.rows());
    for (int attempt = 0; attempt < 3 && report.iterations < max_iterations; ++attempt) {
      Eigen::Index iterations = max_iterations - report.iterations;
      double error = tolerance;
      Eigen::internal::conjugate_gradient(A.selfadjointView<Eigen::Lower>(), b, x, factor, iterations, error);
      report.iterations += static_cast<int>(iterations);
      report.relative_residual = (b - A * x).norm() / b_norm;
      if (report.relative_residual <= tolerance || !std::isfinite(report.relative_residual)) break;
    }
    report.converged = std::isfinite(report.relative_residual) && report.relative_residual <= tolerance;
    return report;
  }

  // Lower: the product reads only the lower triangle, sequentially. Lower|Upper would use Eigen's
  // OpenMP row-parallel product instead: no faster on one thread, and 2-60x slower (measured) when the
  // 2 cores are shared with other work, as its threads wait on each other every iteration.
  using ShiftedCholesky = Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::NaturalOrdering<int>>;
  double tolerance_;
  ZeroFillCholesky zero_fill_;              // the incomplete factor of the last matrix,
  std::unique_ptr<ShiftedCholesky> shifted_;  // or this one where IC(0) broke down
  const SparseMatrixRM* matrix_ = nullptr;  // the last matrix (the caller's)
};

// "auto": the incomplete Cholesky CG for systems up to automatic_amg_threshold unknowns, AMG above;
// solve_again goes to the one that solved last.
class AutomaticSolver final : public PressureLinearSolver {
 public:
  AutomaticSolver(std::unique_ptr<PressureLinearSolver> small, std::unique_ptr<PressureLinearSolver> large)
      : small_(std::move(small)), large_(std::move(large)) {}

  LinearSolveReport solve(const SparseMatrixRM& A, const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    return pick(A).solve(A, b, x);
  }
  std::pair<LinearSolveReport, LinearSolveReport> solve_two(const SparseMatrixRM& A, const Eigen::VectorXd& b,
                                                            Eigen::VectorXd& x, const Eigen::VectorXd& b2,
                                                            Eigen::VectorXd& x2, double tolerance2) override {
    return pick(A).solve_two(A, b, x, b2, x2, tolerance2);
  }
  LinearSolveReport solve_again(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) override {
    if (last_ == nullptr) throw std::invalid_argument("linear solve_again: no matrix was solved before");
    return last_->solve_again(b, x, tolerance);
  }
  LinearSolveReport solve_continued(const LinearOperator& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                    const std::vector<int>& ids, int ids_end) override {
    return pick(A.rows()).solve_continued(A, b, x, ids, ids_end);
  }
  std::string name() const override { return small_->name() + " / " + large_->name(); }
  void serialise(StateArchive& a) override {
    small_->serialise(a);
    large_->serialise(a);
  }

 private:
  PressureLinearSolver& pick(const SparseMatrixRM& A) { return pick(A.rows()); }
  // The one not picked gives back what it kept (the last small system's factor stayed beside the AMG
  // hierarchy for the rest of a large run: 3.7 MB).
  PressureLinearSolver& pick(Eigen::Index rows) {
    PressureLinearSolver* chosen = static_cast<std::size_t>(rows) > automatic_amg_threshold ? large_.get() : small_.get();
    if (last_ != nullptr && last_ != chosen) last_->release();
    last_ = chosen;
    return *last_;
  }
  std::unique_ptr<PressureLinearSolver> small_, large_;
  PressureLinearSolver* last_ = nullptr;
};

}  // namespace

bool amg_available() {
#ifdef LCMSPH_HAVE_HYPRE
  return true;
#else
  return false;
#endif
}

std::unique_ptr<PressureLinearSolver> make_linear_solver(LinearSolverKind kind, double tolerance,
                                                         std::size_t unknowns) {
  if (!(tolerance > 0.0 && tolerance < 1.0))
    throw std::invalid_argument("linear solver tolerance must be in (0, 1)");
  // "auto" for a mold that never outgrows CG is CG alone.
  const bool use_amg = kind == LinearSolverKind::amg ||
                       (kind == LinearSolverKind::automatic && amg_available() && unknowns > automatic_amg_threshold);
  if (!use_amg) return std::make_unique<EigenCgSolver>(tolerance);
#ifdef LCMSPH_HAVE_HYPRE
  if (kind == LinearSolverKind::automatic)
    return std::make_unique<AutomaticSolver>(std::make_unique<EigenCgSolver>(tolerance), detail::make_hypre_amg_solver(tolerance));
  return detail::make_hypre_amg_solver(tolerance);
#else
  throw std::runtime_error(
      "linear solver \"amg\" needs hypre, and this lcmsph was built without it (install libhypre-dev and "
      "rebuild, or use \"cg\")");
#endif
}

}  // namespace lcmsph
