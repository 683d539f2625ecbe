// The air trapped in dry spots (issue 6) as an isothermal ideal gas, against the analytic balances:
//   a 1D strip closed at its far end (no vent) and injected at gauge pressure P holds its air, n = p_a V0,
//     from the start; the front stops where the air's pressure p_a V0 / V - p_a is P:
//     x = x0 + (L - x0) P / (p_a + P), x0 the resin the gate starts with (the issue's L P / (p_a + P)
//     for x0 = 0); the Darcy solver, at three ambient and gate pressures;
//   two fronts closing on the air of a mold with no vent compress it to A0 p_a / (p_a + P);
//   the weakly compressible solver on a closed strip at constant rate: the gate pressure is the Darcy
//     drop eps U mu x / K plus the air's p_a ((L - x0) / (L - x) - 1);
//   [air] trapped = "escapes" lets the air go, and the same strip fills.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "case/case_loader.hpp"
#include "solvers/darcy_solver.hpp"
#include "solvers/wcsph_solver.hpp"

namespace {

using lcmsph::Case;
using lcmsph::FillSolver;

constexpr double kWidth = 0.004;  // m, the strip's height
constexpr double kMu = 0.1, kEps = 0.5, kK = 1e-9;

// A strip of length L with walls top and bottom, the gate over its left end and no vent.
std::string closed_strip(const std::string& solver, double L, const std::string& gate) {
  const std::string l = std::to_string(L);
  return "[simulation]\nsolver = \"" + solver + "\"\nend_time = 100.0\noutput_interval = 0.1\n"
         "[resin]\nviscosity = 0.1\ndensity = 1400.0\n"
         "[preform]\nporosity = 0.5\npermeability = 1e-9\n"
         "[capillary]\npressure = \"off\"\n"
         "[sph]\nspacing = 1e-3\n"
         "[mold]\noutline = [[0.0, 0.0], [" + l + ", 0.0], [" + l + ", 0.004], [0.0, 0.004]]\n"
         "[[gate]]\nname = \"inlet\"\nfrom = [0.0, 0.0]\nto = [0.0, 0.004]\n" + gate + "\n";
}

double resin_area(const FillSolver& solver) {
  const lcmsph::Particles& P = solver.particles();
  double area = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == lcmsph::ParticleKind::resin) area += P.m[i] / P.rho[i];
  return area;
}

void run_until(FillSolver& solver, double t) {
  while (solver.time() < t) {
    solver.step();
    ASSERT_EQ(solver.check_health(0.05), "") << "t = " << solver.time();
  }
}

// The live body of trapped air (exactly one expected).
const lcmsph::TrappedAir::Body* only_body(const FillSolver& solver) {
  const lcmsph::TrappedAir::Body* found = nullptr;
  for (const auto& b : solver.trapped_air().bodies()) {
    if (!b.alive()) continue;
    EXPECT_EQ(found, nullptr) << "a second body of trapped air";
    found = &b;
  }
  return found;
}

struct StripCase {
  const char* name;
  double gate_pressure, ambient, end_time;
};

class ClosedStrip : public ::testing::TestWithParam<StripCase> {};

