// Zoned and anisotropic preforms (issue 6) against analytic references:
//   1D strip across a porosity and permeability step (docs/model.md, "Porosity that varies in space"): the
//     front moves at U in zone 1 and U eps1 / eps2 in zone 2; the pressure gradient is eps1 U mu / K_zone
//     in each (the flux eps1 U is the same in both);
//   1D strip with K1 at an angle to the strip: the walls force the flow along x, so the pressure falls
//     along x at eps U mu (K^-1)_xx;
// for both solvers (the weakly compressible one on a 4 cm strip: its steps are microseconds).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "case/case_loader.hpp"
#include "darcy_fill_oracle.hpp"
#include "physics/capillary_csf.hpp"
#include "physics/permeability_tensor.hpp"
#include "solvers/darcy_solver.hpp"
#include "solvers/solver_registry.hpp"

namespace {

using lcmsph::Case;
using lcmsph::FillSolver;
constexpr double kEps2 = 0.4, kK2 = 3e-10;  // zone 2 of the step (the bulk: 0.5, 1e-9)

std::string strip_outline(double L) {
  const std::string l = std::to_string(L);
  return "mold.outline=[[0.0, 0.0], [" + l + ", 0.0], [" + l + ", 0.004], [0.0, 0.004]]";
}

// The shipped 1D strip, `length` long, with `extra` overrides and `appended` TOML (zones).
Case strip(const std::string& solver, double length, std::vector<std::string> extra, const std::string& appended = "") {
  const std::string l = std::to_string(length);
  std::vector<std::string> sets = {"simulation.solver=\"" + solver + "\"", strip_outline(length),
                                   "vent.outlet.from=[" + l + ", 0.0]", "vent.outlet.to=[" + l + ", 0.004]"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  const std::string path = std::string(LCMSPH_EXAMPLES) + "/validation/strip_1d_u01.toml";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf() << "\n" << appended;
  return lcmsph::load_case_from_string(text.str(), path, sets);
}

std::unique_ptr<FillSolver> make_solver(const Case& c) { return lcmsph::make_fill_solver(c); }

// Runs until the front's extent reaches x; returns the time.
double run_to(FillSolver& solver, double x) {
  while (!(solver.diagnostics().front_xmax >= x)) {
    solver.step();
    EXPECT_EQ(solver.check_health(0.05), "");
    if (::testing::Test::HasFailure()) return solver.time();
  }
  return solver.time();
}

// Least-squares slope dp/dx of the resin's pressures (relative to the output datum) with x in [a, b].
double pressure_slope(const FillSolver& solver, double a, double b) {
  const lcmsph::Particles& P = solver.particles();
  double n = 0, sx = 0, sp = 0, sxx = 0, sxp = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != lcmsph::ParticleKind::resin || P.x[i] < a || P.x[i] > b) continue;
    const double p = P.p[i];
    n += 1; sx += P.x[i]; sp += p; sxx += P.x[i] * P.x[i]; sxp += P.x[i] * p;
  }
  return (n * sxp - sx * sp) / (n * sxx - sx * sx);
}

