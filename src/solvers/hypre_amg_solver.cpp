// hypre's PCG preconditioned by one BoomerAMG V-cycle, on one MPI rank (MPI_COMM_SELF): an O(n)
// solver for the large pressure systems where CG's iteration count grows as sqrt(n).
// Compiled to nothing unless CMake found hypre and MPI (LCMSPH_HAVE_HYPRE).
#ifdef LCMSPH_HAVE_HYPRE

// hypre includes mpi.h; the MPI C++ bindings it would pull into C++ need libmpi_cxx, which we don't link.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_mv.h>  // a vector's values in place (one rank: rows 0 .. n-1, contiguous)
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "solvers/linear_solver.hpp"

namespace lcmsph {
namespace {

// Eigen's CSR arrays go to hypre without copying their indices and values.
static_assert(std::is_same_v<HYPRE_Int, int> && std::is_same_v<HYPRE_BigInt, int>,
              "hypre built with 64-bit indices: convert the column indices before HYPRE_IJMatrixSetValues");
static_assert(std::is_same_v<HYPRE_Complex, double>, "hypre built without double precision");

void finalize_mpi() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

// Started without mpirun, Open MPI's MPI_Init takes ~0.6 s here: it forks a helper daemon and probes
// UCX and every network transport. One process talking only to itself needs none of that; these
// three bring it to ~0.1 s (measured, Open MPI 4.1.4). Values the user set win (overwrite = 0).
void set_single_process_mpi_defaults() {
  ::setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);  // no daemon: we never spawn processes
  ::setenv("OMPI_MCA_pml", "ob1", 0);                   // skip UCX's start-up
  ::setenv("OMPI_MCA_btl", "self", 0);                  // MPI_COMM_SELF is all hypre gets
}

// MPI and hypre, once per process, on first use: the simulator is sequential and only hypre needs MPI.
// If the host program already initialised MPI, it also finalises it.
void ensure_mpi_and_hypre() {
  static std::once_flag once;
  std::call_once(once, [] {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) {
      // Under mpirun (which sets OMPI_COMM_WORLD_SIZE) the launcher's settings stand.
      if (!std::getenv("OMPI_COMM_WORLD_SIZE")) set_single_process_mpi_defaults();
      int provided = 0;
      if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw std::runtime_error("amg linear solver: MPI_Init_thread failed");
      std::atexit(finalize_mpi);
    }
    HYPRE_Init();
    std::atexit([] { HYPRE_Finalize(); });  // atexit runs in reverse: before finalize_mpi
  });
}

// Destroys each hypre object of one solve, whatever way the solve ends.
struct HypreObjects {
  HYPRE_IJMatrix A = nullptr;
  HYPRE_IJVector b = nullptr, x = nullptr;
  HYPRE_Solver pcg = nullptr, amg = nullptr;
  HypreObjects() = default;
  HypreObjects(const HypreObjects&) = delete;
  HypreObjects& operator=(const HypreObjects&) = delete;
  ~HypreObjects() {
    if (pcg) HYPRE_ParCSRPCGDestroy(pcg);
    if (amg) HYPRE_BoomerAMGDestroy(amg);
    if (x) HYPRE_IJVectorDestroy(x);
    if (b) HYPRE_IJVectorDestroy(b);
    if (A) HYPRE_IJMatrixDestroy(A);
  }
};

// The values of a vector on our one rank, read and written in place: copies through
// HYPRE_IJVectorSetValues would need a row index per value and a buffer beside hypre's.
double* local_values(HYPRE_ParVector v) {
  return hypre_VectorData(hypre_ParVectorLocalVector(reinterpret_cast<hypre_ParVector*>(v)));
}

// `values` null: zeros.
HYPRE_IJVector make_vector(int n, const double* values) {
  HYPRE_IJVector v = nullptr;
  HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &v);
  HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
  HYPRE_IJVectorInitialize(v);
  HYPRE_IJVectorAssemble(v);
  HYPRE_ParVector par = nullptr;
  HYPRE_IJVectorGetObject(v, reinterpret_cast<void**>(&par));
  double* data = local_values(par);
  if (values != nullptr) std::copy(values, values + n, data);
  else std::fill(data, data + n, 0.0);
  return v;
}