TEST_P(ClosedStrip, TheFrontStopsWhereTheAirBalancesTheGate) {
  const StripCase& p = GetParam();
  constexpr double L = 0.1;
  const Case c = lcmsph::load_case_from_string(closed_strip("darcy", L, "pressure = " + std::to_string(p.gate_pressure)),
                                               "closed_strip.toml", {"air.ambient_pressure=" + std::to_string(p.ambient)});
  lcmsph::DarcySolver solver(c);
  const double x0 = resin_area(solver) / kWidth;
  run_until(solver, p.end_time);
  if (::testing::Test::HasFatalFailure()) return;
  const double front = resin_area(solver) / kWidth;  // the mean front: the resin fills [0, x]
  const double balance = x0 + (L - x0) * p.gate_pressure / (p.ambient + p.gate_pressure);
  const double issue = L * p.gate_pressure / (p.ambient + p.gate_pressure);
  std::printf("[%s] front %.3f mm (extent %.3f mm), balance %.3f mm (%+.2f %%), L P/(pa+P) %.3f mm (%+.2f %%)\n",
              p.name, 1e3 * front, 1e3 * solver.diagnostics().front_xmax, 1e3 * balance,
              100.0 * (front / balance - 1.0), 1e3 * issue, 100.0 * (front / issue - 1.0));
  EXPECT_NEAR(front / balance, 1.0, 0.02);
  EXPECT_NEAR(front / issue, 1.0, 0.02);
  EXPECT_NEAR(solver.diagnostics().front_xmax / balance, 1.0, 0.02);
  const lcmsph::TrappedAir::Body* air = only_body(solver);
  ASSERT_NE(air, nullptr);
  std::printf("[%s] air %.1f Pa against the gate's %.1f Pa (%+.2f %%), formed at %.3g s; area %.3f cm^2, cavity less "
              "resin %.3f cm^2\n", p.name, air->pressure, p.gate_pressure, 100.0 * (air->pressure / p.gate_pressure - 1.0),
              air->formed, 1e4 * air->area, 1e4 * (L * kWidth - resin_area(solver)));
  EXPECT_NEAR(air->pressure / p.gate_pressure, 1.0, 0.02);
  EXPECT_EQ(air->formed, 0.0);  // the strip's air is trapped from the start
  // At rest: the gate's flux has fallen to a small fraction of the flux at the start, P K w / (mu x0).
  const double start_flux = p.gate_pressure * kK * kWidth / (kMu * x0);
  EXPECT_LT(std::abs(solver.diagnostics().gate_flow_rates.at(0)), 1e-3 * start_flux);
}

INSTANTIATE_TEST_SUITE_P(TrappedAir, ClosedStrip,
                         ::testing::Values(StripCase{"1 bar into air at 1 atm", 1e5, 101325.0, 5.0},
                                           StripCase{"3 bar into air at 1 bar", 3e5, 1e5, 3.0},
                                           StripCase{"0.9 bar into a 0.1 bar vacuum", 9e4, 1e4, 8.0}),
                         [](const auto& info) { return std::string(info.index == 0 ? "OneBar" : info.index == 1 ? "ThreeBar" : "Vacuum"); });

// A 10 x 4 cm mold with no vent, gates at P on its left edge and over the middle half of its right edge:
// the fronts close on the air between them, and with the pressure uniform at rest the air's area is
// the balance of its trapped area A0 (the cavity less the gates' first rows): A0 p_a / (p_a + P).
TEST(TrappedAir, TwoFrontsCompressTheAirOfAClosedMoldToTheIsothermalBalance) {
  const std::string text =
      "[simulation]\nsolver = \"darcy\"\nend_time = 2.0\noutput_interval = 0.05\n"
      "[resin]\nviscosity = 0.1\ndensity = 1400.0\n[preform]\nporosity = 0.5\npermeability = 1e-9\n"
      "[capillary]\npressure = \"off\"\n[sph]\nspacing = 1e-3\n"
      "[mold]\noutline = [[0.0, 0.0], [0.1, 0.0], [0.1, 0.04], [0.0, 0.04]]\n"
      "[[gate]]\nname = \"left\"\nfrom = [0.0, 0.0]\nto = [0.0, 0.04]\npressure = 1e5\n"
      "[[gate]]\nname = \"right\"\nfrom = [0.1, 0.01]\nto = [0.1, 0.03]\npressure = 1e5\n";
  const Case c = lcmsph::load_case_from_string(text, "closed_plate.toml");
  lcmsph::DarcySolver solver(c);
  const double trapped = 0.1 * 0.04 - resin_area(solver);
  run_until(solver, 2.0);
  if (::testing::Test::HasFatalFailure()) return;
  const lcmsph::TrappedAir::Body* air = only_body(solver);
  ASSERT_NE(air, nullptr);
  const double balance = trapped * 101325.0 / (101325.0 + 1e5);
  const double by_resin = 0.1 * 0.04 - resin_area(solver);  // the cavity less the resin
  std::printf("air %.2f cm^2 (cavity less resin %.2f cm^2), balance %.2f cm^2 (%+.2f %%); %.1f Pa (%+.2f %% of P)\n",
              1e4 * air->area, 1e4 * by_resin, 1e4 * balance, 100.0 * (air->area / balance - 1.0), air->pressure,
              100.0 * (air->pressure / 1e5 - 1.0));
  EXPECT_NEAR(air->area / balance, 1.0, 0.10);
  EXPECT_NEAR(by_resin / balance, 1.0, 0.10);
  EXPECT_NEAR(air->pressure / 1e5, 1.0, 0.02);
  EXPECT_NEAR(air->centroid.x, 0.05, 0.002);
  EXPECT_EQ(solver.diagnostics().leaked_particles, 0u);
}