// Zone 2 (x > L/2): eps 0.4 and K = 3e-10 against the bulk's 0.5 and 1e-9. The gradients are
// measured away from the step (the smoothed preform's reach and the kernel's: a support each side)
// and from the gate and the front. The weakly compressible solver's columns cross the step, and reach
// the front, once every dx / U, and its pressures swing at that rate (the resin between the gate and
// the step breathes: +-4 % in the gradients at one instant, with the density diffusion of delta-SPH
// that removes the noise from particle to particle): its gradients and gate pressure are the means
// over one such period, as the single-gate test's wetted area is over a row period.
void check_porosity_and_permeability_step(const std::string& solver_name, double L) {
  const std::string half = std::to_string(L / 2), far = std::to_string(L + 0.01);
  const Case c = strip(solver_name, L, {},
                       "[[zone]]\nname = \"dense\"\npoints = [[" + half + ", -0.01], [" + far + ", -0.01], [" + far +
                           ", 0.014], [" + half + ", 0.014]]\nporosity = " + fmt::format("{:g}", kEps2) + "\npermeability = " + fmt::format("{:g}", kK2) + "\n");
  ASSERT_EQ(c.zones.size(), 1u);
  const auto solver = make_solver(c);
  const double U = c.gates[0].velocity, mu = c.resin.viscosity;
  const double eps1 = 0.5, eps2 = kEps2, K1 = 1e-9, K2 = kK2;
  const double period = solver_name == "wcsph" ? c.sph.spacing / U : 0.0;
  // Front speed per zone, from the times at which it passes 20 %/45 % (zone 1) and 60 %/90 % (zone 2).
  const double t20 = run_to(*solver, 0.20 * L), t45 = run_to(*solver, 0.45 * L);
  const double t60 = run_to(*solver, 0.60 * L), t90 = run_to(*solver, 0.90 * L);
  const double speed1 = 0.25 * L / (t45 - t20), speed2 = 0.30 * L / (t90 - t60);
  const double margin = 0.006;
  const double g1_exact = eps1 * U * mu / K1, g2_exact = eps1 * U * mu / K2;
  // The gate pressure is the two zones' drops in series.
  const auto gate_exact = [&](double front) { return g1_exact * L / 2 + g2_exact * (front - L / 2); };
  double g1 = 0.0, g2 = 0.0, gate = 0.0, gate_reference = 0.0;
  int samples = 0;
  const double until = solver->time() + period;
  do {
    g1 += -pressure_slope(*solver, margin, L / 2 - margin);
    g2 += -pressure_slope(*solver, L / 2 + margin, 0.9 * L - margin);
    const lcmsph::FlowDiagnostics d = solver->diagnostics();
    gate += d.gate_pressures[0];
    gate_reference += gate_exact(d.front_xmax);
    ++samples;
    if (solver->time() < until) solver->step();
  } while (solver->time() < until);
  g1 /= samples; g2 /= samples; gate /= samples; gate_reference /= samples;
  std::printf("[ %s step ] front speed %.5f m/s (U %.5f, %+.2f %%) then %.5f (U eps1/eps2 %.5f, %+.2f %%); dp/dx "
              "%.4g Pa/m (%.4g, %+.2f %%) then %.4g (%.4g, %+.2f %%) over %d steps\n",
              solver_name.c_str(), speed1, U, 100 * (speed1 / U - 1), speed2, U * eps1 / eps2,
              100 * (speed2 / (U * eps1 / eps2) - 1), g1, g1_exact, 100 * (g1 / g1_exact - 1), g2, g2_exact,
              100 * (g2 / g2_exact - 1), samples);
  std::printf("[ %s step ] gate %.0f Pa (%.0f, %+.2f %%)\n", solver_name.c_str(), gate, gate_reference,
              100 * (gate / gate_reference - 1));
  EXPECT_NEAR(speed1, U, 0.02 * U);
  EXPECT_NEAR(speed2, U * eps1 / eps2, 0.02 * U * eps1 / eps2);
  EXPECT_NEAR(g1, g1_exact, 0.02 * g1_exact);
  EXPECT_NEAR(g2, g2_exact, 0.02 * g2_exact);
  EXPECT_NEAR(gate, gate_reference, 0.02 * gate_reference);
  const lcmsph::FlowDiagnostics d = solver->diagnostics();
  EXPECT_LT(std::abs(d.mass_balance_error()), 1e-9);
  EXPECT_EQ(d.leaked_particles, 0u);
}

TEST(ZonedPreform, DarcyStripAcrossAPorosityAndPermeabilityStep) { check_porosity_and_permeability_step("darcy", 0.15); }
TEST(ZonedPreform, WcsphStripAcrossAPorosityAndPermeabilityStep) { check_porosity_and_permeability_step("wcsph", 0.04); }

