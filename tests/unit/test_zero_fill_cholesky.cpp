// Incomplete Cholesky with zero fill (src/solvers/zero_fill_cholesky.hpp): its defining properties,
// checked against exact products and factorisations, and the CG's fall-back where it breaks down.
#include <gtest/gtest.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>
#include <Eigen/SparseCholesky>

#include <random>
#include <vector>

#include "solvers/linear_solver.hpp"
#include "solvers/zero_fill_cholesky.hpp"

namespace lcmsph {
namespace {

SparseMatrixRM from_triplets(int n, const std::vector<Eigen::Triplet<double>>& t) {
  SparseMatrixRM A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// A graph Laplacian of random points (conductances g_ij = 1 / (0.2 + d_ij) within a radius) plus a
// small positive diagonal: a Stieltjes matrix like the SPH pressure system, with irregular rows.
SparseMatrixRM random_point_laplacian(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) {
    x[i] = u(rng);
    y[i] = u(rng);
  }
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> diagonal(n, 0.01);
  const double radius = 0.09;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double d = std::hypot(x[i] - x[j], y[i] - y[j]);
      if (j == i || d >= radius) continue;
      const double g = 1.0 / (0.2 + d);
      t.emplace_back(i, j, -g);
      diagonal[i] += g;
    }
  }
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, diagonal[i]);
  return from_triplets(n, t);
}

Eigen::MatrixXd factor_product(const ZeroFillCholesky& f, Eigen::Index n) {
  // Column k of (L L^T)^-1 is solve(e_k); invert that to get L L^T (small n only).
  Eigen::MatrixXd inverse(n, n);
  for (Eigen::Index k = 0; k < n; ++k) inverse.col(k) = f.solve(Eigen::VectorXd::Unit(n, k));
  return inverse.inverse();
}

// A banded matrix whose exact Cholesky factor has no fill (tridiagonal): IC(0) is the exact factor, and
// its solve is A^-1.
TEST(ZeroFillCholesky, IsTheExactFactorWhereCholeskyHasNoFill) {
  const int n = 200;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0 + 0.01 * i);
    if (i > 0) {
      t.emplace_back(i, i - 1, -1.0 - 0.001 * i);
      t.emplace_back(i - 1, i, -1.0 - 0.001 * i);
    }
  }
  const SparseMatrixRM A = from_triplets(n, t);
  ZeroFillCholesky f;
  f.compute(A);
  ASSERT_EQ(f.info(), Eigen::Success);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 3.0);
  const Eigen::VectorXd x = f.solve(b);
  EXPECT_LT((A * x - b).norm() / b.norm(), 1e-13);
}

// IC(0)'s definition: (L L^T)_ij = A_ij on A's pattern (the dropped fill lies off it), on an irregular
// Stieltjes matrix; the factor ignores an upper triangle and reads an uncompressed matrix alike.
TEST(ZeroFillCholesky, ReproducesTheMatrixOnItsPattern) {
  const SparseMatrixRM A = random_point_laplacian(150, 3u);
  ZeroFillCholesky f;
  f.compute(A);
  ASSERT_EQ(f.info(), Eigen::Success);
  const Eigen::MatrixXd LLt = factor_product(f, A.rows());
  const Eigen::MatrixXd dense = Eigen::MatrixXd(A);
  double worst = 0.0, fill = 0.0;
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols(); ++j) {
      const double scale = std::sqrt(dense(i, i) * dense(j, j));
      if (dense(i, j) != 0.0) worst = std::max(worst, std::abs(LLt(i, j) - dense(i, j)) / scale);
      else fill = std::max(fill, std::abs(LLt(i, j)) / scale);
    }
  EXPECT_LT(worst, 1e-10);
  EXPECT_GT(fill, 1e-4);  // and it is incomplete: L L^T differs from A off the pattern

  SparseMatrixRM lower = A.triangularView<Eigen::Lower>();
  lower.reserve(Eigen::VectorXi::Constant(lower.rows(), 3));
  ASSERT_FALSE(lower.isCompressed());
  ZeroFillCholesky g;
  g.compute(lower);
  ASSERT_EQ(g.info(), Eigen::Success);
  const Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(A.rows(), 1.0, 2.0);
  EXPECT_LT((f.solve(r) - g.solve(r)).norm(), 1e-14 * f.solve(r).norm());
}

// Kershaw's matrix: SPD, but IC(0) meets a negative pivot. compute() says so, and the CG solver falls
// back to Eigen's shifted incomplete Cholesky and still solves the system.
TEST(ZeroFillCholesky, ReportsBreakdownAndTheSolverFallsBack) {
  const SparseMatrixRM A = from_triplets(4, {{0, 0, 3}, {0, 1, -2}, {0, 3, 2}, {1, 0, -2}, {1, 1, 3}, {1, 2, -2},
                                             {2, 1, -2}, {2, 2, 3}, {2, 3, -2}, {3, 0, 2}, {3, 2, -2}, {3, 3, 3}});
  // SPD: its exact Cholesky factorisation exists.
  const Eigen::SparseMatrix<double> Acol = A;
  ASSERT_EQ(Eigen::SimplicialLLT<Eigen::SparseMatrix<double>>(Acol).info(), Eigen::Success);
  ZeroFillCholesky f;
  f.compute(A);
  EXPECT_EQ(f.info(), Eigen::NumericalIssue);

  auto solver = make_linear_solver(LinearSolverKind::cg, 1e-12, 4);
  const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(4, 1.0, 4.0);
  Eigen::VectorXd x;
  const LinearSolveReport r = solver->solve(A, A * u, x);
  EXPECT_TRUE(r.converged);
  EXPECT_LT((x - u).norm(), 1e-9);
}

// Against Eigen's exact sparse Cholesky on the random Laplacian: the preconditioned CG converges to
// the same solution, in fewer iterations than with no factor at all.
TEST(ZeroFillCholesky, PreconditionsCgOnAnIrregularLaplacian) {
  const SparseMatrixRM A = random_point_laplacian(1500, 5u);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 1.0);
  const Eigen::SparseMatrix<double> Acol = A;
  const Eigen::VectorXd exact = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>(Acol).solve(b);
  auto solver = make_linear_solver(LinearSolverKind::cg, 1e-10, A.rows());
  Eigen::VectorXd x;
  const LinearSolveReport r = solver->solve(A, b, x);
  ASSERT_TRUE(r.converged);
  EXPECT_LT((x - exact).norm() / exact.norm(), 1e-7);
  Eigen::ConjugateGradient<SparseMatrixRM, Eigen::Lower | Eigen::Upper, Eigen::IdentityPreconditioner> plain;
  plain.setTolerance(1e-10);
  plain.compute(A);
  const Eigen::VectorXd y = plain.solve(b);
  EXPECT_LT(2 * r.iterations, plain.iterations()) << r.iterations << " vs " << plain.iterations();
}

}  // namespace
}  // namespace lcmsph
