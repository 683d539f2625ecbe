// The finite-volume fill-factor oracle (tests/support) against the analytic Darcy solutions of
// docs/model.md, so that it can serve as the independent reference of issue 4.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "darcy_fill_oracle.hpp"
#include "geometry/mold.hpp"

namespace {

using namespace lcmsph;
using oracle::DarcyFillOracle;
using oracle::DarcyFillSettings;

constexpr double kEps = 0.5, kK = 1e-9, kMu = 0.1, kDx = 1e-3;

// A strip L x 4 mm, gate over the left end, vent over the right end.
Mold strip(double length) {
  MoldGeometry g;
  g.outline.points = {{0, 0}, {length, 0}, {length, 0.004}, {0, 0.004}};
  return Mold(g, {{"gate", {0, 0}, {0, 0.004}, -1, GateDrive::velocity, 0.1}},
              {{"vent", {length, 0}, {length, 0.004}}});
}

DarcyFillSettings settings(double value, bool pressure, double p_c = 0.0) {
  DarcyFillSettings s;
  s.porosity = kEps;
  s.permeability = kK;
  s.viscosity = kMu;
  s.front_pressure = p_c;
  s.spacing = kDx;
  s.gate_values = {value};
  s.pressure_driven = {pressure};
  return s;
}

// Constant rate: the wetted length is U t exactly (one cell fills per step), and the inlet pressure
// eps U mu x_f / K + p_c, with x_f the filled length; the front cell's centre, where the front
// pressure is imposed, lies half a cell short of x_f.
TEST(DarcyFillOracle, ConstantRateStripMatchesTheAnalyticFrontAndInletPressure) {
  const double L = 0.05, U = 0.1;
  for (double p_c : {0.0, -2e4}) {
    const Mold mold = strip(L);
    DarcyFillOracle fv(mold, settings(U, false, p_c));
    for (double t : {0.1, 0.25, 0.45}) {
      fv.run_until(t);
      const double x_f = fv.state().filled_fraction * L;
      const double expected = kEps * U * kMu * x_f / kK + p_c;
      std::printf("[ oracle ] rate, p_c = %.0f: t = %.2f s, x_f = %.5f m (U t %.5f), inlet %.0f Pa (eq. 21 %.0f Pa)\n", p_c,
                  t, x_f, U * t, fv.state().gate_pressures[0], expected);
      EXPECT_NEAR(x_f, U * t, 1e-9);
      EXPECT_NEAR(fv.state().gate_pressures[0], expected, 0.01 * (expected - p_c));
    }
  }
}

// Constant inlet pressure P: x_f = sqrt(2 K (P - p_c) t / (eps mu)).
TEST(DarcyFillOracle, ConstantPressureStripFollowsTheSquareRootLaw) {
  const double L = 0.1, P = 2e5;
  for (double p_c : {0.0, -5e4}) {
    const Mold mold = strip(L);
    DarcyFillOracle fv(mold, settings(P, true, p_c));
    for (double t : {0.05, 0.2, 0.5}) {
      fv.run_until(t);
      const double x_f = fv.state().filled_fraction * L;
      const double expected = std::sqrt(2 * kK * (P - p_c) * t / (kEps * kMu));
      std::printf("[ oracle ] pressure, p_c = %.0f: t = %.2f s, x_f = %.5f m, analytic %.5f m (%+.2f %%)\n", p_c, t, x_f,
                  expected, 100 * (x_f / expected - 1));
      EXPECT_NEAR(x_f, expected, 0.01 * expected);
    }
  }
}

}  // namespace