// Capillary pressure per zone ("auto", eqs. 3-4 from each region's own K and eps): a non-wetting melt
// (gamma 1 N/m, theta 140 degrees, as in metal infiltration) through the same step, against the same
// strip with capillarity off. At a velocity gate the flow is the same, so the gate pressures differ by
// the p_c of the zone the front is in: +12.1 kPa in the bulk, +19.8 kPa in the zone (with a uniform p_c
// the Darcy solver's shift is exact to the pascal). The strips' particles part ways in the last bits
// once the front's pressure jumps at the step, and the drops (some 300 kPa on the Darcy solver's 8 cm)
// then differ by a few hundred Pa from step to step: the shift is averaged over the steps while the
// front crosses each zone's middle.
void check_zone_capillary_pressure(const std::string& solver_name, double L) {
  const std::string half = std::to_string(L / 2), far = std::to_string(L + 0.01);
  const std::string zone = "[[zone]]\nname = \"dense\"\npoints = [[" + half + ", -0.01], [" + far + ", -0.01], [" + far +
                           ", 0.014], [" + half + ", 0.014]]\nporosity = " + fmt::format("{:g}", kEps2) +
                           "\npermeability = " + fmt::format("{:g}", kK2) + "\n";
  // A fixed step for the Darcy solver (below its Courant limit, 3 ms in the zone) so that both strips
  // step through the same times; the weakly compressible one's is fixed by its sound speed.
  // Both strips with the pressure gradient that the capillary one takes (its CSF jump keeps the
  // symmetric form; without capillarity the zoned porosity would take the consistent one).
  std::vector<std::string> without = {"resin.surface_tension=1.0", "resin.contact_angle=140.0", "darcy.max_time_step=0.001",
                                      "sph.pressure_gradient=\"symmetric\""};
  std::vector<std::string> with = without;
  with.push_back("capillary.pressure=auto");
  const auto solver = make_solver(strip(solver_name, L, with, zone));
  const auto reference = make_solver(strip(solver_name, L, without, zone));
  const double pc1 = lcmsph::capillary_pressure_from_pores(1.0, 140.0, 1e-9, 0.5);
  const double pc2 = lcmsph::capillary_pressure_from_pores(1.0, 140.0, kK2, kEps2);
  for (const auto& [from, to, pc] : {std::tuple{0.15 * L, 0.40 * L, pc1}, std::tuple{0.60 * L, 0.90 * L, pc2}}) {
    run_to(*solver, from);
    double sum = 0.0;
    int steps = 0;
    while (solver->diagnostics().front_xmax < to) {
      solver->step();
      while (reference->time() < solver->time() - 1e-12) reference->step();
      ASSERT_NEAR(reference->time(), solver->time(), 1e-12);
      sum += solver->diagnostics().gate_pressures[0] - reference->diagnostics().gate_pressures[0];
      ++steps;
    }
    const double shift = sum / steps;
    std::printf("[ %s zone capillary ] front from %.0f to %.0f mm: gate pressure shifted by %.0f Pa on average over %d "
                "steps, p_c of its zone %.0f Pa (%+.2f %%)\n", solver_name.c_str(), 1e3 * from, 1e3 * to, shift, steps,
                pc, 100.0 * (shift / pc - 1.0));
    EXPECT_NEAR(shift, pc, 0.02 * pc);
  }
}

TEST(ZonedPreform, DarcyCapillaryPressureOfTheZoneTheFrontIsIn) { check_zone_capillary_pressure("darcy", 0.08); }
TEST(ZonedPreform, WcsphCapillaryPressureOfTheZoneTheFrontIsIn) { check_zone_capillary_pressure("wcsph", 0.04); }

