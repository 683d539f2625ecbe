// The finite-volume oracle (tests/support) on case 1 at the paper's 1 mm: its own invariants (the
// wetted area is U w t exactly until resin reaches a vent, the fill is left-right symmetric) and the
// figures that issue 4 compares the SPH solvers with (printed: gate pressure, first vent contact).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "case/case_loader.hpp"
#include "darcy_fill_oracle.hpp"
#include "geometry/mold.hpp"

namespace {

using namespace lcmsph;

TEST(DarcyFillOracleCase1, FillsAtUwAndSymmetrically) {
  const Case c = load_case(std::string(LCMSPH_EXAMPLES) + "/paper/case1_single_gate.toml", {});
  const Mold mold(c.mold, c.gates, c.vents);
  oracle::DarcyFillOracle fv(mold, oracle::settings_from_case(c));
  double t_vent = -1.0;
  for (double t = 0.05; t <= 1.6 + 1e-9; t += 0.05) {
    fv.run_until(t);
    if (t_vent < 0 && fv.state().vented_volume > 0) t_vent = t;
    if (t_vent < 0) { EXPECT_NEAR(fv.state().filled_fraction, t / 2.4, 1e-9) << "t = " << t; }
    if (std::abs(t - 0.5) < 1e-9 || std::abs(t - 1.0) < 1e-9)
      std::printf("[ oracle case 1 ] t = %.2f s: filled %.4f, gate pressure %.0f Pa, %ld steps\n", t,
                  fv.state().filled_fraction, fv.state().gate_pressures[0], fv.state().steps);
  }
  std::printf("[ oracle case 1 ] first vent contact between %.2f and %.2f s\n", t_vent - 0.05, t_vent);
  EXPECT_GT(t_vent, 0.0);
  // Mirror symmetry about x = 4 cm: every cell and its mirror filled alike.
  const auto& x = fv.cells();
  for (std::size_t a = 0; a < x.size(); ++a)
    for (std::size_t b = 0; b < x.size(); ++b)
      if (std::abs(x[a].x + x[b].x - 0.08) < 1e-9 && std::abs(x[a].y - x[b].y) < 1e-9) {
        EXPECT_NEAR(fv.fill_factors()[a], fv.fill_factors()[b], 1e-9);
      }
}

}  // namespace
