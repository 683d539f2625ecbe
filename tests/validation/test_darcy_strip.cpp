// The Darcy-projection solver (simulation.solver = "darcy") on the paper's 1D strip (section 5.1,
// 15 cm x 0.4 cm, walls top and bottom), against the analytic Darcy solutions:
//   constant velocity U: x_f = U t, p_gate = eps U mu x_f / K + p_c;
//   constant pressure P: x_f = sqrt(2 K (P - p_c) t / (eps mu)).
// Checked at 25, 50, 75 and 97 % of the strip (the front is the resin's extent, the gate pressure the
// gate columns' mean at the gate line). The whole strip runs in about a second: it is the shipped
// example as it is, switched to the Darcy solver.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "case/case_loader.hpp"
#include "darcy_fill_oracle.hpp"
#include "geometry/mold.hpp"
#include "solvers/darcy_solver.hpp"

namespace {

constexpr double kLength = 0.15;  // m

lcmsph::Case strip(const std::vector<std::string>& extra) {
  std::vector<std::string> sets = {"simulation.solver=\"darcy\""};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return lcmsph::load_case(std::string(LCMSPH_EXAMPLES) + "/validation/strip_1d_u01.toml", sets);
}

void check_constant_velocity(double capillary_pressure) {
  const lcmsph::Case c = strip(capillary_pressure == 0.0 ? std::vector<std::string>{}
                                                         : std::vector<std::string>{"capillary.pressure=" + std::to_string(capillary_pressure)});
  lcmsph::DarcySolver solver(c);
  const double U = c.gates[0].velocity, eps = c.preform.porosity, mu = c.resin.viscosity, K = c.preform.permeability;
  for (double fraction : {0.25, 0.50, 0.75, 0.97}) {
    while (!(solver.diagnostics().front_xmax >= fraction * kLength)) {  // NaN before the first row enters
      solver.step();
      ASSERT_EQ(solver.check_health(0.0), "");
    }
    const lcmsph::FlowDiagnostics d = solver.diagnostics();
    const double front = U * d.time, pressure = eps * U * mu * d.front_xmax / K + capillary_pressure;
    std::printf("[ darcy U, p_c %.0f ] %2.0f %%: front %.3f mm (U t %.3f, %+.2f %%)  gate %.0f Pa (%.0f, %+.2f %%)\n",
                capillary_pressure, 100 * fraction, 1e3 * d.front_xmax, 1e3 * front, 100 * (d.front_xmax / front - 1),
                d.gate_pressures[0], pressure, 100 * (d.gate_pressures[0] / pressure - 1));
    EXPECT_NEAR(d.front_xmax, front, 0.01 * front) << "front at " << fraction;
    // Relative to the Darcy part of the pressure: p_c only shifts it.
    EXPECT_NEAR(d.gate_pressures[0], pressure, 0.02 * (pressure - capillary_pressure)) << "gate pressure at " << fraction;
    EXPECT_NEAR(d.gate_flow_rates[0], eps * U * 0.004, 1e-12) << "a velocity gate's flow rate is eps U w";
    EXPECT_EQ(d.leaked_particles, 0u);
  }
}

TEST(DarcyStrip, ConstantVelocityFrontAndInletPressure) { check_constant_velocity(0.0); }
TEST(DarcyStrip, ConstantVelocityWithCapillaryPressure) { check_constant_velocity(-50000.0); }

TEST(DarcyStrip, ConstantPressureFrontFollowsTheSquareRootLaw) {
  const double P = 7.5e5;
  lcmsph::Case c = strip({});
  c.gates[0].drive = lcmsph::GateDrive::pressure;  // the shipped strip with its gate driven at P
  c.gates[0].pressure = P;
  lcmsph::DarcySolver solver(c);
  const double eps = c.preform.porosity, mu = c.resin.viscosity, K = c.preform.permeability;
  for (double fraction : {0.25, 0.50, 0.75, 0.97}) {
    while (!(solver.diagnostics().front_xmax >= fraction * kLength)) {  // NaN before the first row enters
      solver.step();
      ASSERT_EQ(solver.check_health(0.0), "");
    }
    const lcmsph::FlowDiagnostics d = solver.diagnostics();
    const double front = std::sqrt(2.0 * K * P * d.time / (eps * mu));
    const double flow = K / mu * P / d.front_xmax * 0.004;  // Darcy flux of the 1D field, per unit depth
    std::printf("[ darcy P ] %2.0f %%: t = %.4f s front %.3f mm (sqrt law %.3f, %+.2f %%)  q %.4g m2/s (%.4g, %+.2f %%)\n",
                100 * fraction, d.time, 1e3 * d.front_xmax, 1e3 * front, 100 * (d.front_xmax / front - 1),
                d.gate_flow_rates[0], flow, 100 * (d.gate_flow_rates[0] / flow - 1));
    EXPECT_NEAR(d.front_xmax, front, 0.02 * front) << "front at " << fraction;
    EXPECT_NEAR(d.gate_pressures[0], P, 1e-9 * P);
    EXPECT_EQ(d.leaked_particles, 0u);
  }
}

// The strip gated from one long side (tests/data/darcy_side_gate_strip.toml: a 1 cm velocity gate on
// the bottom edge at the left end, the vent over the right end), against the finite-volume oracle of
// tests/support at equal filled fractions, with the volume and mass balances. Reported as breaking the
// first pressure solve (issue 19); on this code it does not: every solve converges, and from a quarter
// full on the gate pressure is within 2.1 % of the oracle's (-13 % at 2 and 10 %, while the resin
// spreads over the height at the gate, where the oracle's fill-factor front is a cell wide).
TEST(DarcyStrip, VelocityGateOnALongSideMatchesTheOracle) {
  const lcmsph::Case c = lcmsph::load_case(std::string(LCMSPH_TEST_DATA) + "/darcy_side_gate_strip.toml", {});
  lcmsph::DarcySolver solver(c);
  const lcmsph::Mold mold(c.mold, c.gates, c.vents);
  lcmsph::oracle::DarcyFillOracle fv(mold, lcmsph::oracle::settings_from_case(c));
  const double U = c.gates[0].velocity, w = 0.01, dx = c.sph.spacing, eps = c.preform.porosity;
  for (double fraction : {0.25, 0.50, 0.75, 0.95}) {
    while (solver.filled_fraction() < fraction) {
      const bool solves = solver.diagnostics().resin_particles > 0;  // before the first row is in, no solve
      solver.step();
      ASSERT_EQ(solver.check_health(0.0), "") << "t = " << solver.time();
      if (solves) { ASSERT_TRUE(solver.last_solve().converged) << "t = " << solver.time(); }
    }
    const lcmsph::FlowDiagnostics d = solver.diagnostics();
    for (double t = fv.state().time; fv.state().filled_fraction < d.filled_fraction; t += 2e-4) fv.run_until(t);
    const double p = d.gate_pressures[0], reference = fv.state().gate_pressures[0];
    std::printf("[ darcy side gate ] %2.0f %%: t = %.4f s, injected %.4e m2 (U w t %.4e), mass balance %.1e, gate %.0f Pa "
                "(oracle at t = %.4f s: %.0f Pa, %+.2f %%)\n", 100 * fraction, d.time, d.injected_volume, U * w * d.time,
                d.mass_balance_error(), p, fv.state().time, reference, 100 * (p / reference - 1));
    // The gate converts whole rows (w dx each): the injected volume leads U w t by less than a row.
    EXPECT_GE(d.injected_volume, U * w * d.time - 1e-12);
    EXPECT_LE(d.injected_volume, U * w * d.time + w * dx);
    EXPECT_NEAR(d.filled_fraction, d.injected_volume / solver.derived().cavity_area, 1e-9)
        << "the resin fills what entered (nothing vented yet)";
    EXPECT_NEAR(d.gate_flow_rates[0], eps * U * w, 1e-12);
    EXPECT_LT(std::abs(d.mass_balance_error()), 1e-12);
    EXPECT_TRUE(std::isfinite(p));
    EXPECT_GT(p, 0.0);
    EXPECT_NEAR(p, reference, 0.03 * reference) << "gate pressure at " << fraction;
    EXPECT_EQ(d.leaked_particles, 0u);
  }
}

}  // namespace
