// The Darcy-projection solver in two dimensions, at the paper's 1 mm, against issue 4's references:
// - radial injection from a central port of radius r0 (examples/darcy/radial_*.toml), analytic:
//   constant rate Q (per unit depth): p_gate = (mu Q / (2 pi K)) ln(rf / r0), rf^2 = r0^2 + Q t / (pi eps);
//   constant pressure P: t = (eps mu r0^2 / (4 K P)) [2 x^2 ln x - x^2 + 1], x = rf / r0;
// - case 1 (single gate, examples/paper/case1_single_gate.toml) against the independent finite-volume
//   fill-factor oracle of tests/support on the same lattice: gate pressure at equal filled fractions and
//   the fill-time maps.
// The front radius is that of the wetted area (r0^2 + A / pi), which for a round front is its radius;
// the front's roundness is checked apart (the largest resin radius in 72 angular bins).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "case/case_loader.hpp"
#include "darcy_fill_oracle.hpp"
#include "geometry/mold.hpp"
#include "output/fill_time_map.hpp"
#include "solvers/darcy_solver.hpp"

namespace {

using namespace lcmsph;
constexpr double kPi = std::numbers::pi;

Case example(const std::string& name) { return load_case(std::string(LCMSPH_EXAMPLES) + "/" + name, {}); }

double wetted_radius(const DarcySolver& s, double r0) {
  return std::sqrt(r0 * r0 + s.diagnostics().resin_volume / kPi);
}

// Smallest and largest over 72 angular bins of the outermost resin particle's radius (+ dx/2).
std::pair<double, double> front_radius_range(const DarcySolver& s, Vec2 centre, double dx) {
  std::vector<double> outer(72, 0.0);
  const Particles& P = s.particles();
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const double x = P.x[i] - centre.x, y = P.y[i] - centre.y;
    const auto bin = static_cast<std::size_t>((std::atan2(y, x) + kPi) / (2 * kPi) * 72) % 72;
    outer[bin] = std::max(outer[bin], std::hypot(x, y) + 0.5 * dx);
  }
  return {*std::min_element(outer.begin(), outer.end()), *std::max_element(outer.begin(), outer.end())};
}

TEST(DarcyRadial, ConstantRateGatePressureFollowsTheLogLaw) {
  const Case c = example("darcy/radial_rate.toml");
  DarcySolver s(c);
  const double eps = c.preform.porosity, mu = c.resin.viscosity, K = c.preform.permeability;
  const double r0 = c.mold.circle_holes.at(0).radius, U = c.gates.at(0).velocity;
  const double Q = eps * U * 2 * kPi * r0;
  for (double x : {3.0, 4.0, 5.0, 6.0}) {
    while (wetted_radius(s, r0) < x * r0) {
      s.step();
      ASSERT_EQ(s.check_health(0.0), "");
    }
    const double rf = std::sqrt(r0 * r0 + Q * s.time() / (kPi * eps));
    const double expected = mu * Q / (2 * kPi * K) * std::log(rf / r0);
    const double p = s.diagnostics().gate_pressures.at(0);
    std::printf("[ radial rate ] rf = %.2f r0 (t = %.4f s): wetted radius %.3f mm (analytic %.3f), gate %.0f Pa "
                "(analytic %.0f, %+.2f %%)\n", x, s.time(), 1e3 * wetted_radius(s, r0), 1e3 * rf, p, expected,
                100 * (p / expected - 1));
    EXPECT_NEAR(wetted_radius(s, r0), rf, 0.01 * rf) << "volume balance at rf = " << x << " r0";
    EXPECT_NEAR(p, expected, 0.03 * expected) << "gate pressure at rf = " << x << " r0";
    EXPECT_EQ(s.diagnostics().leaked_particles, 0u);
  }
}

// x = rf / r0 from t by bisection on the monotonic analytic relation.
double radial_pressure_front(double t, double scale) {
  double lo = 1.0, hi = 100.0;
  for (int it = 0; it < 100; ++it) {
    const double x = 0.5 * (lo + hi);
    (scale * (2 * x * x * std::log(x) - x * x + 1) < t ? lo : hi) = x;
  }
  return 0.5 * (lo + hi);
}

TEST(DarcyRadial, ConstantPressureFrontRadiusFollowsTheAnalyticRelation) {
  const Case c = example("darcy/radial_pressure.toml");
  DarcySolver s(c);
  const double eps = c.preform.porosity, mu = c.resin.viscosity, K = c.preform.permeability;
  const double r0 = c.mold.circle_holes.at(0).radius, P = c.gates.at(0).pressure;
  const double scale = eps * mu * r0 * r0 / (4 * K * P);
  for (double x : {3.0, 4.0, 5.0, 6.0, 7.0, 8.0}) {
    while (wetted_radius(s, r0) < x * r0) {
      s.step();
      ASSERT_EQ(s.check_health(0.0), "");
    }
    const double rf = r0 * radial_pressure_front(s.time(), scale);
    const auto [inner, outer] = front_radius_range(s, c.mold.circle_holes.at(0).centre, c.sph.spacing);
    std::printf("[ radial pressure ] t = %.4f s: front radius %.3f mm (analytic %.3f, %+.2f %%), outermost resin "
                "%.2f..%.2f mm by angle, q %.4g m2/s\n", s.time(), 1e3 * wetted_radius(s, r0), 1e3 * rf,
                100 * (wetted_radius(s, r0) / rf - 1), 1e3 * inner, 1e3 * outer, s.diagnostics().gate_flow_rates.at(0));
    EXPECT_NEAR(wetted_radius(s, r0), rf, 0.02 * rf) << "front radius at " << x << " r0";
    // The outermost particle of a 5-degree bin sits anywhere within about a spacing of the isobar (the
    // free surface is found on the spacing's lattice): at rf = 3 r0 = 15 dx, six realisations of the
    // new resin's sideways offsets gave 1.1..2.05 mm (0.07..0.14 rf), so the bound there is 2 dx; from
    // 4 r0 on, where all six were within 0.071 rf, it is 10 % of rf.
    EXPECT_LT(outer - inner, std::max(0.1 * rf, 2.0 * c.sph.spacing)) << "the front stays round";
    EXPECT_EQ(s.diagnostics().leaked_particles, 0u);
  }
}

