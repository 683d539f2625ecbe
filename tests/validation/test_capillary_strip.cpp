// The CSF capillary force (eqs. 18-19) on the 1D strip: with a capillary pressure p_c at the front the
// gate pressure is eps U mu x_f / K + p_c (docs/model.md), i.e. lowered by |p_c| for a wetting resin.
// A 2 cm strip at 0.1 m/s run twice in lockstep, without and with p_c = -5 kPa (5 % of the Darcy
// pressure at the end of the strip); the difference of the gate pressures isolates the capillary jump.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "case/case_loader.hpp"
#include "solvers/wcsph_solver.hpp"

namespace {

lcmsph::Case strip(double length, const std::string& capillary, const std::string& method = "csf") {
  const std::string L = std::to_string(length);
  return lcmsph::load_case(std::string(LCMSPH_EXAMPLES) + "/validation/strip_1d_u01.toml",
                           {"mold.outline=[[0.0, 0.0], [" + L + ", 0.0], [" + L + ", 0.004], [0.0, 0.004]]",
                            "vent.outlet.from=[" + L + ", 0.0]", "vent.outlet.to=[" + L + ", 0.004]",
                            "capillary.pressure=" + capillary, "capillary.method=\"" + method + "\"",
                            "sph.sound_speed=100"});
}

// The literal CSF form (capillary.method = "csf"): the surface force alone must produce the jump.
TEST(CapillaryStrip, CsfForceLowersTheGatePressureByTheCapillaryPressure) {
  const double length = 0.02, pc = -5.0e3;
  lcmsph::WcsphSolver dry(strip(length, "\"off\"")), wet(strip(length, std::to_string(pc)));
  ASSERT_EQ(wet.derived().model.capillary_pressure, pc);
  ASSERT_EQ(dry.time_step(), wet.time_step());
  const double U = 0.1, dx = 1e-3;
  for (double fraction : {0.5, 0.75, 0.9}) {
    while (wet.time() < fraction * length / U) {
      dry.step();
      wet.step();
      if (wet.steps() % 100 == 0) { ASSERT_EQ(wet.check_health(0.03), ""); }
    }
    const lcmsph::FlowDiagnostics d0 = dry.diagnostics(), d1 = wet.diagnostics();
    const double shift = d1.gate_pressures[0] - d0.gate_pressures[0];
    std::printf("[ capillary ] %2.0f %%: gate %.0f Pa without p_c, %.0f Pa with p_c = %.0f Pa: shift %.0f Pa (%+.1f %%)\n",
                100 * fraction, d0.gate_pressures[0], d1.gate_pressures[0], pc, shift, 100 * (shift / pc - 1));
    EXPECT_NEAR(shift, pc, 0.1 * std::abs(pc)) << "at " << fraction;
    // The pull on the front must not tear the front away from the resin behind it.
    EXPECT_NEAR(d1.front_xmax, U * d1.time, 0.25 * dx) << "front at " << fraction;
  }
}

// p_c = -1e5 Pa (the CI check; 70 % of the Darcy pressure at the end of this strip) with the
// default background-pressure method, against the same strip without capillary pressure. Also runs the
// literal CSF form at the same p_c and reports how it fares (the resin is then in tension by 1e5 Pa).
TEST(CapillaryStrip, BackgroundPressureHandlesALargeCapillaryPressure) {
  const double length = 0.02, pc = -1.0e5, U = 0.1, dx = 1e-3;
  lcmsph::WcsphSolver dry(strip(length, "\"off\"")), wet(strip(length, std::to_string(pc), "background")),
      csf(strip(length, std::to_string(pc), "csf"));
  ASSERT_EQ(wet.derived().model.pressure_datum, pc);
  ASSERT_EQ(dry.time_step(), wet.time_step());
  bool csf_alive = true;
  for (double fraction : {0.5, 0.75, 0.9}) {
    while (wet.time() < fraction * length / U) {
      dry.step();
      wet.step();
      if (csf_alive) csf.step();
      if (wet.steps() % 100 == 0) {
        ASSERT_EQ(wet.check_health(0.03), "");
        if (csf_alive && !csf.check_health(0.05).empty()) {
          std::printf("[ capillary ] csf at p_c = %.0f Pa: %s\n", pc, csf.check_health(0.05).c_str());
          csf_alive = false;
        }
      }
    }
    const lcmsph::FlowDiagnostics d0 = dry.diagnostics(), d1 = wet.diagnostics();
    const double shift = d1.gate_pressures[0] - d0.gate_pressures[0];
    std::printf("[ capillary ] %2.0f %%: background: gate %.0f Pa without p_c, %.0f Pa with p_c = %.0f Pa: "
                "shift %.0f Pa (%+.2f %%)\n",
                100 * fraction, d0.gate_pressures[0], d1.gate_pressures[0], pc, shift, 100 * (shift / pc - 1));
    EXPECT_NEAR(shift, pc, 0.05 * std::abs(pc)) << "at " << fraction;
    // At a constant infusion rate a uniform p_c is a pure pressure datum: the flow is the same.
    EXPECT_EQ(d1.front_xmax, d0.front_xmax);
    EXPECT_EQ(d1.max_density_variation, d0.max_density_variation);
    EXPECT_NEAR(d1.front_xmax, U * d1.time, 0.25 * dx) << "front at " << fraction;
    if (csf_alive) {
      const lcmsph::FlowDiagnostics d2 = csf.diagnostics();
      std::printf("[ capillary ] %2.0f %%: csf: gate %.0f Pa, shift %.0f Pa (%+.1f %%), front %.2f mm ahead of U t\n",
                  100 * fraction, d2.gate_pressures[0], d2.gate_pressures[0] - d0.gate_pressures[0],
                  100 * ((d2.gate_pressures[0] - d0.gate_pressures[0]) / pc - 1), 1e3 * (d2.front_xmax - U * d2.time));
    }
  }
}

}  // namespace