// The weakly compressible solver at 0.1 m/s into a closed 3 cm strip (air at 0.2 bar, so that the
// pressures stay within the sound speed's 1 % density variation): the gate pressure is the Darcy drop
// plus the trapped air's pressure; the same strip whose air escapes, stepped alongside, has the drop
// alone, so that the difference isolates the air's part.
TEST(TrappedAir, WcsphGatePressureCarriesTheAirsPressure) {
  constexpr double L = 0.03, U = 0.1, ambient = 2e4;
  const std::string text = closed_strip("wcsph", L, "velocity = 0.1");
  const Case trapped_case = lcmsph::load_case_from_string(text, "closed_strip.toml", {"air.ambient_pressure=2e4"});
  const Case escaping_case = lcmsph::load_case_from_string(text, "closed_strip.toml", {"air.trapped=\"escapes\""});
  lcmsph::WcsphSolver solver(trapped_case), escaping(escaping_case);
  const double x0 = resin_area(solver) / kWidth;
  // The front runs at U (the gate's rows enter whole, so the resin's area steps by a row of dx).
  for (const double x : {0.006, 0.010, 0.014}) {
    while (x0 + U * solver.time() < x) {
      solver.step();
      escaping.step();
      ASSERT_EQ(solver.check_health(0.05), "") << "t = " << solver.time();
    }
    const double front = x0 + U * solver.time();
    const double air = ambient * ((L - x0) / (L - front) - 1.0);
    const double expected = kEps * U * kMu * front / kK + air;
    const double gate = solver.diagnostics().gate_pressures.at(0);
    const double air_part = gate - escaping.diagnostics().gate_pressures.at(0);
    std::printf("front %.2f mm (resin %.2f mm): gate %.0f Pa, expected %.0f Pa: %+.2f %%; the air's part %.0f Pa, "
                "expected %.0f Pa: %+.2f %%\n", 1e3 * front, 1e3 * resin_area(solver) / kWidth, gate, expected,
                100.0 * (gate / expected - 1.0), air_part, air, 100.0 * (air_part / air - 1.0));
    for (const auto& b : solver.trapped_air().bodies())
      if (b.alive()) std::printf("  its body of air: %.0f Pa, %.3f cm^2 (the strip ahead of the front: %.3f cm^2)\n", b.pressure, 1e4 * b.area, 1e4 * (L - front) * kWidth);
    EXPECT_NEAR(gate / expected, 1.0, 0.02);
    EXPECT_NEAR(air_part / air, 1.0, 0.05);
    EXPECT_NEAR(resin_area(solver) / kWidth, front, 1e-3);
  }
  const lcmsph::TrappedAir::Body* body = only_body(solver);
  ASSERT_NE(body, nullptr);
  EXPECT_TRUE(escaping.trapped_air().bodies().empty());
}

TEST(TrappedAir, AirThatEscapesLetsTheClosedStripFill) {
  const Case c = lcmsph::load_case_from_string(closed_strip("darcy", 0.1, "pressure = 1e5"), "closed_strip.toml",
                                               {"air.trapped=\"escapes\""});
  lcmsph::DarcySolver solver(c);
  run_until(solver, 3.0);  // the free front reaches 9 cm at mu eps x^2 / (2 K P) = 2.0 s
  EXPECT_GT(resin_area(solver) / kWidth, 0.09);
  EXPECT_TRUE(solver.trapped_air().bodies().empty());
}

}  // namespace