// BoomerAMG as a preconditioner for 2D Poisson-like SPD matrices: HMIS coarsening with ext+i
// interpolation (truncated to 4 entries per row) keeps the coarse operators sparse; the hybrid
// symmetric Gauss-Seidel smoother keeps the V-cycle symmetric, as PCG needs. One level of aggressive
// coarsening with a strength threshold of 0.5: on the SPH Laplacian (~27 nonzeros per row) it cuts
// the setup, which a solve per step pays every time, to a third (measured), for twice the
// iterations (4 -> 8.5 pressure, 3 -> 6.5 density correction) at 3/4 of their cost: the panel's first
// 16 s (514 steps, up to 48k particles) 74.0 -> 62.2 s, its solves 58.1 -> 44.6 s. Aggressive
// coarsening on two levels, or threshold 0.5 alone, gain less.
HYPRE_Solver make_amg_preconditioner() {
  HYPRE_Solver amg = nullptr;
  HYPRE_BoomerAMGCreate(&amg);
  HYPRE_BoomerAMGSetCoarsenType(amg, 10);  // HMIS
  HYPRE_BoomerAMGSetInterpType(amg, 6);    // extended+i
  HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
  HYPRE_BoomerAMGSetStrongThreshold(amg, 0.5);
  HYPRE_BoomerAMGSetAggNumLevels(amg, 1);
  HYPRE_BoomerAMGSetRelaxType(amg, 6);     // hybrid symmetric Gauss-Seidel
  HYPRE_BoomerAMGSetNumSweeps(amg, 1);
  HYPRE_BoomerAMGSetMaxIter(amg, 1);       // one V-cycle per PCG iteration
  HYPRE_BoomerAMGSetTol(amg, 0.0);
  HYPRE_BoomerAMGSetPrintLevel(amg, 0);
  return amg;
}

// hypre on one thread. Debian's hypre is built with OpenMP, and on this project's 2-core machine its
// threads cost more than they give: case 1 at 0.25 mm to 0.5 s, the pressure solves take 3.26 s on one
// thread and 3.90 s on two (3.41 s with OMP_WAIT_POLICY=passive). The second core solves the other
// system (solve_two). Inside a parallel region hypre's own regions are one thread already.
class OneHypreThread {
 public:
  OneHypreThread() : saved_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~OneHypreThread() { omp_set_num_threads(saved_); }
  OneHypreThread(const OneHypreThread&) = delete;
  OneHypreThread& operator=(const OneHypreThread&) = delete;

 private:
  int saved_;
};

// A kept hierarchy serves the systems that continue it while they need at most twice the iterations of
// the solve that set it up, and kKeptExtraIterations more; one that needs over kKeptMaxIterations sets
// up again in the same solve.
constexpr int kKeptMaxIterations = 50, kKeptExtraIterations = 4;  // a kept hierarchy that needs more sets up again in the same solve
constexpr int kFreshMaxIterations = 1000;  // as hypre's PCG is given

class HypreAmgSolver final : public PressureLinearSolver {
 public:
  explicit HypreAmgSolver(double tolerance) : tolerance_(tolerance) { ensure_mpi_and_hypre(); }

  LinearSolveReport solve(const SparseMatrixRM& A_in, const Eigen::VectorXd& b_in, Eigen::VectorXd& x_out) override {
    return solve_to(A_in, b_in, x_out, tolerance_);
  }

