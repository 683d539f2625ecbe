// Whole filling simulations of a closed 1 cm x 1 cm square mold: a 4 mm gate in the middle of the top
// edge at 0.05 m/s, one 2 mm vent on the left edge at the bottom-left corner, walls everywhere else,
// dx = 1 mm, h = 1.5 dx, the Table 1 resin. Checks that the walls hold (no resin outside the outline,
// no leaked particle), that the resin is accounted for, and that the wetted area grows at U w
// (docs/model.md, "2D mass balance at constant rate": U w / A = 2 per second) before resin reaches the vent.
//
// Bookkeeping. Mass is conserved exactly: the resin mass equals the mass of the gate-buffer particles
// that became resin (tracked here step by step) minus what left. The *volume* is not: the filled
// fraction is sum m/rho of the resin now, the injected volume sum m/rho at conversion, and a resin
// particle's density changes after it enters (eq. 11), so the two differ by up to about twice the
// density variation (measured: at most 4.0e-4 over the first 0.1 s and 1.1e-3 by 0.44 s, with density
// variations of up to 0.47 %); an identity to 1e-9 does not hold by construction. The mass identity is
// checked to 1e-12 while nothing has left the mold (measured: bit-exact).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "case/case_loader.hpp"
#include "geometry/mold.hpp"
#include "solvers/wcsph_solver.hpp"

namespace {

using lcmsph::ParticleKind;
using lcmsph::WcsphSolver;

constexpr const char* kSquareMold = R"(
[simulation]
solver = "wcsph"
end_time = 0.1
output_interval = 0.01
fill_threshold = 0.99

[resin]                   # Table 1 of the paper
viscosity = 0.1
density = 1400.0
surface_tension = 0.035
contact_angle = 40.0

[preform]
porosity = 0.5
permeability = 1e-9

[capillary]
pressure = "off"

[sph]
spacing = 1e-3            # quartic kernel (the default), h = 1.5 dx

[mold]
outline = [[0.0, 0.0], [0.01, 0.0], [0.01, 0.01], [0.0, 0.01]]

[[gate]]
name = "gate"
from = [0.003, 0.01]
to = [0.007, 0.01]
velocity = 0.05

[[vent]]
name = "corner"
from = [0.0, 0.0]
to = [0.0, 0.002]

[output]
snapshots = false
)";

constexpr double kSide = 0.01, kArea = kSide * kSide;  // m, m^2
constexpr double kU = 0.05, kGateWidth = 0.004;        // m/s, m

double resin_mass(const lcmsph::Particles& P) {
  double m = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == ParticleKind::resin) m += P.m[i];
  return m;
}

