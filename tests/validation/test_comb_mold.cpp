// Case 2 of docs/cases.md (paper section 6.2, Figs. 8-10): the comb mold, 8 x 6 cm with three circular
// cavities and five branches, at 2.5 mm (every edge of the reconstruction is a multiple of 2.5 mm, so
// each 1 cm branch holds 4 particle columns; the paper's 1 mm takes 60 times longer), with the
// examples' Wendland C2 kernel (see the case files: the quartic pairs particles on this mold):
// - one gate: resin reaches the centre branch first, and the centre branch holds more resin than any
//   other while the outer branches are still (nearly) dry;
// - three gates: the centre gate's pressure is above the side gates' (time average once established).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "case/case_loader.hpp"
#include "solvers/wcsph_solver.hpp"

namespace {

using lcmsph::ParticleKind;

constexpr double kSpacing = 2.5e-3;
constexpr double kBranchTop = 0.025;                                      // branches: y < 2.5 cm
constexpr std::array<std::array<double, 2>, 5> kBranches = {{{0.0, 0.01}, {0.0175, 0.0275}, {0.035, 0.045},
                                                             {0.0525, 0.0625}, {0.07, 0.08}}};

lcmsph::WcsphSolver comb(const char* file, double end_time) {
  return lcmsph::WcsphSolver(lcmsph::load_case(std::string(LCMSPH_EXAMPLES) + "/paper/" + file,
                                               {"sph.spacing=" + std::to_string(kSpacing),  // kernel: wendland_c2, from the file
                                                "simulation.end_time=" + std::to_string(end_time)}));
}

// Resin volume in each branch over the branch's area (1 cm x 2.5 cm).
std::array<double, 5> branch_fill(const lcmsph::Particles& P) {
  std::array<double, 5> fill{};
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin || P.y[i] >= kBranchTop) continue;
    for (std::size_t b = 0; b < kBranches.size(); ++b)
      if (P.x[i] > kBranches[b][0] && P.x[i] < kBranches[b][1]) fill[b] += P.m[i] / P.rho[i];
  }
  for (double& f : fill) f /= 0.01 * kBranchTop;
  return fill;
}

TEST(CombMold, OneGateFillsTheCentreBranchFirst) {
  lcmsph::WcsphSolver solver = comb("case2_comb_one_gate.toml", 6.0);
  int first = -1;
  std::array<double, 5> fill{};
  while (solver.time() < 6.0) {
    solver.step();
    if (solver.steps() % 200 != 0) continue;
    ASSERT_EQ(solver.check_health(0.05), "") << "t = " << solver.time();
    fill = branch_fill(solver.particles());
    for (int b = 0; b < 5 && first < 0; ++b)
      if (fill[b] > 0.0) first = b;
    if (fill[2] >= 0.4) break;  // the centre branch 40 % full
  }
  std::printf("[ comb ] one gate, t = %.3f s: branch fill %.3f %.3f %.3f %.3f %.3f; first wetted: branch %d\n",
              solver.time(), fill[0], fill[1], fill[2], fill[3], fill[4], first + 1);
  ASSERT_GE(fill[2], 0.4) << "the centre branch did not fill to 40 % by 6 s";
  EXPECT_EQ(first, 2) << "resin first entered branch " << first + 1 << ", not the centre one";
  for (int b : {0, 1, 3, 4}) EXPECT_LT(fill[b], fill[2]) << "branch " << b + 1;
  for (int b : {0, 4}) EXPECT_LT(fill[b], 0.1) << "outer branch " << b + 1 << " is not still nearly dry";
}

TEST(CombMold, ThreeGatesPutTheCentreGatePressureAboveTheSides) {
  lcmsph::WcsphSolver solver = comb("case2_comb_three_gates.toml", 1.0);
  ASSERT_EQ(solver.derived().model.capillary_pressure, 0.0);
  double sum[3] = {0, 0, 0};
  int samples = 0;
  while (solver.time() < 1.0) {
    solver.step();
    if (solver.steps() % 200 != 0) continue;
    ASSERT_EQ(solver.check_health(0.05), "") << "t = " << solver.time();
    if (solver.time() < 0.3) continue;  // once the three fronts are established
    const lcmsph::FlowDiagnostics d = solver.diagnostics();
    for (int g = 0; g < 3; ++g) sum[g] += d.gate_pressures[g];
    ++samples;
  }
  ASSERT_GT(samples, 10);
  const double left = sum[0] / samples, centre = sum[1] / samples, right = sum[2] / samples;
  std::printf("[ comb ] three gates, mean over 0.3-1 s: left %.0f Pa, centre %.0f Pa, right %.0f Pa "
              "(centre / sides %.3f)\n", left, centre, right, 2 * centre / (left + right));
  EXPECT_GT(centre, left);
  EXPECT_GT(centre, right);
  EXPECT_NEAR(left, right, 0.02 * centre) << "the mold is symmetric";
}

}  // namespace
