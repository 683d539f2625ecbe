// The Darcy-projection solver with hypre's algebraic multigrid on issue 4's scale case, coarsened for
// CI: the 1 m x 0.5 m panel (examples/darcy/panel_1m_2bar.toml: 2 bar along a short edge, a vent
// along the other) at 5 mm instead of 2 mm (20,000 particles when full), forced onto AMG. The flow is
// 1D at constant pressure: x_f = sqrt(2 K P t / (eps mu)). Checked until the front is 40 cm in
// (about 10 s of wall time); the whole 2 mm fill is in docs/validation.md (536 s, front within -0.96..-0.17 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "case/case_loader.hpp"
#include "solvers/darcy_solver.hpp"

namespace {

TEST(DarcyPanel, AmgFrontFollowsTheSquareRootLaw) {
  if (!lcmsph::amg_available()) GTEST_SKIP() << "built without hypre";
  const lcmsph::Case c = lcmsph::load_case(std::string(LCMSPH_EXAMPLES) + "/darcy/panel_1m_2bar.toml",
                                           {"sph.spacing=5e-3", "darcy.linear_solver=\"amg\""});
  lcmsph::DarcySolver s(c);
  const double eps = c.preform.porosity, mu = c.resin.viscosity, K = c.preform.permeability;
  const double P = c.gates.at(0).pressure;
  for (double depth : {0.1, 0.2, 0.3, 0.4}) {  // m
    while (!(s.diagnostics().front_xmax >= depth)) {  // NaN before the first row enters
      s.step();
      ASSERT_EQ(s.check_health(0.0), "");
    }
    const lcmsph::FlowDiagnostics d = s.diagnostics();
    const double front = std::sqrt(2.0 * K * P * d.time / (eps * mu));
    const double flow = K / mu * P / d.front_xmax * 0.5;  // Darcy flux of the 1D field over the 0.5 m edge
    std::printf("[ panel 5 mm, %s ] t = %.2f s: front %.1f mm (sqrt law %.1f, %+.2f %%), q %.4g m2/s (%.4g, %+.2f %%), "
                "%.1f CG iterations\n", s.last_solve().method.c_str(), d.time, 1e3 * d.front_xmax, 1e3 * front,
                100 * (d.front_xmax / front - 1), d.gate_flow_rates[0], flow, 100 * (d.gate_flow_rates[0] / flow - 1),
                static_cast<double>(s.last_solve().iterations));
    EXPECT_EQ(s.last_solve().method, "amg-pcg");
    EXPECT_NEAR(d.front_xmax, front, 0.02 * front) << "front at " << depth << " m";
    EXPECT_NEAR(d.gate_flow_rates[0], flow, 0.03 * flow) << "gate flow rate at " << depth << " m";
    EXPECT_EQ(d.leaked_particles, 0u);
  }
}

}  // namespace
