// Mass balance in both solvers: the resin that entered through the gates equals the resin in the mold
// plus the resin vented (plus any removed as leaked), by mass, to round-off. Particles carry their
// mass: only the gates add resin and only the vents (and the leak check) remove it, so the balance is
// exact up to the summation's rounding; a bound of 1e-9 catches any resin created or lost (one
// particle of case 1 is 1/6000 of the resin). Checked at every step, through the first vent contact
// and on while resin leaves:
// - WCSPH: the paper's 1D strip (0.1 m/s) cut to 1 cm, run to 1.5 times its fill;
// - Darcy: case 1 (examples/darcy/case1_single_gate.toml) to 99 % filled, venting on three sides.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "case/case_loader.hpp"
#include "solvers/fill_solver.hpp"
#include "solvers/solver_registry.hpp"

namespace {

constexpr double kBound = 1e-9;

void check_balance(lcmsph::FillSolver& solver, double until_time, double until_fraction, const char* what) {
  double worst = 0.0;
  while (solver.time() < until_time && solver.filled_fraction() < until_fraction) {
    solver.step();
    const lcmsph::FlowDiagnostics d = solver.diagnostics();
    worst = std::max(worst, std::abs(d.mass_balance_error()));
    ASSERT_LE(std::abs(d.mass_balance_error()), kBound) << what << " at t = " << d.time;
  }
  const lcmsph::FlowDiagnostics d = solver.diagnostics();
  std::printf("[ %s ] t = %.4f s: injected %.6g kg/m, in the mold %.6g, vented %.6g, leaked %.3g; largest "
              "relative imbalance %.2g over %lld steps\n", what, d.time, d.injected_mass, d.resin_mass, d.vented_mass,
              d.leaked_mass, worst, solver.steps());
  EXPECT_GT(d.vented_mass, 0.1 * d.injected_mass) << what << ": the check must cover venting";
  EXPECT_GT(d.resin_mass, 0.0);
}

TEST(MassBalance, WcsphStripThroughVenting) {
  const std::string L = "0.01";
  const lcmsph::Case c = lcmsph::load_case(std::string(LCMSPH_EXAMPLES) + "/validation/strip_1d_u01.toml",
                                           {"mold.outline=[[0.0, 0.0], [" + L + ", 0.0], [" + L + ", 0.004], [0.0, 0.004]]",
                                            "vent.outlet.from=[" + L + ", 0.0]", "vent.outlet.to=[" + L + ", 0.004]"});
  const auto solver = lcmsph::make_fill_solver(c);
  check_balance(*solver, 1.5 * 0.01 / c.gates[0].velocity, 2.0, "wcsph strip");
}

TEST(MassBalance, DarcyCase1ThroughVenting) {
  const lcmsph::Case c = lcmsph::load_case(std::string(LCMSPH_EXAMPLES) + "/darcy/case1_single_gate.toml");
  const auto solver = lcmsph::make_fill_solver(c);
  check_balance(*solver, c.simulation.end_time, c.simulation.fill_threshold, "darcy case 1");
}

}  // namespace