// K1 = 2e-9 at 30 degrees to the strip, K2 = 5e-10: (K^-1)_xx = cos^2/K1 + sin^2/K2.
void check_rotated_tensor(const std::string& solver_name, double L) {
  const Case c = strip(solver_name, L, {"preform.permeability=2e-9", "preform.permeability_2=5e-10", "preform.angle=30.0"});
  const auto solver = make_solver(c);
  const double U = c.gates[0].velocity, mu = c.resin.viscosity, eps = c.preform.porosity;
  const double a = 30.0 * 3.14159265358979323846 / 180.0;
  const double inverse_xx = std::cos(a) * std::cos(a) / 2e-9 + std::sin(a) * std::sin(a) / 5e-10;
  run_to(*solver, 0.8 * L);
  const double g = -pressure_slope(*solver, 0.006, 0.8 * L - 0.006), g_exact = eps * U * mu * inverse_xx;
  // The front is an isobar, and the isobars lean: grad p = (1, -K_xy / K_yy) dp/dx, so its extent runs
  // ahead of its mean position, the mean over the strip's four rows of the row's farthest resin (+ dx/2),
  // which is U t.
  const lcmsph::FlowDiagnostics d = solver->diagnostics();
  double row_front[4] = {0, 0, 0, 0};
  const lcmsph::Particles& P = solver->particles();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == lcmsph::ParticleKind::resin) {
      const int row = std::clamp(static_cast<int>(P.y[i] / 0.001), 0, 3);
      row_front[row] = std::max(row_front[row], P.x[i] + 0.0005);
    }
  const double front = U * d.time, mean_front = 0.25 * (row_front[0] + row_front[1] + row_front[2] + row_front[3]);
  std::printf("[ %s rotated K ] dp/dx %.4g Pa/m (eps U mu (K^-1)_xx %.4g, %+.2f %%); mean front %.2f mm (U t %.2f, "
              "%+.2f %%), extent %.2f mm\n",
              solver_name.c_str(), g, g_exact, 100 * (g / g_exact - 1), 1e3 * mean_front, 1e3 * front,
              100 * (mean_front / front - 1), 1e3 * d.front_xmax);
  EXPECT_NEAR(g, g_exact, 0.02 * g_exact);
  EXPECT_NEAR(mean_front, front, 0.01 * front);
  EXPECT_EQ(d.leaked_particles, 0u) << "resin went through a wall";
}

TEST(AnisotropicPreform, DarcyStripWithTheTensorAtAnAngle) { check_rotated_tensor("darcy", 0.15); }
TEST(AnisotropicPreform, WcsphStripWithTheTensorAtAnAngle) { check_rotated_tensor("wcsph", 0.04); }

}  // namespace

namespace {

// The filled region (resin and the port, which the resin surrounds) by its second moments: for an
// ellipse of semi-axes a >= b at angle theta the covariance has eigenvalues a^2/4, b^2/4 along them.
struct Ellipse {
  double mean_radius = 0.0;  // sqrt(area / pi)
  double axis_ratio = 0.0;   // a / b
  double angle_deg = 0.0;    // of the major axis, in (-90, 90]
};

Ellipse filled_ellipse(const lcmsph::DarcySolver& s, lcmsph::Vec2 centre, double r0) {
  const lcmsph::Particles& P = s.particles();
  const double pi = 3.14159265358979323846;
  double area = pi * r0 * r0, sxx = pi * r0 * r0 * r0 * r0 / 4, syy = sxx, sxy = 0.0;  // the port's
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != lcmsph::ParticleKind::resin) continue;
    const double v = P.m[i] / P.rho[i], x = P.x[i] - centre.x, y = P.y[i] - centre.y;
    area += v;
    sxx += v * x * x;
    syy += v * y * y;
    sxy += v * x * y;
  }
  const double mean = 0.5 * (sxx + syy), diff = 0.5 * (sxx - syy);
  const double root = std::sqrt(diff * diff + sxy * sxy);
  Ellipse e;
  e.mean_radius = std::sqrt(area / pi);
  e.axis_ratio = std::sqrt((mean + root) / (mean - root));
  e.angle_deg = 0.5 * std::atan2(2 * sxy, sxx - syy) * 180 / pi;
  return e;
}

// Issue 6's acceptance: the front of radial injection into an orthotropic preform is an ellipse whose
// axis ratio tends to sqrt(K1/K2), at 0 and at 30 degrees. Here K1/K2 = 2 (ratio 1.414). The port, a
// circle in the real coordinates, is an ellipse in those where the flow is isotropic, and its imprint
// on the front fades only as the front grows: the independent finite-volume oracle (tests/support,
// exact for a tensor along the lattice's axes) has the ratio 4.2 % low at rf = 4.5 r0, 2.5 % at 6 r0 and
// 1.4 % at 8 r0. So the solver is held to the oracle within 1 % from 4.5 r0 on, to sqrt(K1/K2) within
// 3 % from 5.5 r0 on (where the oracle is within 3 %), and at 30 degrees to its own 0-degree ratios
// within 0.5 % with the major axis along K1 (the oracle has no off-diagonal terms).
const double kRadii[] = {4.5, 5.0, 6.0, 7.0, 8.0};