  // The pressure and the density correction's systems share their matrix, but one hierarchy cannot
  // serve two solves at once (its work vectors are its own): on two threads each gets its own setup,
  // and the two solves run side by side.
  std::pair<LinearSolveReport, LinearSolveReport> solve_two(const SparseMatrixRM& A, const Eigen::VectorXd& b,
                                                            Eigen::VectorXd& x, const Eigen::VectorXd& b2,
                                                            Eigen::VectorXd& x2, double tolerance2) override {
    if (omp_get_max_threads() < 2 || omp_in_parallel()) return PressureLinearSolver::solve_two(A, b, x, b2, x2, tolerance2);
    if (!second_) second_ = std::make_unique<HypreAmgSolver>(tolerance2);
    LinearSolveReport first, second;
#pragma omp parallel sections num_threads(2)
    {
#pragma omp section
      first = solve_to(A, b, x, tolerance_);
#pragma omp section
      second = second_->solve_to(A, b2, x2, tolerance2);
    }
    return {first, second};
  }

  LinearSolveReport solve_again(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) override {
    if (!last_ || matrix_ == nullptr || b.size() != matrix_->rows())
      throw std::invalid_argument("linear solve_again: no matrix of that size was solved before");
    LinearSolveReport report;
    report.method = name();
    const int n = static_cast<int>(b.size());
    if (x.size() != n) x = Eigen::VectorXd::Zero(n);
    if (b.norm() == 0.0) {
      x.setZero();
      report.converged = true;
      return report;
    }
    const OneHypreThread one_thread;
    std::copy(b.data(), b.data() + n, local_values(b_par_));
    std::copy(x.data(), x.data() + n, local_values(x_par_));
    HYPRE_PCGSetTol(last_->pcg, tolerance);
    // no setup: the hierarchy of the last matrix
    return finish_solve(CsrOperator(matrix_->isCompressed() ? *matrix_ : compressed_), b, x, tolerance, report);
  }

  // The fixed-particle solver's systems keep their operator and grow a few rows a step; their first
  // guess is close (a fresh hierarchy then needs 1-2 iterations) and one set up some steps before still
  // preconditions them (4-5 iterations): its V-cycle on the unknowns it knew, the diagonal on the new.
  // It is kept while the system has at most 10 % unknowns it did not know and converges within the
  // limits above; the panel at 2.5 mm: the solves 44 and 34 s against 58 and 60 s set up every step.
  // A is used through its action and rows only. The hierarchy is built from A's preconditioner rows
  // (the fixed-particle solver's pairs within 2.1 dx, 13 of a row's 21 entries) and CG runs on A's action:
  // hypre's copy of those rows, made at the set-up, is the one matrix held.
  LinearSolveReport solve_continued(const LinearOperator& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                    const std::vector<int>& ids, int ids_end) override {
    if (kept_usable(A, ids, ids_end)) {
      const LinearSolveReport report = pcg_on_kept_hierarchy(A, b, x, kKeptMaxIterations);
      if (report.iterations > kept_iteration_limit_) kept_rows_ = 0;  // the next system sets up again
      if (report.converged) return report;
    }
    kept_rows_ = 0;
    const Eigen::Index n = A.rows();
    if (b.norm() == 0.0) return pcg_on_kept_hierarchy(A, b, x, 0);  // x = 0, with no hierarchy to set up
    set_up_preconditioner(A);
    kept_rows_ = static_cast<int>(n);
    kept_of_unknown_.resize(static_cast<std::size_t>(n));
    std::iota(kept_of_unknown_.begin(), kept_of_unknown_.end(), 0);
    const LinearSolveReport report = pcg_on_kept_hierarchy(A, b, x, kFreshMaxIterations);
    kept_unknown_of_id_.assign(static_cast<std::size_t>(ids_end), -1);
    for (std::size_t u = 0; u < ids.size(); ++u) kept_unknown_of_id_[static_cast<std::size_t>(ids[u])] = static_cast<int>(u);
    kept_iteration_limit_ = std::max(2 * report.iterations, report.iterations + kKeptExtraIterations);
    if (!report.converged) kept_rows_ = 0;
    return report;
  }

  std::string name() const override { return "amg-pcg"; }
  void release() override {
    if (second_) second_->release();
    last_.reset();
    A_par_ = nullptr;
    b_par_ = x_par_ = nullptr;
    matrix_ = nullptr;
    kept_rows_ = 0;
  }