// Runs the square mold to `end_time` with the given kernel and checks everything along the way.
void run_square_mold(const std::string& kernel, double end_time) {
  const lcmsph::Case c = lcmsph::load_case_from_string(
      kSquareMold, "square.toml", {"simulation.end_time=" + std::to_string(end_time), "sph.kernel=\"" + kernel + "\""});
  WcsphSolver solver(c);
  const double dx = c.sph.spacing;
  const double rate = kU * kGateWidth / kArea;  // 2 per second
  ASSERT_NEAR(solver.derived().cavity_area, kArea, 1e-15);
  ASSERT_NEAR(solver.gates().volume_rate(), kU * kGateWidth, 1e-15);

  const auto start = std::chrono::steady_clock::now();
  // Rows of the gate buffer cross the gate line at t = (l + 1/2) dx / U (0.01 s, 0.03 s, ...): sample
  // halfway between crossings, at t = k dx / U, where exactly k rows have entered.
  const double row_time = dx / kU;
  double first_time = -1.0, first_fraction = 0.0, last_time = -1.0, last_fraction = 0.0;
  double worst_volume_balance = 0.0, worst_mass_balance = 0.0, worst_outside = 0.0, max_variation = 0.0;
  bool removed_any = false;  // once resin has left (vent or leak), the mass of what left is unknown here
  double injected_mass = resin_mass(solver.particles());
  long next_row = 1;
  std::vector<ParticleKind> kinds_before;
  while (solver.time() < c.simulation.end_time) {
    kinds_before = solver.particles().kind;
    const std::size_t n_before = kinds_before.size();
    solver.step();
    const lcmsph::Particles& P = solver.particles();
    const lcmsph::FlowDiagnostics d = solver.diagnostics();
    if (d.vented_volume > 0.0 || d.leaked_particles > 0) removed_any = true;
    if (!removed_any) {
      // Nothing removed: particles keep their index, converted ones turn from inlet to resin and as
      // many new buffer particles are appended.
      std::size_t converted = 0;
      for (std::size_t i = 0; i < n_before; ++i) {
        if (kinds_before[i] == ParticleKind::inlet && P.kind[i] == ParticleKind::resin) {
          injected_mass += P.m[i];
          ++converted;
        }
      }
      ASSERT_EQ(P.size(), n_before + converted) << "at t = " << solver.time();
      const double mass = resin_mass(P);
      if (mass > 0.0) {
        worst_mass_balance = std::max(worst_mass_balance, std::abs(mass / injected_mass - 1.0));
        ASSERT_NEAR(mass, injected_mass, 1e-12 * injected_mass) << "resin mass at t = " << solver.time();
      }
    }
    if (solver.steps() % 100 == 0) { ASSERT_EQ(solver.check_health(0.03), ""); }
    if (solver.steps() % 200 == 0) {
      const double tol = 0.1 * dx;
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != ParticleKind::resin) continue;
        worst_outside = std::max({worst_outside, -P.x[i], P.x[i] - kSide, -P.y[i], P.y[i] - kSide});
        const bool inside = P.x[i] >= -tol && P.x[i] <= kSide + tol && P.y[i] >= -tol && P.y[i] <= kSide + tol;
        ASSERT_TRUE(inside) << "resin outside the mold at t = " << solver.time() << ": (" << P.x[i] / dx << ", "
                            << P.y[i] / dx << ") dx, v = (" << P.vx[i] << ", " << P.vy[i] << ") m/s, p = " << P.p[i]
                            << " Pa";
      }
    }
    if (solver.time() >= next_row * row_time - 0.5 * solver.time_step()) {
      max_variation = std::max(max_variation, d.max_density_variation);
      const double expected = (d.injected_volume - d.vented_volume) / kArea;
      const double balance = d.filled_fraction / expected - 1.0;
      worst_volume_balance = std::max(worst_volume_balance, std::abs(balance));
      std::printf("[ square %s ] t = %.4f s: filled %.5f, (injected - vented)/A %.5f (%+.2e), U w t / A %.5f, "
                  "max |drho|/rho0 %.2f %%, vented %.2e m^2, leaked %zu\n",
                  kernel.c_str(), d.time, d.filled_fraction, expected, balance, rate * d.time,
                  100 * d.max_density_variation, d.vented_volume, d.leaked_particles);
      // Volume: equal up to the density change of the resin since it entered (see the top).
      EXPECT_LE(std::abs(balance), 2.0 * max_variation) << "volume bookkeeping at t = " << d.time;
      // Exactly k rows of the gate (k w/dx particles of volume dx^2 each) have entered.
      const double rows_volume = next_row * kU * kGateWidth * row_time;
      EXPECT_NEAR(d.injected_volume, rows_volume, 1e-9 * rows_volume) << "injected volume at t = " << d.time;
      EXPECT_EQ(d.leaked_particles, 0u) << "resin went through a wall by t = " << d.time;
      if (d.vented_volume == 0.0) {
        if (first_time < 0.0) { first_time = d.time; first_fraction = d.filled_fraction; }
        last_time = d.time;
        last_fraction = d.filled_fraction;
      }
      ++next_row;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const lcmsph::FlowDiagnostics d = solver.diagnostics();
  EXPECT_EQ(d.leaked_particles, 0u) << "resin went through a wall";
  ASSERT_GT(last_time, first_time + 0.05);
  const double measured_rate = (last_fraction - first_fraction) / (last_time - first_time);
  std::printf("[ square %s ] %lld steps in %.1f s (dt %.3e s): fill rate %.4f /s from %.2f to %.2f s (U w / A = "
              "%.4f /s, %+.2f %%); worst volume balance %.2e (max density variation %.2f %%), worst mass balance "
              "%.1e; worst excursion outside %.3f dx; vented %.3e m^2\n",
              kernel.c_str(), solver.steps(), seconds, solver.time_step(), measured_rate, first_time, last_time, rate,
              100 * (measured_rate / rate - 1), worst_volume_balance, 100 * max_variation, worst_mass_balance,
              worst_outside / dx, d.vented_volume);
  EXPECT_NEAR(measured_rate, rate, 0.02 * rate);
  // Wall time is printed, not asserted: on an idle 2-core machine 0.1 s of flow takes 1.2 s and 0.44 s
  // takes 4 s (OMP_NUM_THREADS=1), but with the CPUs oversubscribed the OpenMP loops of these few hundred
  // particles ran 30 times slower (153 s for 0.44 s).
}

