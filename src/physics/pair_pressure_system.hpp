#pragma once
// The Darcy pressure system of darcy_pressure_system.hpp without its matrix: A x, A's diagonal and its
// rows computed from the pairs' conductances and the roles each time they are asked for. For the
// fixed-particle solver, whose assembled matrix would be, with hypre's copy of it for the kept AMG
// hierarchy, its largest array twice over (at 512,000 nodes 130 MB each): the pairs it holds anyway
// carry the same numbers. The rows are those assemble_pressure_system builds (physics/pressure_rows);
// A x sums each row's pairs in list order.
#include <vector>

#include <Eigen/Core>

#include "common/linear_operator.hpp"
#include "common/vec2.hpp"
#include "physics/darcy_pressure_system.hpp"
#include "physics/pressure_rows.hpp"

namespace lcmsph {

class PairPressureSystem final : public LinearOperator {
 public:
  // This step's system over `roles.unknowns` unknowns, and its right-hand side into b. The particles,
  // lists, conductances and roles are read until the next prepare(), and must stay unchanged.
  // preconditioner_within > 0: the preconditioner's rows keep only the pairs closer than it (see
  // append_preconditioner_rows); 0: they are the rows.
  void prepare(const Particles& particles, const NeighbourLists& lists, const PairConductances& g,
               const PressureRoles& roles, Vec2 rho_g, Eigen::VectorXd& b, double preconditioner_within = 0.0);

  Eigen::Index rows() const override { return diagonal_.size(); }
  void apply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const override;
  double diagonal(Eigen::Index row) const override { return diagonal_[row]; }
  void append_rows(Eigen::Index first, Eigen::Index end, std::vector<int>& lengths, std::vector<int>& columns,
                   std::vector<double>& values) const override;
  // The rows of the pairs closer than preconditioner_within only (and every pair to a known value, which
  // adds to the diagonal alone): on smooth fields both are Laplacians, of conductivities some multiple
  // apart, so that an AMG hierarchy of the sparser rows still preconditions A, and holds fewer entries.
  void append_preconditioner_rows(Eigen::Index first, Eigen::Index end, std::vector<int>& lengths,
                                  std::vector<int>& columns, std::vector<double>& values) const override;
  const SparseMatrixRM& matrix() const override;

 private:
  const Particles* particles_ = nullptr;
  const NeighbourLists* lists_ = nullptr;
  const PairConductances* g_ = nullptr;
  const PressureRoles* roles_ = nullptr;
  Vec2 rho_g_{0.0, 0.0};
  double preconditioner_within_ = 0.0;
  int threads_ = 1;  // apply()'s: the step's, taken at prepare()
  TiedParticles tied_;
  Eigen::VectorXd diagonal_;
  Eigen::Index rows_of_system() const { return diagonal_.size(); }
  void append_rows_within(Eigen::Index first, Eigen::Index end, std::vector<int>& lengths, std::vector<int>& columns,
                          std::vector<double>& values, double within) const;
  mutable std::vector<std::vector<int>> slots_;  // build_row's, one per unknown, one set per thread
  mutable std::vector<double> shifted_x_;  // apply()'s x with a 0 in front
  mutable SparseMatrixRM matrix_;         // matrix(): assembled at its first call after prepare()
  mutable bool assembled_ = false;
};

}  // namespace lcmsph
