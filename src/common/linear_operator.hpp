#pragma once
// A symmetric positive definite system's matrix as the iterative solvers use it: its action, its
// diagonal and its rows. An operator may hold the matrix (CsrOperator) or compute all three from
// something smaller (the fixed-particle Darcy solver's pairs, physics/pair_pressure_system.hpp), so
// that a solver whose preconditioner holds its own copy of the matrix (hypre's AMG) is not given a
// second one to keep.
#include <Eigen/Sparse>

#include <vector>

namespace lcmsph {

using SparseMatrixRM = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

class LinearOperator {
 public:
  virtual ~LinearOperator() = default;
  virtual Eigen::Index rows() const = 0;
  virtual void apply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const = 0;  // y = A x
  virtual double diagonal(Eigen::Index row) const = 0;
  // Rows first .. end - 1 appended as CSR: each row's length, then its columns (sorted) and values.
  virtual void append_rows(Eigen::Index first, Eigen::Index end, std::vector<int>& lengths, std::vector<int>& columns,
                           std::vector<double>& values) const = 0;
  // The same for the rows of a sparser SPD matrix close to this one, for a preconditioner to be built
  // from (an AMG hierarchy then holds fewer entries per row); by default the rows themselves.
  virtual void append_preconditioner_rows(Eigen::Index first, Eigen::Index end, std::vector<int>& lengths,
                                          std::vector<int>& columns, std::vector<double>& values) const {
    append_rows(first, end, lengths, columns, values);
  }
  // The whole matrix, compressed, for a solver that factors it (an incomplete Cholesky); an operator
  // that holds none assembles it at the first call.
  virtual const SparseMatrixRM& matrix() const = 0;
};

// The operator of a matrix held in CSR (compressed, sorted columns), which must outlive it.
class CsrOperator final : public LinearOperator {
 public:
  explicit CsrOperator(const SparseMatrixRM& A) : A_(A) {}
  Eigen::Index rows() const override { return A_.rows(); }
  void apply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const override { y = A_ * x; }
  double diagonal(Eigen::Index row) const override { return A_.coeff(row, row); }
  void append_rows(Eigen::Index first, Eigen::Index end, std::vector<int>& lengths, std::vector<int>& columns,
                   std::vector<double>& values) const override {
    for (Eigen::Index r = first; r < end; ++r) {
      lengths.push_back(static_cast<int>(A_.outerIndexPtr()[r + 1] - A_.outerIndexPtr()[r]));
      for (int e = A_.outerIndexPtr()[r]; e < A_.outerIndexPtr()[r + 1]; ++e) {
        columns.push_back(A_.innerIndexPtr()[e]);
        values.push_back(A_.valuePtr()[e]);
      }
    }
  }
  const SparseMatrixRM& matrix() const override { return A_; }

 private:
  const SparseMatrixRM& A_;
};

}  // namespace lcmsph