 private:
  bool kept_usable(const LinearOperator& A, const std::vector<int>& ids, int ids_end) {
    if (!last_ || kept_rows_ == 0 || static_cast<std::size_t>(ids_end) != kept_unknown_of_id_.size() ||
        ids.size() != static_cast<std::size_t>(A.rows()))
      return false;
    kept_of_unknown_.resize(ids.size());
    std::size_t unknown_before = 0;
    for (std::size_t u = 0; u < ids.size(); ++u) {
      kept_of_unknown_[u] = kept_unknown_of_id_[static_cast<std::size_t>(ids[u])];
      unknown_before += kept_of_unknown_[u] < 0;
    }
    return unknown_before <= ids.size() / 10;
  }

  // z = M r: one V-cycle of the kept hierarchy on the unknowns it knows, the diagonal on the others.
  void apply_kept(const LinearOperator& A, const Eigen::VectorXd& r, Eigen::VectorXd& z) {
    const std::size_t n = static_cast<std::size_t>(r.size());
    double* kept_r = local_values(b_par_);
    double* kept_z = local_values(x_par_);
    std::fill(kept_r, kept_r + kept_rows_, 0.0);
    for (std::size_t u = 0; u < n; ++u)
      if (kept_of_unknown_[u] >= 0) kept_r[kept_of_unknown_[u]] = r[static_cast<Eigen::Index>(u)];
    std::fill(kept_z, kept_z + kept_rows_, 0.0);
    HYPRE_BoomerAMGSolve(last_->amg, A_par_, b_par_, x_par_);
    for (std::size_t u = 0; u < n; ++u) {
      const int k = kept_of_unknown_[u];
      z[static_cast<Eigen::Index>(u)] = k >= 0 ? kept_z[k]
                                               : r[static_cast<Eigen::Index>(u)] / A.diagonal(static_cast<Eigen::Index>(u));
    }
  }

  // CG on A's action, preconditioned by apply_kept, from x; it stops on the recursive residual and
  // then checks the true one, and goes on from that (once) where rounding has set the two apart.
  LinearSolveReport pcg_on_kept_hierarchy(const LinearOperator& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                          int max_iterations) {
    const OneHypreThread one_thread;
    LinearSolveReport report;
    report.method = name();
    const Eigen::Index n = A.rows();
    if (x.size() != n) x = Eigen::VectorXd::Zero(n);
    const double b_norm = b.norm();
    if (b_norm == 0.0) {
      x.setZero();
      report.converged = true;
      return report;
    }
    Eigen::VectorXd r(n), z(n), p(n), q(n);
    for (int start = 0; start < 2; ++start) {
      A.apply(x, q);
      r = b - q;
      apply_kept(A, r, z);
      p = z;
      double rz = r.dot(z);
      for (; report.iterations < max_iterations; ++report.iterations) {
        if (r.norm() <= tolerance_ * b_norm) break;
        A.apply(p, q);
        const double alpha = rz / p.dot(q);
        x += alpha * p;
        r -= alpha * q;
        apply_kept(A, r, z);
        const double rz_next = r.dot(z);
        p = z + (rz_next / rz) * p;
        rz = rz_next;
      }
      HYPRE_ClearAllErrors();
      report.relative_residual = relative_residual(A, b, x);
      report.converged = std::isfinite(report.relative_residual) && report.relative_residual <= tolerance_;
      if (report.converged || report.iterations >= max_iterations || !std::isfinite(report.relative_residual)) break;
    }
    return report;
  }

  static double relative_residual(const LinearOperator& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
    Eigen::VectorXd ax(b.size());
    A.apply(x, ax);
    return (b - ax).norm() / b.norm();
  }

