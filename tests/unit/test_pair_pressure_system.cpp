// The fixed-particle Darcy solver's matrix-free pressure system (physics/pair_pressure_system): the
// sparser rows its AMG preconditioner is built from, and a solve through them of the whole system.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include <cmath>
#include <vector>

#include "physics/darcy_pressure_system.hpp"
#include "physics/pair_pressure_system.hpp"
#include "solvers/linear_solver.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"

namespace {

using namespace lcmsph;

constexpr double kDx = 1e-3;
constexpr double kRho = 1000.0;
constexpr int kSide = 40;

// A square of resin on the lattice with the Darcy conductances of the quartic kernel at h = 1.5 dx
// (20 pairs a particle inside), its first three columns at a known pressure of 1e5 Pa (a gate) and
// the rest unknown.
struct LatticeSystem {
  Particles P;
  NeighbourLists lists;
  PairConductances g;
  PressureRoles roles;
};

LatticeSystem lattice_system() {
  LatticeSystem s;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i)
      s.P.push_back((i + 0.5) * kDx, (j + 0.5) * kDx, 0.0, 0.0, kRho, kRho * kDx * kDx, ParticleKind::resin, 0);
  const Kernel kernel(KernelType::quartic, 1.5 * kDx, 2);
  NeighbourSearchOptions options;
  options.radius = kernel.support();
  s.lists = find_neighbours(s.P.x, s.P.y, options);
  PairKernels kernels;
  compute_pair_kernels(s.P, s.lists, kernel, kernels);
  std::vector<double> volume;
  laplacian_volumes(s.P, s.lists, kernels, kernel.value(0.0), lattice_kernel_sum(kernel, kDx), volume);
  pair_conductances(s.P, s.lists, kernels, std::vector<double>(s.P.size(), 1e-8), {}, {}, volume,
                    laplacian_normalisation(kernel, kDx), s.g);
  s.roles.unknown.assign(s.P.size(), kKnown);
  s.roles.offset.assign(s.P.size(), 0.0);
  for (std::size_t i = 0; i < s.P.size(); ++i) {
    if (s.P.x[i] < 3.0 * kDx) s.roles.offset[i] = 1e5;
    else s.roles.unknown[i] = static_cast<int>(s.roles.unknowns++);
  }
  return s;
}

SparseMatrixRM rows_of(const LinearOperator& A, bool preconditioner) {
  std::vector<int> lengths, columns;
  std::vector<double> values;
  if (preconditioner) A.append_preconditioner_rows(0, A.rows(), lengths, columns, values);
  else A.append_rows(0, A.rows(), lengths, columns, values);
  std::vector<Eigen::Triplet<double>> entries;
  std::size_t e = 0;
  for (std::size_t r = 0; r < lengths.size(); ++r)
    for (int k = 0; k < lengths[r]; ++k, ++e) entries.emplace_back(static_cast<int>(r), columns[e], values[e]);
  SparseMatrixRM M(A.rows(), A.rows());
  M.setFromTriplets(entries.begin(), entries.end());
  return M;
}

// M keeps A's pairs between unknowns closer than the reach, with A's values, and drops the others from
// its off-diagonal and its diagonal alike; the pairs to known values all stay on the diagonal. So M is
// symmetric, a Laplacian plus the known couplings, and an interior row has 13 entries instead of 21.
TEST(PairPressureSystem, PreconditionerRowsKeepThePairsWithinTheReachAndEveryKnownCoupling) {
  const LatticeSystem s = lattice_system();
  const double reach = 2.1 * kDx;
  PairPressureSystem system;
  Eigen::VectorXd b;
  system.prepare(s.P, s.lists, s.g, s.roles, Vec2{0.0, 0.0}, b, reach);
  const SparseMatrixRM A = rows_of(system, false), M = rows_of(system, true);
  std::vector<Eigen::Index> particle_of(static_cast<std::size_t>(A.rows()));
  for (std::size_t i = 0; i < s.P.size(); ++i)
    if (s.roles.unknown[i] >= 0) particle_of[static_cast<std::size_t>(s.roles.unknown[i])] = static_cast<Eigen::Index>(i);
  const auto distance = [&](Eigen::Index u, Eigen::Index v) {
    const std::size_t i = static_cast<std::size_t>(particle_of[static_cast<std::size_t>(u)]);
    const std::size_t j = static_cast<std::size_t>(particle_of[static_cast<std::size_t>(v)]);
    return std::hypot(s.P.x[i] - s.P.x[j], s.P.y[i] - s.P.y[j]);
  };
  EXPECT_LT((SparseMatrixRM(M.transpose()) - M).norm(), 1e-12 * M.norm());
  int interior_rows = 0;
  for (Eigen::Index u = 0; u < A.rows(); ++u) {
    double dropped = 0.0;
    int kept = 0;
    for (SparseMatrixRM::InnerIterator a(A, u); a; ++a) {
      if (a.col() == u) continue;
      if (distance(u, a.col()) < reach) {
        EXPECT_EQ(M.coeff(u, a.col()), a.value()) << "row " << u;
        ++kept;
      } else {
        EXPECT_EQ(M.coeff(u, a.col()), 0.0) << "row " << u;
        dropped -= a.value();
      }
    }
    EXPECT_EQ(M.row(u).nonZeros(), kept + 1) << "row " << u;
    EXPECT_NEAR(M.coeff(u, u), A.coeff(u, u) - dropped, 1e-12 * A.coeff(u, u)) << "row " << u;
    if (A.row(u).nonZeros() == 21) {
      ++interior_rows;
      EXPECT_EQ(M.row(u).nonZeros(), 13);
    }
  }
  EXPECT_GT(interior_rows, 900);
}

