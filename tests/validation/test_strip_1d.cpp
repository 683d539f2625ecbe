// Paper section 5.1 (Fig. 3): 1D infusion at constant velocity against the analytic solution
// x_f = U t and P_inlet = eps U mu x_f / K (eq. 21 with the interstitial velocity of docs/model.md).
//
// CI runs the shipped examples (examples/validation/strip_1d_u*.toml) on a 4 cm strip instead of
// 15 cm, at the same resolution and with the numerics of the full strip (its sound speed from eq. 14
// and so its time step), so the test sees exactly what the first 4 cm of the shipped case see. The
// full 15 cm examples meet the same bounds (docs/validation.md); they take minutes per velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "case/case_loader.hpp"
#include "solvers/wcsph_solver.hpp"

namespace {

using lcmsph::Case;
using lcmsph::WcsphSolver;

constexpr double kStripLength = 0.04;  // m

struct StripCheck {
  double fraction;       // of the strip length
  double time;           // when the analytic front reaches it
  double front;          // measured front (extent), m
  double gate_pressure;  // Pa
};

Case short_strip(const std::string& example) {
  const std::string path = std::string(LCMSPH_EXAMPLES) + "/validation/" + example;
  const Case full = lcmsph::load_case(path);
  const WcsphSolver full_solver(full);
  const double sound_speed = full_solver.derived().model.sound_speed;
  const std::string L = std::to_string(kStripLength);
  return lcmsph::load_case(path, {
      "mold.outline=[[0.0, 0.0], [" + L + ", 0.0], [" + L + ", 0.004], [0.0, 0.004]]",
      "vent.outlet.from=[" + L + ", 0.0]",
      "vent.outlet.to=[" + L + ", 0.004]",
      "sph.sound_speed=" + std::to_string(sound_speed),
      "simulation.end_time=" + std::to_string(kStripLength / full.gates[0].velocity),
  });
}

void check_strip(const std::string& example) {
  const Case c = short_strip(example);
  WcsphSolver solver(c);
  const double U = c.gates[0].velocity;
  const double eps = c.preform.porosity, mu = c.resin.viscosity, K = c.preform.permeability;
  double max_density_variation = 0.0;
  for (double fraction : {0.25, 0.50, 0.75, 0.97}) {
    const double t = fraction * kStripLength / U;
    while (solver.time() < t) {
      solver.step();
      if (solver.steps() % 100 == 0) { ASSERT_EQ(solver.check_health(0.03), ""); }
    }
    const lcmsph::FlowDiagnostics d = solver.diagnostics();
    max_density_variation = std::max(max_density_variation, d.max_density_variation);
    const double front_expected = U * d.time;
    const double pressure_expected = eps * U * mu * d.front_xmax / K;
    std::printf("[ %s ] %2.0f %%: t = %.4f s  front %.3f mm (U t %.3f mm, %+.2f %%)  gate %.0f Pa (%.0f Pa, %+.2f %%)\n",
                example.c_str(), 100 * fraction, d.time, 1e3 * d.front_xmax, 1e3 * front_expected,
                100 * (d.front_xmax / front_expected - 1), d.gate_pressures[0], pressure_expected,
                100 * (d.gate_pressures[0] / pressure_expected - 1));
    EXPECT_NEAR(d.front_xmax, front_expected, 0.01 * front_expected) << "front at " << fraction;
    EXPECT_NEAR(d.gate_pressures[0], pressure_expected, 0.03 * pressure_expected) << "gate pressure at " << fraction;
    EXPECT_EQ(d.leaked_particles, 0u) << "resin went through a wall";
    // No resin outside the strip's walls.
    EXPECT_GE(d.front_ymin, -0.25 * c.sph.spacing);
    EXPECT_LE(d.front_ymax, 0.004 + 0.25 * c.sph.spacing);
  }
  EXPECT_LT(max_density_variation, 0.03);
}

TEST(Strip1D, FrontAndInletPressureAt01MetresPerSecond) { check_strip("strip_1d_u01.toml"); }
TEST(Strip1D, FrontAndInletPressureAt005MetresPerSecond) { check_strip("strip_1d_u005.toml"); }

}  // namespace