std::vector<Ellipse> orthotropic_fronts(double angle, std::vector<double>* oracle_ratios) {
  const Case c = lcmsph::load_case(std::string(LCMSPH_EXAMPLES) + "/zones/radial_orthotropic.toml",
                                   {fmt::format("preform.angle={}", angle)});
  lcmsph::DarcySolver s(c);
  std::unique_ptr<lcmsph::oracle::DarcyFillOracle> oracle;
  if (oracle_ratios) oracle = std::make_unique<lcmsph::oracle::DarcyFillOracle>(s.mold(), lcmsph::oracle::settings_from_case(c));
  const lcmsph::Vec2 centre = c.mold.circle_holes.at(0).centre;
  const double r0 = c.mold.circle_holes.at(0).radius, expected = std::sqrt(c.preform.permeability / c.preform.permeability_2);
  std::vector<Ellipse> fronts;
  for (double x : kRadii) {
    while (filled_ellipse(s, centre, r0).mean_radius < x * r0) {
      s.step();
      EXPECT_EQ(s.check_health(0.0), "");
      if (::testing::Test::HasFailure()) return fronts;
    }
    const Ellipse e = filled_ellipse(s, centre, r0);
    fronts.push_back(e);
    std::printf("[ orthotropic %2.0f deg ] rf = %.1f r0 (t = %.3f s): axis ratio %.4f (sqrt(K1/K2) %.4f, %+.2f %%), major "
                "axis at %+.2f deg",
                angle, e.mean_radius / r0, s.time(), e.axis_ratio, expected, 100 * (e.axis_ratio / expected - 1), e.angle_deg);
    if (oracle) {  // the same injected volume (a constant-rate port): the same time
      oracle->run_until(s.time());
      const double pi = 3.14159265358979323846, cell = c.sph.spacing * c.sph.spacing;
      double sxx = pi * r0 * r0 * r0 * r0 / 4, syy = sxx;
      for (std::size_t k = 0; k < oracle->cells().size(); ++k) {
        const double f = oracle->fill_factors()[k] * cell, dx = oracle->cells()[k].x - centre.x, dy = oracle->cells()[k].y - centre.y;
        sxx += f * (dx * dx + cell / 12);  // a cell's own second moment
        syy += f * (dy * dy + cell / 12);
      }
      oracle_ratios->push_back(std::sqrt(sxx / syy));
      std::printf("; oracle %.4f (%+.2f %%), solver %+.2f %% of it", oracle_ratios->back(),
                  100 * (oracle_ratios->back() / expected - 1), 100 * (e.axis_ratio / oracle_ratios->back() - 1));
    }
    std::printf("\n");
    EXPECT_EQ(s.diagnostics().leaked_particles, 0u);
  }
  return fronts;
}

TEST(AnisotropicPreform, DarcyRadialFrontIsAnEllipseAlongK1AtZeroAnd30Degrees) {
  const double expected = std::sqrt(2.0);
  std::vector<double> oracle;
  const std::vector<Ellipse> along_x = orthotropic_fronts(0.0, &oracle);
  ASSERT_EQ(along_x.size(), std::size(kRadii));
  const std::vector<Ellipse> rotated = orthotropic_fronts(30.0, nullptr);
  ASSERT_EQ(rotated.size(), std::size(kRadii));
  for (std::size_t k = 0; k < std::size(kRadii); ++k) {
    EXPECT_NEAR(along_x[k].axis_ratio, oracle[k], 0.01 * oracle[k]) << "rf/r0 " << kRadii[k];
    if (kRadii[k] >= 5.5) {
      EXPECT_NEAR(along_x[k].axis_ratio, expected, 0.03 * expected) << "rf/r0 " << kRadii[k];
      EXPECT_NEAR(rotated[k].axis_ratio, expected, 0.03 * expected) << "rf/r0 " << kRadii[k];
    }
    EXPECT_NEAR(rotated[k].axis_ratio, along_x[k].axis_ratio, 0.005 * along_x[k].axis_ratio) << "rf/r0 " << kRadii[k];
    EXPECT_NEAR(along_x[k].angle_deg, 0.0, 1.0) << "rf/r0 " << kRadii[k];
    EXPECT_NEAR(rotated[k].angle_deg, 30.0, 1.0) << "rf/r0 " << kRadii[k];
  }
}

}  // namespace