  LinearSolveReport solve_to(const SparseMatrixRM& A_in, const Eigen::VectorXd& b_in, Eigen::VectorXd& x_out,
                             double tolerance) {
    if (A_in.rows() != A_in.cols() || b_in.size() != A_in.rows())
      throw std::invalid_argument("linear solve: A must be square and b the size of A");
    // hypre reads the rows back to back: a matrix with free space gets a copy (kept for solve_again).
    compressed_ = SparseMatrixRM();
    if (!A_in.isCompressed()) {
      compressed_ = A_in;
      compressed_.makeCompressed();
    }
    return solve_to(CsrOperator(A_in.isCompressed() ? A_in : compressed_), b_in, x_out, tolerance, &A_in);
  }

  // `matrix`: A's matrix, for solve_again (none where A is an operator without one).
  LinearSolveReport solve_to(const LinearOperator& A_in, const Eigen::VectorXd& b_in, Eigen::VectorXd& x_out,
                             double tolerance, const SparseMatrixRM* matrix = nullptr) {
    const OneHypreThread one_thread;
    kept_rows_ = 0;  // solve_continued keeps this one's hierarchy only if it set it up
    if (b_in.size() != A_in.rows()) throw std::invalid_argument("linear solve: b must be the size of A");
    LinearSolveReport report;
    report.method = name();
    const int n = static_cast<int>(A_in.rows());
    if (x_out.size() != n) x_out = Eigen::VectorXd::Zero(n);
    const double b_norm = b_in.norm();
    if (b_norm == 0.0 || n == 0) {  // the solution of an SPD system with b = 0 is 0
      x_out.setZero();
      report.converged = true;
      return report;
    }
    set_up(A_in, b_in, x_out, tolerance);
    matrix_ = matrix;
    return finish_solve(A_in, b_in, x_out, tolerance, report);
  }

 public:
  // The kept hierarchy's matrix, rows sorted by column as it was given to hypre: set up again from it
  // on reading, hypre's set-up (sequential) gives the same hierarchy, and the run continues bit for bit.
  void serialise(StateArchive& a) override {
    a.section("amg kept hierarchy");
    if (!a.loading()) {
      write_kept_hierarchy(a);
      return;
    }
    int rows = 0;
    a.value(rows);
    a.value(kept_iteration_limit_);
    a.values(kept_unknown_of_id_);
    std::vector<int> outer, inner;
    std::vector<double> values;
    a.values(outer);
    a.values(inner);
    a.values(values);
    kept_rows_ = 0;
    if (rows == 0) return;
    a.require(outer.size() == static_cast<std::size_t>(rows) + 1 && inner.size() == values.size() &&
                  static_cast<std::size_t>(outer.back()) == values.size(),
              "a kept AMG matrix of inconsistent sizes");
    // A local, freed with its arrays once hypre holds its own copy: kept, it was a resumed run's second
    // copy of the rows (at 500,000 nodes about 80 MB).
    const SparseMatrixRM loaded = Eigen::Map<const SparseMatrixRM>(
        rows, rows, static_cast<Eigen::Index>(values.size()), outer.data(), inner.data(), values.data());
    for (auto* v : {&outer, &inner}) std::vector<int>().swap(*v);
    std::vector<double>().swap(values);
    set_up_preconditioner(CsrOperator(loaded));
    kept_rows_ = rows;
  }

 private:
  // The kept matrix goes into the archive straight from hypre's rows, in the layout that
  // StateArchive::values reads back (a count, then the entries): a copy of it first would double the
  // memory a checkpoint takes. A fallback state leaves the hierarchy out (StateArchive::Use).
  void write_kept_hierarchy(StateArchive& a) const {
    int rows = a.for_checkpoint() ? kept_rows_ : 0;
    int iteration_limit = kept_iteration_limit_;
    a.value(rows);
    a.value(iteration_limit);
    std::vector<int> unknown_of_id = rows > 0 ? kept_unknown_of_id_ : std::vector<int>{};
    a.values(unknown_of_id);
    std::vector<std::pair<int, double>> row;
    std::uint64_t count = static_cast<std::uint64_t>(rows > 0 ? rows + 1 : 0);
    a.value(count);
    int entries = 0;
    if (rows > 0) a.value(entries);
    for (int i = 0; i < rows; ++i) {
      entries += static_cast<int>(kept_row(i, row).size());
      a.value(entries);
    }
    const auto write_row_parts = [&](auto part) {
      std::uint64_t n = static_cast<std::uint64_t>(entries);
      a.value(n);
      for (int i = 0; i < rows; ++i)
        for (const auto& entry : kept_row(i, row)) {
          auto v = part(entry);
          a.value(v);
        }
    };
    write_row_parts([](const std::pair<int, double>& e) { return e.first; });
    write_row_parts([](const std::pair<int, double>& e) { return e.second; });
  }