TEST(DarcyCase1, GatePressureAndFillTimesMatchTheFiniteVolumeOracle) {
  const Case c = example("paper/case1_single_gate.toml");
  Case darcy = c;
  darcy.simulation.solver = lcmsph::SolverKind::darcy;
  DarcySolver s(darcy);
  const Mold mold(c.mold, c.gates, c.vents);
  oracle::DarcyFillOracle fv(mold, oracle::settings_from_case(c));
  FillTimeMap map(mold, make_lattice(mold, c.sph.spacing));

  for (double fraction : {0.25, 0.50, 0.75}) {
    while (s.filled_fraction() < fraction) {
      s.step();
      ASSERT_EQ(s.check_health(0.0), "");
      map.update(s.particles(), s.time());
    }
    // The oracle at the same filled fraction (its steps are shorter than the SPH solver's).
    const double f = s.filled_fraction();
    for (double t = fv.state().time; fv.state().filled_fraction < f; t += 2e-4) fv.run_until(t);
    const double p = s.diagnostics().gate_pressures.at(0), reference = fv.state().gate_pressures.at(0);
    std::printf("[ case 1 ] %.0f %% filled: Darcy SPH t = %.3f s gate %.0f Pa, oracle t = %.3f s gate %.0f Pa "
                "(%+.2f %%)\n", 100 * fraction, s.time(), p, fv.state().time, reference, 100 * (p / reference - 1));
    EXPECT_NEAR(p, reference, 0.03 * reference) << "gate pressure at " << fraction;
  }
  // Fill-time maps to 90 %: over the nodes both have wetted, the difference of the times at which they
  // were wetted, against the fill time of the case (A / U w = 2.4 s).
  while (s.filled_fraction() < 0.90) {
    s.step();
    ASSERT_EQ(s.check_health(0.0), "");
    map.update(s.particles(), s.time());
  }
  fv.run_until(s.time());
  const double fill_time = 2.4;
  std::vector<double> differences;
  const auto& cells = fv.cells();
  for (std::size_t a = 0; a < map.size(); ++a) {
    const double ts = map.fill_times()[a];
    if (std::isnan(ts)) continue;
    for (std::size_t b = 0; b < cells.size(); ++b) {
      if (std::abs(cells[b].x - map.node(a).x) > 1e-9 || std::abs(cells[b].y - map.node(a).y) > 1e-9) continue;
      if (!std::isnan(fv.fill_times()[b])) differences.push_back(std::abs(ts - fv.fill_times()[b]));
      break;
    }
  }
  ASSERT_GT(differences.size(), map.size() / 2);
  std::sort(differences.begin(), differences.end());
  double mean = 0.0;
  for (double d : differences) mean += d / differences.size();
  const double p90 = differences[differences.size() * 9 / 10];
  std::printf("[ case 1 ] fill-time maps to 90 %%: %zu common nodes, |t_SPH - t_oracle| mean %.4f s (%.2f %% of "
              "%.1f s), 90th percentile %.4f s, largest %.4f s\n", differences.size(), mean, 100 * mean / fill_time,
              fill_time, p90, differences.back());
  EXPECT_LT(mean, 0.02 * fill_time);
  EXPECT_LT(p90, 0.05 * fill_time);
}

}  // namespace

namespace {

// The Courant step's cost as the spacing halves: case 1 to 0.5 s at 0.5 and 0.25 mm. The front moves at
// most C h a step, so a converged flow takes twice the steps; a step held by a speed that grows as the
// spacing shrinks (the log-singular flow round a gate's end inside an edge, left out within an eighth of
// the gate's width) takes more: with the disc of a support left out it was 98 -> 207 (2.11x).
long long steps_to(double spacing, double end_time) {
  Case c = example("darcy/case1_single_gate.toml");
  c.sph.spacing = spacing;
  c.simulation.end_time = end_time;
  DarcySolver s(c);
  while (s.time() < end_time - 1e-12) {
    s.step();
    EXPECT_EQ(s.check_health(0.0), "");
  }
  return s.steps();
}

TEST(DarcyCase1, StepsGrowAsOneOverTheSpacing) {
  const long long coarse = steps_to(5e-4, 0.5), fine = steps_to(2.5e-4, 0.5);
  std::printf("[ case 1 ] steps to 0.5 s: %lld at 0.5 mm, %lld at 0.25 mm (%.3fx)\n", coarse, fine,
              static_cast<double>(fine) / coarse);
  EXPECT_LE(fine, 2.05 * coarse);
  EXPECT_GE(fine, 1.9 * coarse);  // and not fewer: the front's limit C h still holds
}

}  // namespace