namespace {

// Race-tracking (issue 6): a 10 cm x 2.5 cm plate infused at 1 bar from its left edge and vented along
// its right edge (examples/zones/race_tracking.toml, scaled down), with a 3 mm channel along the top
// edge of K_channel = 1, 3 and 10 times the bulk's. When the bulk's front (the rows in the middle
// fifth of the height) is half-way, the channel's front leads it by a distance that must be positive
// and grow with K_channel (and be within a spacing of zero without a channel); the fill time (99 %)
// falls as the channel carries resin to the far end.
struct RaceTrack {
  double lead = 0.0;       // m
  double half_way = 0.0;   // s, when the bulk's front is half-way
  double fill_time = 0.0;  // s
};

RaceTrack race_track(double channel_permeability) {
  const Case c = lcmsph::load_case(
      std::string(LCMSPH_EXAMPLES) + "/zones/race_tracking.toml",
      {"mold.outline=[[0.0, 0.0], [0.1, 0.0], [0.1, 0.025], [0.0, 0.025]]", "gate.inlet.to=[0.0, 0.025]",
       "vent.outlet.from=[0.1, 0.0]", "vent.outlet.to=[0.1, 0.025]",
       "zone.channel.points=[[-0.01, 0.022], [0.11, 0.022], [0.11, 0.035], [-0.01, 0.035]]",
       fmt::format("zone.channel.permeability={}", channel_permeability)});
  lcmsph::DarcySolver s(c);
  const lcmsph::Particles& P = s.particles();
  auto fronts = [&P]() {
    double bulk = 0.0, channel = 0.0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] != lcmsph::ParticleKind::resin) continue;
      if (P.y[i] > 0.010 && P.y[i] < 0.015) bulk = std::max(bulk, P.x[i]);
      if (P.y[i] > 0.022) channel = std::max(channel, P.x[i]);
    }
    return std::pair{bulk, channel};
  };
  RaceTrack r;
  while (fronts().first < 0.05) {
    s.step();
    const std::string health = s.check_health(0.0);
    EXPECT_EQ(health, "");
    if (!health.empty()) return r;
  }
  const auto [bulk, channel] = fronts();
  r.lead = channel - bulk;
  r.half_way = s.time();
  std::size_t leaked = 0;
  while (s.filled_fraction() < c.simulation.fill_threshold && s.time() < c.simulation.end_time) {
    s.step();
    const std::string health = s.check_health(0.0);
    EXPECT_EQ(health, "");
    if (!health.empty()) return r;
    if (s.diagnostics().leaked_particles != leaked) {
      leaked = s.diagnostics().leaked_particles;
      std::printf("leak at t = %.4f s: %zu, last at (%.5f, %.5f)\n", s.time(), leaked, s.diagnostics().last_leak.x, s.diagnostics().last_leak.y);
    }
  }
  r.fill_time = s.time();
  std::printf("[ race-tracking ] K_channel = %.0f K: lead %.1f mm when the bulk is half-way (t = %.3f s), fill time %.3f s\n",
              channel_permeability / c.preform.permeability, 1e3 * r.lead, r.half_way, r.fill_time);
  EXPECT_EQ(s.diagnostics().leaked_particles, 0u);
  return r;
}

TEST(ZonedPreform, RaceTrackingChannelLeadsTheFrontAndShortensTheFill) {
  const RaceTrack none = race_track(1e-9), three = race_track(3e-9), ten = race_track(1e-8);
  std::printf("[ race-tracking ] fill time %.3f s without a channel, %+.1f %% with 3 K, %+.1f %% with 10 K\n", none.fill_time,
              100 * (three.fill_time / none.fill_time - 1), 100 * (ten.fill_time / none.fill_time - 1));
  EXPECT_LT(std::abs(none.lead), 0.0015);
  EXPECT_GT(three.lead, 0.002);
  EXPECT_GT(ten.lead, three.lead + 0.002);
  EXPECT_LT(ten.fill_time, three.fill_time);
  EXPECT_LT(three.fill_time, none.fill_time);
}

}  // namespace