// The first 0.1 s with the paper's quartic kernel: the resin spreads under the gate along the top wall.
TEST(WallsAndCorners, SquareMoldFirstTenthOfASecondQuartic) { run_square_mold("quartic", 0.1); }

// Until just before resin reaches the vent (about 0.47 s), with resin along all four walls and in the
// corners. Wendland C2 (the validation examples' kernel) holds: no excursion beyond the walls.
TEST(WallsAndCorners, SquareMoldUntilTheVentWendland) { run_square_mold("wendland_c2", 0.44); }

// The quartic kernel holds too. It once let resin through: at t = 0.280 s a particle near the top-left
// corner, at the ragged front and in tension (p = -5 kPa), moved up into the top wall and was counted
// as leaked at 0.288 s, because the wall particles took its tension (the extrapolation continued it into
// the wall) and the symmetric pressure term then attracted. Walls only push now (resin-wall pressures
// clipped at zero, physics/pressure_gradient.cpp), and this test keeps it so.
TEST(WallsAndCorners, SquareMoldUntilTheVentQuartic) { run_square_mold("quartic", 0.44); }

// A tooth of the comb at 2 mm (tests/data/comb_tooth_2mm.toml), whose faces are off the lattice's
// phase: resin turns round both convex top corners of the tooth and runs down its faces. With the
// walls on the lattice nodes, the first layer behind each face lay 0.875 dx deep and two particles were
// pushed 0.25 dx past a face just below a top corner (0.39 dx from the corner's wall particle) and
// removed as leaked, at 0.87 and 0.97 s; with the layers fitted to the edges (geometry/fitted_walls)
// the deepest excursion past a face is 0.018 dx.
TEST(WallsAndCorners, ToothOfTheCombAt2mmHoldsAtItsConvexCorners) {
  const lcmsph::Case c = lcmsph::load_case(std::string(LCMSPH_TEST_DATA) + "/comb_tooth_2mm.toml", {});
  const lcmsph::Mold mold(c.mold, c.gates, c.vents);
  WcsphSolver solver(c);
  const double dx = c.sph.spacing;
  double deepest = 0.0;  // beyond the faces of the tooth, outside the cavity
  lcmsph::Vec2 deepest_at{0.0, 0.0};
  while (solver.time() < c.simulation.end_time) {
    solver.step();
    if (solver.steps() % 200 != 0) continue;
    ASSERT_EQ(solver.check_health(0.05), "") << "t = " << solver.time();
    const lcmsph::Particles& P = solver.particles();
    for (std::size_t i = 0; i < P.size(); ++i) {
      const lcmsph::Vec2 x{P.x[i], P.y[i]};
      if (P.kind[i] != ParticleKind::resin || x.y < 0.0 || mold.inside_cavity(x)) continue;  // below 0: vented
      if (mold.distance_to_boundary(x) > deepest) deepest = mold.distance_to_boundary(x), deepest_at = x;
    }
  }
  const lcmsph::FlowDiagnostics d = solver.diagnostics();
  std::printf("[ comb tooth 2 mm ] t = %.2f s, filled %.3f: deepest resin beyond a wall %.3f dx (at %.4f, %.4f m), "
              "leaked %zu\n", d.time, d.filled_fraction, deepest / dx, deepest_at.x, deepest_at.y, d.leaked_particles);
  EXPECT_GT(d.filled_fraction, 0.6);  // the resin has turned both corners and run down the faces
  EXPECT_EQ(d.leaked_particles, 0u) << "resin went through the tooth";
}

}  // namespace
