// The weakly compressible solver's terms for zoned porosity, on the lattice of test_physics_terms:
//   the density diffusion of delta-SPH (physics/density_diffusion): zero for a linear density, also
//   at the lattice's edge; it damps a checkerboard and conserves sum V rho; it acts on the intrinsic
//   density rho* / s, so a porosity gradient is not diffused;
//   the consistent pressure gradient (physics/pressure_gradient): exact for a linear pressure on a
//   graded lattice (spacing 1 -> 1.25 dx, as across a porosity step), where the symmetric form is off
//   by its repulsion at the absolute pressure;
//   the smoothed preform (physics/smooth_preform): across a step, the drop int (mu K^-1)~ dx is the
//   sharp preform's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "geometry/preform_map.hpp"
#include "physics/density_diffusion.hpp"
#include "physics/preform_regions.hpp"
#include "physics/pressure_gradient.hpp"
#include "physics/smooth_preform.hpp"
#include "sph_lattice.hpp"

namespace lcmsph {
namespace {

using namespace test_lattice;

constexpr double c_s = 230.0;  // m/s
constexpr double delta = 0.1;

double coefficient(const Lattice& L) { return delta * L.kernel.h() * c_s; }

void diffuse(Lattice& L) {
  renormalised_density_gradient(L.P, L.lists, L.pairs, 1.0 / L.moment, L.F);
  add_density_diffusion(L.P, L.lists, L.pairs, coefficient(L), L.F);
}

class ZonedTerms : public ::testing::TestWithParam<KernelType> {};

TEST_P(ZonedTerms, DensityDiffusionVanishesForALinearDensityAndItsGradientIsExactAtTheEdge) {
  Lattice L(GetParam());
  const double a = 50.0, b = -20.0;  // kg/m^4: the 1D strip's is some 300
  for (std::size_t i = 0; i < L.P.size(); ++i) L.P.rho[i] = rho0 + a * L.P.x[i] + b * L.P.y[i];
  L.prepare();
  diffuse(L);
  // Scale of one pair's term: delta h c_s * 2 |grad rho| / dx * |grad W| V ~ delta c_s |grad rho| / dx.
  const double scale = delta * c_s * std::hypot(a, b) / dx;
  std::size_t full = 0;
  for (std::size_t i = 0; i < L.P.size(); ++i) {
    // Renormalised by the resin-only moment: exact everywhere, the lattice's corners included.
    EXPECT_NEAR(L.F.density_gradient_x[i], a, 1e-8 * a) << i;
    EXPECT_NEAR(L.F.density_gradient_y[i], b, 1e-8 * std::abs(b)) << i;
    EXPECT_LE(std::abs(L.F.drho[i]), 1e-10 * scale) << i;
    full += L.F.full_support[i] != 0.0;
  }
  // The edge (a front: no neighbours beyond) has no full support; the interior has.
  for (std::size_t i : L.interior(L.reach)) EXPECT_EQ(L.F.full_support[i], 1.0) << i;
  EXPECT_EQ(L.F.full_support[0], 0.0);
  EXPECT_LT(full, L.P.size());
}

TEST_P(ZonedTerms, DensityDiffusionDampsACheckerboardAndConservesTheDensityIntegral) {
  Lattice L(GetParam());
  const double amplitude = 0.01;  // kg/m^3: 0.5 kPa at c_s = 230 m/s
  set_checkerboard(L, amplitude);
  L.prepare();
  diffuse(L);
  double integral = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < L.P.size(); ++i) {
    integral += L.F.volume[i] * L.F.drho[i];
    largest = std::max(largest, std::abs(L.F.drho[i]));
  }
  for (std::size_t i : L.interior(L.reach)) {
    const double perturbation = L.P.rho[i] - rho0;
    EXPECT_LT(L.F.drho[i] * perturbation, 0.0) << i;  // towards the mean
  }
  // The rate of the interior's highest mode against its time scale h / (delta c_s), the diffusion's:
  // order one (the first-order rates differ by the kernel's Laplacian of a checkerboard).
  const std::size_t centre = static_cast<std::size_t>(n_side / 2 * n_side + n_side / 2);
  const double rate = std::abs(L.F.drho[centre]) / amplitude * L.kernel.h() / (delta * c_s);
  std::printf("[ %s ] checkerboard of +-%.2g kg/m^3: D / amplitude = %.3g delta c_s / h; sum V D = %.2e (largest |D| %.2e)\n",
              kernel_name(L.type).c_str(), amplitude, rate, integral, largest);
  EXPECT_GT(rate, 0.1);
  EXPECT_LT(rate, 100.0);
  EXPECT_LE(std::abs(integral), 1e-12 * largest * dx * dx * static_cast<double>(L.P.size()));
}

TEST_P(ZonedTerms, DensityDiffusionActsOnTheIntrinsicDensityNotOnTheResinPerMixtureVolume) {
  Lattice L(GetParam());
  const std::vector<double> s = set_smoothed_porosity_step(L);
  // Read as an intrinsic density, the same rho* is diffused.
  L.prepare();
  diffuse(L);
  double wrong = 0.0;
  for (std::size_t i = 0; i < L.P.size(); ++i) wrong = std::max(wrong, std::abs(L.F.drho[i]));
  EXPECT_GT(wrong, 1.0);  // kg/m^3/s
  L.F.porosity_scale = s;
  L.prepare();
  diffuse(L);
  for (std::size_t i = 0; i < L.P.size(); ++i) EXPECT_LE(std::abs(L.F.drho[i]), 1e-9 * wrong) << i;
}

// Columns at x_k = dx (k + k^2 / (8 (n - 1))): the spacing grows from dx to 1.25 dx, as across a step
// from eps 0.5 to 0.4; each particle's mass is rho0 times its spacing times dx.
void grade(Lattice& L) {
  const double n = static_cast<double>(n_side - 1);
  for (std::size_t i = 0; i < L.P.size(); ++i) {
    const double k = std::round(L.P.x[i] / dx);
    L.P.x[i] = dx * (k + k * k / (8.0 * n));
    L.P.m[i] = rho0 * dx * dx * (1.0 + 2.0 * k / (8.0 * n));
    L.P.rho[i] = rho0;
  }
}

TEST_P(ZonedTerms, ConsistentPressureGradientIsExactForALinearPressureOnAGradedLattice) {
  Lattice L(GetParam());
  grade(L);
  const double p0 = 2.5e5, G = 1.67e7;  // Pa, Pa/m: the 1D strip's zone 2 at the step
  for (std::size_t i = 0; i < L.P.size(); ++i) L.P.p[i] = p0 - G * L.P.x[i];
  L.prepare();
  add_consistent_pressure_gradient(L.P, L.lists, L.pairs, 1.0 / L.moment, 0.0, L.F);
  const double expected = G / rho0;
  double worst_consistent = 0.0;
  for (std::size_t i : L.interior(L.reach)) {
    EXPECT_NEAR(L.F.ax[i], expected, 1e-8 * expected) << i;
    EXPECT_NEAR(L.F.ay[i], 0.0, 1e-8 * expected) << i;
    worst_consistent = std::max(worst_consistent, std::abs(L.F.ax[i] / expected - 1.0));
  }
  // The symmetric form with the moment correction, on the same particles.
  L.prepare();
  add_symmetric_pressure_gradient(L.P, L.lists, L.pairs, 1.0, L.F);
  correct_pressure_gradient_by_moments(L.P, L.lists, L.pairs, 1.0 / L.moment, L.F);
  double worst_symmetric = 0.0;
  for (std::size_t i : L.interior(L.reach)) worst_symmetric = std::max(worst_symmetric, std::abs(L.F.ax[i] / expected - 1.0));
  std::printf("[ %s ] p0 - G x on a lattice graded from dx to 1.25 dx: worst rel. dev. consistent %.1e, symmetric %.1e\n",
              kernel_name(L.type).c_str(), worst_consistent, worst_symmetric);
  EXPECT_GT(worst_symmetric, 0.01);
}

TEST_P(ZonedTerms, ConsistentPressureGradientsOrderingPressureVanishesInsideALattice) {
  Lattice L(GetParam());
  const double p0 = 3e5, ordering = 1.5e4;
  for (std::size_t i = 0; i < L.P.size(); ++i) L.P.p[i] = p0;
  L.prepare();
  add_consistent_pressure_gradient(L.P, L.lists, L.pairs, 1.0 / L.moment, ordering, L.F);
  const double scale = ordering / (rho0 * L.kernel.h());
  for (std::size_t i : L.interior(L.reach)) {
    EXPECT_LE(std::abs(L.F.ax[i]), 1e-9 * scale) << i;
    EXPECT_LE(std::abs(L.F.ay[i]), 1e-9 * scale) << i;
  }
  // At the edge (a front) the symmetric form: pushed outwards at the absolute pressure.
  EXPECT_LT(L.F.ax[static_cast<std::size_t>(n_side / 2 * n_side)], -0.1 * p0 / (rho0 * L.kernel.h()));
}

INSTANTIATE_TEST_SUITE_P(Kernels, ZonedTerms, ::testing::Values(KernelType::quartic, KernelType::wendland_c2),
                         [](const ::testing::TestParamInfo<KernelType>& info) { return kernel_name(info.param); });

TEST(SmoothPreform, TheDropAcrossAStepIsTheSharpPreformsAndThePorosityIsContinuous) {
  PreformProperties bulk{0.5, 1e-9, 1e-9, 0.0, 0.0};
  ZoneSpec zone{"dense", Polygon{{{0.02, -0.01}, {0.05, -0.01}, {0.05, 0.014}, {0.02, 0.014}}}, {}, {0.4, 3e-10, 3e-10, 0.0, 0.0}};
  const PreformMap map(bulk, {zone});
  const double mu = 0.1;
  const std::vector<PreformRegion> regions = make_preform_regions(map, mu);
  const Kernel kernel(KernelType::quartic, 1.5e-3, 2);
  const SmoothPreform smooth(map, regions, kernel, 1e-3, {0.0, 0.0}, {0.04, 0.004});
  // Along the strip's middle, from 5 mm to 35 mm: int (mu K^-1)~ dx = int eps~ (mu K^-1)~ / eps~ dx.
  const double step = 1e-5;
  double smoothed = 0.0, largest_jump = 0.0, previous = smooth.porosity({0.005, 0.002});
  for (double x = 0.005 + 0.5 * step; x < 0.035; x += step) {
    const Vec2 p{x, 0.002};
    smoothed += smooth.resistance(p).xx / smooth.porosity(p) * step;
    largest_jump = std::max(largest_jump, std::abs(smooth.porosity(p) - previous));
    previous = smooth.porosity(p);
  }
  const double sharp = mu * (0.015 / 1e-9 + 0.015 / 3e-10);
  std::printf("[ smooth preform ] int (mu/K)~ dx over the step %.6g Pa s/m^2 (sharp %.6g, %+.2e); largest porosity change per 10 um %.2e\n",
              smoothed, sharp, smoothed / sharp - 1.0, largest_jump);
  EXPECT_NEAR(smoothed, sharp, 2e-3 * sharp);
  EXPECT_LT(largest_jump, 1e-3);  // continuous: 0.1 over about 3 mm
  // Beyond a support and a half the sharp values.
  EXPECT_NEAR(smooth.porosity({0.01, 0.002}), 0.5, 1e-12);
  EXPECT_NEAR(smooth.porosity({0.03, 0.002}), 0.4, 1e-12);
  EXPECT_NEAR(smooth.resistance({0.03, 0.002}).xx, 0.4 * mu / 3e-10, 1e-6 * 0.4 * mu / 3e-10);
  EXPECT_NEAR(smooth.resistance({0.03, 0.002}).xy, 0.0, 1e-9);
}

}  // namespace
}  // namespace lcmsph
