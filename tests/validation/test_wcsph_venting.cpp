// The weakly compressible solver's vents (issue 19) against the finite-volume fill oracle (tests/support,
// an independent Darcy-limit reference): case 1 at 0.1 m/s, 2 mm, from the first vent contact (about
// 0.75 s) to 1.7 s (96 % full). When the vents removed the resin crossing them with nothing beyond, the
// resin next to them saw a one-sided support and the WCSPH run vented up to 1.7 % of the cavity less than
// the oracle; with the vent buffer (boundary/vent_outflow.hpp) it is within 1.1 %, and with particle
// shifting (A = 2), which keeps the columns of resin spreading from the gate evenly spaced, within
// 0.65 % (docs/numerics.md, "Outflow through a vent"). The acceptance is 1 % of the cavity at every time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "case/case_loader.hpp"
#include "darcy_fill_oracle.hpp"
#include "solvers/wcsph_solver.hpp"

namespace {

TEST(WcsphVenting, VentedVolumeFollowsTheFiniteVolumeOracleOnCase1At2mm) {
  const std::vector<std::string> settings = {"sph.spacing=2e-3", "gate.gate.velocity=0.1", "sph.shifting=2",
                                             "simulation.end_time=1.7"};
  const lcmsph::Case c = lcmsph::load_case(std::string(LCMSPH_EXAMPLES) + "/paper/case1_single_gate.toml", settings);
  const lcmsph::Mold mold(c.mold, c.gates, c.vents);
  lcmsph::oracle::DarcyFillOracle fv(mold, lcmsph::oracle::settings_from_case(c));
  lcmsph::WcsphSolver solver(c);
  const double area = 0.08 * 0.03;
  double worst = 0.0;
  for (double t = 0.8; t <= 1.7 + 1e-9; t += 0.1) {
    while (solver.time() < t) {
      solver.step();
      if (solver.steps() % 500 == 0) { ASSERT_EQ(solver.check_health(0.05), ""); }
    }
    fv.run_until(solver.time());
    const double sph = solver.diagnostics().vented_volume, reference = fv.state().vented_volume;
    std::printf("[ venting ] t = %.2f s: vented %.4e m^2 (oracle %.4e), %+.2f %% of the cavity\n", solver.time(), sph,
                reference, 100.0 * (sph - reference) / area);
    worst = std::max(worst, std::abs(sph - reference) / area);
    EXPECT_NEAR(sph, reference, 0.01 * area) << "t = " << solver.time();
  }
  std::printf("[ venting ] worst: %.2f %% of the cavity (acceptance 1 %%)\n", 100.0 * worst);
}

}  // namespace
