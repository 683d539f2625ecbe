// Case 1 of docs/cases.md (paper section 6.1) at the paper's resolution (dx = 1 mm, quartic kernel) for its
// first 0.5 s (21 % filled, long before resin reaches a vent at about 1.4 s):
// - the wetted area grows as U w t (Fig. 5: slope U w / A = 1 / 2.4 s) within 1 %. The gate turns a
//   whole row of 20 buffer particles into resin every dx / U = 0.02 s, so the wetted area is a staircase
//   of steps of 20 dx^2 (0.83 % of the mold) about U w t; it is compared averaged over one row period;
// - the front is left-right symmetric about the gate's centre line x = 4 cm within one spacing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "case/case_loader.hpp"
#include "solvers/wcsph_solver.hpp"

namespace {

using lcmsph::ParticleKind;

constexpr double kDx = 1e-3, kCentre = 0.04;
constexpr double kFillTime = 0.08 * 0.03 / (0.05 * 0.02);  // A / (U w) = 2.4 s

// Extent of the resin per band of width dx across `along` (rows: x extent per y band; columns: lowest y
// per x band), keyed by the band index.
struct Extent { double lo = 1e300, hi = -1e300; };

std::map<long, Extent> row_extents(const lcmsph::Particles& P) {
  std::map<long, Extent> rows;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    Extent& e = rows[std::lround(std::floor(P.y[i] / kDx))];
    e.lo = std::min(e.lo, P.x[i]);
    e.hi = std::max(e.hi, P.x[i]);
  }
  return rows;
}

std::map<long, double> column_bottoms(const lcmsph::Particles& P) {
  std::map<long, double> columns;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const long c = std::lround(std::floor(P.x[i] / kDx));
    auto [it, inserted] = columns.try_emplace(c, P.y[i]);
    if (!inserted) it->second = std::min(it->second, P.y[i]);
  }
  return columns;
}

TEST(SingleGate, WettedAreaGrowsAtUwAndTheFrontIsSymmetric) {
  lcmsph::WcsphSolver solver(lcmsph::load_case(std::string(LCMSPH_EXAMPLES) + "/paper/case1_single_gate.toml",
                                               {"simulation.end_time=0.5"}));
  ASSERT_NEAR(solver.derived().fill_time_lower_bound, 2.4, 1e-12);
  const double period = kDx / 0.05;
  for (double t_check : {0.125, 0.25, 0.5}) {
    while (solver.time() < t_check - 0.5 * period) {
      solver.step();
      if (solver.steps() % 200 == 0) { ASSERT_EQ(solver.check_health(0.05), ""); }
    }
    double sum = 0.0, t_sum = 0.0;
    long samples = 0;
    while (solver.time() < t_check + 0.5 * period) {
      solver.step();
      sum += solver.filled_fraction();
      t_sum += solver.time();
      ++samples;
    }
    const lcmsph::FlowDiagnostics d = solver.diagnostics();
    const double mean = sum / samples, expected = t_sum / samples / kFillTime;
    std::printf("[ single gate ] t = %.3f s: wetted %.5f (mean over a row period %.5f), U w t / A %.5f (%+.2f %%)\n",
                d.time, d.filled_fraction, mean, expected, 100 * (mean / expected - 1));
    EXPECT_NEAR(mean, expected, 0.01 * expected) << "at t = " << d.time;
    EXPECT_EQ(d.vented_volume, 0.0);
    EXPECT_EQ(d.leaked_particles, 0u);

    double worst_row = 0.0, worst_column = 0.0;
    for (const auto& [band, e] : row_extents(solver.particles()))
      worst_row = std::max(worst_row, std::abs((e.hi - kCentre) - (kCentre - e.lo)));
    const std::map<long, double> bottoms = column_bottoms(solver.particles());
    for (const auto& [column, y] : bottoms) {
      const long mirror = std::lround(2 * kCentre / kDx) - 1 - column;  // band [c, c+1) dx mirrors to [m, m+1)
      const auto other = bottoms.find(mirror);
      ASSERT_NE(other, bottoms.end()) << "column " << column << " has resin, its mirror " << mirror << " none";
      worst_column = std::max(worst_column, std::abs(y - other->second));
    }
    std::printf("[ single gate ]   asymmetry: rows %.3f mm (x extent), columns %.3f mm (front depth)\n",
                1e3 * worst_row, 1e3 * worst_column);
    EXPECT_LE(worst_row, kDx);
    EXPECT_LE(worst_column, kDx);
  }
}

}  // namespace