  // Row i of the kept matrix, sorted by column as it was given to hypre (hypre puts the diagonal first).
  const std::vector<std::pair<int, double>>& kept_row(int i, std::vector<std::pair<int, double>>& row) const {
    HYPRE_Int size = 0;
    HYPRE_BigInt* columns = nullptr;
    HYPRE_Complex* entries = nullptr;
    HYPRE_ParCSRMatrixGetRow(A_par_, i, &size, &columns, &entries);
    row.clear();
    for (HYPRE_Int k = 0; k < size; ++k) row.emplace_back(static_cast<int>(columns[k]), entries[k]);
    HYPRE_ParCSRMatrixRestoreRow(A_par_, i, &size, &columns, &entries);
    std::sort(row.begin(), row.end());
    return row;
  }

  // hypre's copy of A's rows (or of its preconditioner's), b and x as the right-hand side and first
  // guess. The rows are read in blocks, twice (their lengths, then the rows): hypre's copy is then the
  // only whole matrix that the set-up takes.
  void make_hypre_system(const LinearOperator& A, bool preconditioner_rows, const double* b_in, const double* x_in) {
    const int n = static_cast<int>(A.rows());
    const auto append = [&](int first, int end, std::vector<int>& lengths, std::vector<int>& columns,
                            std::vector<double>& values) {
      if (preconditioner_rows) A.append_preconditioner_rows(first, end, lengths, columns, values);
      else A.append_rows(first, end, lengths, columns, values);
    };
    // Blocks of 4096 rows: their staging (each row in room of its list, then packed) is then 1-2 MB;
    // at 32,768 rows it was 19 MB, an eighth of the panel's peak at 2 mm.
    constexpr int kBlock = 4096;
    std::vector<int> row_sizes, columns, rows_of_block;
    std::vector<double> values;
    row_sizes.reserve(static_cast<std::size_t>(n));
    for (int first = 0; first < n; first += kBlock) {
      append(first, std::min(n, first + kBlock), row_sizes, columns, values);
      columns.clear();
      values.clear();
    }
    std::vector<int> off_diagonal_sizes(n, 0);  // one rank: all diagonal block

    last_ = std::make_unique<HypreObjects>();
    HypreObjects& h = *last_;
    HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &h.A);
    HYPRE_IJMatrixSetObjectType(h.A, HYPRE_PARCSR);
    HYPRE_IJMatrixSetDiagOffdSizes(h.A, row_sizes.data(), off_diagonal_sizes.data());
    HYPRE_IJMatrixInitialize(h.A);
    std::vector<int> block_sizes;
    for (int first = 0; first < n; first += kBlock) {
      const int end = std::min(n, first + kBlock);
      block_sizes.clear();
      columns.clear();
      values.clear();
      append(first, end, block_sizes, columns, values);
      rows_of_block.resize(static_cast<std::size_t>(end - first));
      std::iota(rows_of_block.begin(), rows_of_block.end(), first);
      HYPRE_IJMatrixSetValues(h.A, end - first, block_sizes.data(), rows_of_block.data(), columns.data(), values.data());
    }
    HYPRE_IJMatrixAssemble(h.A);
    for (auto* v : {&row_sizes, &block_sizes, &columns, &off_diagonal_sizes, &rows_of_block}) std::vector<int>().swap(*v);
    std::vector<double>().swap(values);  // freed before the hierarchy is built
    h.b = make_vector(n, b_in);
    h.x = make_vector(n, x_in);
    HYPRE_IJMatrixGetObject(h.A, reinterpret_cast<void**>(&A_par_));
    HYPRE_IJVectorGetObject(h.b, reinterpret_cast<void**>(&b_par_));
    HYPRE_IJVectorGetObject(h.x, reinterpret_cast<void**>(&x_par_));
    h.amg = make_amg_preconditioner();
  }

  // hypre's A, its hierarchy and PCG, with b and x as the right-hand side and first guess.
  void set_up(const LinearOperator& A, const Eigen::VectorXd& b_in, const Eigen::VectorXd& x_out, double tolerance) {
    make_hypre_system(A, false, b_in.data(), x_out.data());
    HypreObjects& h = *last_;
    HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &h.pcg);
    HYPRE_PCGSetTol(h.pcg, tolerance);
    HYPRE_PCGSetTwoNorm(h.pcg, 1);  // stop on |r|_2 / |b|_2, the residual we report
    HYPRE_PCGSetRecomputeResidual(h.pcg, 1);  // check it on the true residual, not the recursive one
    HYPRE_PCGSetMaxIter(h.pcg, 1000);
    HYPRE_PCGSetPrintLevel(h.pcg, 0);
    HYPRE_PCGSetPrecond(h.pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                        reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), h.amg);
    HYPRE_ParCSRPCGSetup(h.pcg, A_par_, b_par_, x_par_);
  }

  // The hierarchy alone, of A's preconditioner rows, for solve_continued's CG on A's action (no PCG
  // object, whose three work vectors would be unused); b and x are the V-cycle's.
  void set_up_preconditioner(const LinearOperator& A) {
    const OneHypreThread one_thread;
    make_hypre_system(A, true, nullptr, nullptr);
    matrix_ = nullptr;  // no solve_again on these rows
    HYPRE_BoomerAMGSetup(last_->amg, A_par_, b_par_, x_par_);
  }

 private:
  LinearSolveReport finish_solve(const LinearOperator& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                 double tolerance, LinearSolveReport& report) {
    HYPRE_ParCSRPCGSolve(last_->pcg, A_par_, b_par_, x_par_);
    HYPRE_ClearAllErrors();  // not converging sets hypre's error flag; the report says so instead
    HYPRE_Int iterations = 0;
    HYPRE_PCGGetNumIterations(last_->pcg, &iterations);
    const int n = static_cast<int>(b.size());
    std::copy(local_values(x_par_), local_values(x_par_) + n, x.data());
    report.iterations = iterations;
    report.relative_residual = relative_residual(A, b, x);
    report.converged = std::isfinite(report.relative_residual) && report.relative_residual <= tolerance;
    return report;
  }

  double tolerance_;
  std::unique_ptr<HypreAmgSolver> second_;  // solve_two's second system, on its own hierarchy
  // The objects of the last solve, kept for solve_again (destroyed by the next solve or with us).
  std::unique_ptr<HypreObjects> last_;
  const SparseMatrixRM* matrix_ = nullptr;
  SparseMatrixRM compressed_;
  // solve_continued's kept hierarchy (that of last_): its unknown for each id, its size, and the
  // iterations beyond which it is set up again (its V-cycles work in b_par_ and x_par_).
  std::vector<int> kept_unknown_of_id_, kept_of_unknown_;
  int kept_rows_ = 0, kept_iteration_limit_ = 0;
  HYPRE_ParCSRMatrix A_par_ = nullptr;
  HYPRE_ParVector b_par_ = nullptr, x_par_ = nullptr;
};

}  // namespace

namespace detail {
std::unique_ptr<PressureLinearSolver> make_hypre_amg_solver(double tolerance) {
  return std::make_unique<HypreAmgSolver>(tolerance);
}
}  // namespace detail

}  // namespace lcmsph

#endif  // LCMSPH_HAVE_HYPRE