// The AMG hierarchy of the sparser rows preconditions CG on the whole operator: the solution is A's
// (against a direct factorisation of A's rows), to the tolerance, in at most twice the iterations
// that a hierarchy of A's own rows takes.
TEST(PairPressureSystem, AmgOnThePreconditionerRowsSolvesTheWholeSystem) {
  if (!amg_available()) GTEST_SKIP() << "built without hypre";
  const LatticeSystem s = lattice_system();
  const double tolerance = 1e-10;
  std::vector<int> ids(s.roles.unknowns);
  for (std::size_t u = 0; u < ids.size(); ++u) ids[u] = static_cast<int>(u);
  int iterations[2] = {0, 0};
  for (const double reach : {0.0, 2.1 * kDx}) {
    PairPressureSystem system;
    Eigen::VectorXd b;
    system.prepare(s.P, s.lists, s.g, s.roles, Vec2{0.0, 0.0}, b, reach);
    const SparseMatrixRM A = rows_of(system, false);
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> direct{Eigen::SparseMatrix<double>(A)};
    const Eigen::VectorXd exact = direct.solve(b);
    auto solver = make_linear_solver(LinearSolverKind::amg, tolerance, ids.size());
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const LinearSolveReport r = solver->solve_continued(system, b, x, ids, static_cast<int>(ids.size()));
    ASSERT_TRUE(r.converged) << "reach " << reach;
    EXPECT_LE((b - A * x).norm(), tolerance * b.norm()) << "reach " << reach;
    EXPECT_LT((x - exact).lpNorm<Eigen::Infinity>(), 1e-6 * exact.lpNorm<Eigen::Infinity>()) << "reach " << reach;
    iterations[reach > 0.0] = r.iterations;
  }
  std::printf("[ amg ] iterations from rest, all rows / rows within 2.1 dx: %d / %d\n", iterations[0], iterations[1]);
  EXPECT_LE(iterations[1], 2 * iterations[0]);
}

// The lists without the pairs of conductance 0: an interior node keeps the 20 pairs of the quartic's
// positive weights (the search's 28: its 4 diagonal pairs at 2 sqrt(2) dx are in the clipped tail, the
// 4 at 3 dx on the support's edge), each row the same nonzero entries, and A x the same bits.
TEST(PairPressureSystem, PairsWithoutConductanceLeaveTheListsAndNothingElseChanges) {
  const LatticeSystem full = lattice_system();
  LatticeSystem dropped = lattice_system();
  drop_pairs_without_conductance(dropped.lists, dropped.g);
  const std::size_t interior = static_cast<std::size_t>(kSide / 2 * kSide + kSide / 2);
  EXPECT_EQ(full.lists.count(interior), 28u);
  EXPECT_EQ(dropped.lists.count(interior), 20u);
  ASSERT_EQ(dropped.g.size(), dropped.lists.indices.size());
  for (float g : dropped.g) ASSERT_NE(g, 0.0f);
  std::size_t nonzero = 0;
  for (float g : full.g) nonzero += g != 0.0f;
  EXPECT_EQ(dropped.g.size(), nonzero);
  PairPressureSystem a, b;
  Eigen::VectorXd rhs_a, rhs_b;
  a.prepare(full.P, full.lists, full.g, full.roles, Vec2{0.0, -9.81 * kRho}, rhs_a);
  b.prepare(dropped.P, dropped.lists, dropped.g, dropped.roles, Vec2{0.0, -9.81 * kRho}, rhs_b);
  EXPECT_EQ(rhs_a, rhs_b);
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(a.rows(), 1.0, 2.0);
  Eigen::VectorXd ya, yb;
  a.apply(x, ya);
  b.apply(x, yb);
  EXPECT_EQ(ya, yb);
  SparseMatrixRM rows_a = rows_of(a, false), rows_b = rows_of(b, false);
  rows_a.prune(0.0);
  rows_b.prune(0.0);
  EXPECT_EQ(rows_a.nonZeros(), rows_b.nonZeros());
  EXPECT_EQ((SparseMatrixRM(rows_a - rows_b)).norm(), 0.0);
}

}  // namespace
