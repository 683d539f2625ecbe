#pragma once
// Incomplete Cholesky with zero fill, IC(0) (Meijerink & van der Vorst 1977): L L^T ~ A with L on the
// pattern of A's lower triangle, as a preconditioner for Eigen's conjugate gradient.
//
// Why not Eigen's IncompleteCholesky: that one is Lin & More's ICFS, which computes each column's whole
// fill and keeps its largest entries (std::list bookkeeping); on the Darcy solver's SPH Laplacians
// (1,200-2,800 unknowns, 24 nonzeros a row) its set-up costs 2.0-2.8 ms, four to five times IC(0)'s
// 0.5-0.6 ms, for 2 fewer CG iterations in 25, and it was 55 % of case 1's pressure solve. Eigen has
// no IC(0); PETSc's ICC(0) sets up as fast but is not thread-safe (the density correction's CG runs
// beside the pressure's on the same factor) and brings 62 Debian packages.
//
// The SPH Laplacian is a Stieltjes matrix (SPD, off-diagonals -g_ij <= 0), for which IC(0) exists
// (every pivot positive); compute() reports NumericalIssue on any other matrix whose pivots fail, and
// the caller falls back to a factorisation that shifts its diagonal.
#include <Eigen/Core>

#include <vector>

#include "solvers/linear_solver.hpp"

namespace lcmsph {

class ZeroFillCholesky {
 public:
  // Reads A's lower triangle (row-major, sorted column indices, compressed or not; an upper triangle
  // stored beside it is ignored). Keeps its buffers from call to call.
  void compute(const SparseMatrixRM& A);
  Eigen::ComputationInfo info() const { return info_; }

  // z = (L L^T)^-1 r. Const and without shared scratch: two CGs may apply one factor at once.
  Eigen::VectorXd solve(const Eigen::VectorXd& r) const;

  Eigen::Index rows() const { return n_; }

 private:
  Eigen::Index n_ = 0;
  Eigen::ComputationInfo info_ = Eigen::InvalidInput;
  // The strictly lower part of L, row by row (CSR), and 1 / L_ii.
  std::vector<int> row_start_, column_;
  std::vector<double> value_, inverse_diagonal_;
  std::vector<double> row_values_;  // compute()'s dense copy of the current row of L (zero elsewhere)
};

}  // namespace lcmsph
