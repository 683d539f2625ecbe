// One physics unit at a time, on a regular 2D lattice of resin particles (dx = 1 mm, h = 1.5 dx, quartic
// and Wendland C2), evaluated at interior particles whose support (or, for nested sums, twice the
// support) lies inside the lattice. On a lattice the SPH sums have closed forms in terms of the
// gradient moment M = sum_j dx^2 (x_j - x_i)_x dW/dx_i (lattice_gradient_moment), so most checks are
// exact up to rounding:
//   continuity (eq. 11), pressure gradient (eq. 10, first term, with the 1/M correction), strain rate
//   (eq. 12) and viscous force (eq. 10, second term), Darcy drag local and smoothed (eq. 10, third term,
//   interstitial form of docs/model.md), Forchheimer and gravity (body_forces.hpp), equation of state
//   (eq. 13), the derived sound speed / time step / dimensionless groups of the 1D validation case
//   (eq. 14), and the wall particles' pressure and no-slip mirror velocity (Adami et al. 2012).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "boundary/wall_boundary.hpp"
#include "geometry/wall_normals.hpp"
#include "case/case_loader.hpp"
#include "geometry/mold.hpp"
#include "physics/body_forces.hpp"
#include "physics/continuity.hpp"
#include "physics/darcy_drag.hpp"
#include "physics/equation_of_state.hpp"
#include "physics/flow_fields.hpp"
#include "physics/model_parameters.hpp"
#include "physics/pressure_gradient.hpp"
#include "physics/viscous_stress.hpp"
#include "solvers/derived_parameters.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/particles.hpp"
#include "sph_lattice.hpp"

namespace lcmsph {
namespace {

using namespace test_lattice;
constexpr double mu = 0.1;        // Pa s
constexpr double eps = 0.5;
constexpr double K = 1e-9;        // m^2

class PhysicsTerms : public ::testing::TestWithParam<KernelType> {};

// ---------------------------------------------------------------------------------------------------
// Continuity, eq. (11): Drho_i/Dt = sum_j m_j (v_i - v_j) . grad_i W_ij.

TEST_P(PhysicsTerms, ContinuityVanishesForUniformVelocity) {
  Lattice L(GetParam());
  for (std::size_t i = 0; i < L.P.size(); ++i) { L.P.vx[i] = 0.07; L.P.vy[i] = -0.03; }
  L.prepare();
  continuity(L.P, L.lists, L.pairs, L.F);
  // Scale of one term of the sum: rho |v| / h.
  const double scale = rho0 * 0.07 / L.kernel.h();
  for (std::size_t i = 0; i < L.P.size(); ++i) EXPECT_LE(std::abs(L.F.drho[i]), 1e-12 * scale) << i;
}

TEST_P(PhysicsTerms, ContinuityOfLinearVelocityIsMinusRhoTimesDivergenceTimesMoment) {
  Lattice L(GetParam());
  const double a = 3.0;  // 1/s: v = (a x, 0), div v = a
  for (std::size_t i = 0; i < L.P.size(); ++i) L.P.vx[i] = a * L.P.x[i];
  L.prepare();
  continuity(L.P, L.lists, L.pairs, L.F);
  const double expected = -rho0 * a * L.moment;
  double worst = 0.0;
  for (std::size_t i : L.interior(L.reach)) {
    EXPECT_NEAR(L.F.drho[i], expected, 1e-6 * std::abs(expected)) << i;
    worst = std::max(worst, std::abs(L.F.drho[i] / expected - 1.0));
  }
  std::printf("[ %s ] continuity of v = (a x, 0): Drho/Dt = -rho a M, M = %.6f, worst rel. dev. %.2e\n",
              kernel_name(L.type).c_str(), L.moment, worst);
  // And against the continuum -rho a: off by the moment (why the pressure gradient is corrected).
  EXPECT_GT(std::abs(L.moment - 1.0), 1e-3);
}

// ---------------------------------------------------------------------------------------------------
// Pressure gradient, eq. (10) first term / eps with correction 1/M.

TEST_P(PhysicsTerms, SymmetricPressureGradientOfLinearPressureIsExactWithTheMomentCorrection) {
  Lattice L(GetParam());
  const double p0 = 1.0e5, G = 1.0e7;  // Pa, Pa/m (eps mu U / K at U = 0.4 m/s)
  for (std::size_t i = 0; i < L.P.size(); ++i) L.P.p[i] = p0 + G * L.P.x[i];
  L.prepare();
  add_symmetric_pressure_gradient(L.P, L.lists, L.pairs, 1.0 / L.moment, L.F);
  const double expected = -G / rho0;
  double worst = 0.0;
  for (std::size_t i : L.interior(L.reach)) {
    EXPECT_NEAR(L.F.ax[i], expected, 1e-6 * std::abs(expected)) << i;
    EXPECT_NEAR(L.F.ay[i], 0.0, 1e-6 * std::abs(expected)) << i;
    worst = std::max(worst, std::abs(L.F.ax[i] / expected - 1.0));
  }
  std::printf("[ %s ] pressure gradient of p0 + G x: a_x = -G/rho, worst rel. dev. %.2e\n",
              kernel_name(L.type).c_str(), worst);
}

TEST_P(PhysicsTerms, SymmetricPressureGradientOfUniformPressureVanishesInside) {
  Lattice L(GetParam());
  const double p0 = 7.5e5;  // Pa, the 1D strip's inlet pressure
  for (std::size_t i = 0; i < L.P.size(); ++i) L.P.p[i] = p0;
  L.prepare();
  add_symmetric_pressure_gradient(L.P, L.lists, L.pairs, 1.0 / L.moment, L.F);
  const double scale = p0 / (rho0 * L.kernel.h());
  for (std::size_t i : L.interior(L.reach)) {
    EXPECT_LE(std::abs(L.F.ax[i]), 1e-9 * scale) << i;
    EXPECT_LE(std::abs(L.F.ay[i]), 1e-9 * scale) << i;
  }
  // At the edge (no neighbours beyond: p = 0 there) the resin is pushed outwards, as at a free front.
  EXPECT_LT(L.F.ax[static_cast<std::size_t>(n_side / 2 * n_side)], -0.1 * scale);  // left edge, middle row
}

// ---------------------------------------------------------------------------------------------------
// Viscous term: strain rate eq. (12) and eq. (10) second term.

void viscous(Lattice& L) {
  strain_rate(L.P, L.lists, L.pairs, L.F);
  prepare_viscous_factors(L.P, L.F);
  add_viscous_force(L.P, L.lists, L.pairs, mu, L.F);
}

TEST_P(PhysicsTerms, UniformVelocityHasNoStrainRateAndNoViscousForce) {
  Lattice L(GetParam());
  for (std::size_t i = 0; i < L.P.size(); ++i) { L.P.vx[i] = 0.05; L.P.vy[i] = 0.02; }
  L.prepare();
  viscous(L);
  const double strain_scale = 0.05 / L.kernel.h();
  const double force_scale = mu * strain_scale / (rho0 * L.kernel.h());
  for (std::size_t i = 0; i < L.P.size(); ++i) {
    EXPECT_LE(std::abs(L.F.phi_xx[i]), 1e-12 * strain_scale) << i;
    EXPECT_LE(std::abs(L.F.phi_xy[i]), 1e-12 * strain_scale) << i;
    EXPECT_LE(std::abs(L.F.phi_yy[i]), 1e-12 * strain_scale) << i;
    EXPECT_LE(std::abs(L.F.ax[i]), 1e-12 * force_scale) << i;
    EXPECT_LE(std::abs(L.F.ay[i]), 1e-12 * force_scale) << i;
  }
}

TEST_P(PhysicsTerms, SimpleShearHasStrainRateBTimesMoment) {
  Lattice L(GetParam());
  const double b = 20.0;  // 1/s: v = (b y, 0)
  for (std::size_t i = 0; i < L.P.size(); ++i) L.P.vx[i] = b * L.P.y[i];
  L.prepare();
  strain_rate(L.P, L.lists, L.pairs, L.F);
  const double expected = b * L.moment;
  for (std::size_t i : L.interior(L.reach)) {
    EXPECT_NEAR(L.F.phi_xy[i], expected, 1e-6 * expected) << i;
    EXPECT_NEAR(L.F.phi_xx[i], 0.0, 1e-9 * expected) << i;
    EXPECT_NEAR(L.F.phi_yy[i], 0.0, 1e-9 * expected) << i;
  }
  // The simple shear is a linear field: its viscous force vanishes where the strain rate is uniform
  // (two supports from the edges).
  prepare_viscous_factors(L.P, L.F);
  add_viscous_force(L.P, L.lists, L.pairs, mu, L.F);
  const double force_scale = mu * expected / (rho0 * L.kernel.h());
  for (std::size_t i : L.interior(2 * L.reach)) {
    EXPECT_LE(std::abs(L.F.ax[i]), 1e-9 * force_scale) << i;
    EXPECT_LE(std::abs(L.F.ay[i]), 1e-9 * force_scale) << i;
  }
}

TEST_P(PhysicsTerms, ParabolicProfileGivesViscousAccelerationNearMuTimesLaplacian) {
  Lattice L(GetParam());
  const double c = 1.0e4;  // 1/(m s): v = (c y^2, 0), laplacian 2c
  for (std::size_t i = 0; i < L.P.size(); ++i) L.P.vx[i] = c * L.P.y[i] * L.P.y[i];
  L.prepare();
  viscous(L);
  const double continuum = mu * 2.0 * c / rho0;
  // On the lattice the nested sums are exact up to the moment, once per sum: phi_xy = 2 c M y and
  // a_x = mu 2 c M^2 / rho (the viscous term carries no moment correction, unlike the pressure term).
  const double lattice = continuum * L.moment * L.moment;
  double worst_lattice = 0.0, worst_continuum = 0.0;
  for (std::size_t i : L.interior(L.reach))
    EXPECT_NEAR(L.F.phi_xy[i], 2.0 * c * L.moment * L.P.y[i], 1e-6 * 2.0 * c * L.moment * n_side * dx) << i;
  for (std::size_t i : L.interior(2 * L.reach)) {
    EXPECT_NEAR(L.F.ax[i], lattice, 1e-6 * lattice) << i;
    EXPECT_NEAR(L.F.ay[i], 0.0, 1e-6 * lattice) << i;
    worst_lattice = std::max(worst_lattice, std::abs(L.F.ax[i] / lattice - 1.0));
    worst_continuum = std::max(worst_continuum, std::abs(L.F.ax[i] / continuum - 1.0));
  }
  std::printf("[ %s ] viscous acceleration of v = (c y^2, 0): %.6g m/s^2 vs mu 2c/rho = %.6g m/s^2 "
              "(%+.2f %%; M^2 - 1 = %+.2f %%), vs mu 2c M^2/rho worst %.1e\n",
              kernel_name(L.type).c_str(), L.F.ax[L.interior(2 * L.reach)[0]], continuum,
              100 * (L.F.ax[L.interior(2 * L.reach)[0]] / continuum - 1), 100 * (L.moment * L.moment - 1),
              worst_lattice);
  // Against the continuum: measured +4.33 % (quartic, M = 1.0214) and -0.52 % (Wendland C2,
  // M = 0.9974) at h = 1.5 dx, entirely the uncorrected M^2 (the lattice identity above holds to 1e-13).
  // Bound with modest margin: 5 % for the quartic, 1 % for Wendland C2.
  const double bound = GetParam() == KernelType::quartic ? 0.05 : 0.01;
  EXPECT_LT(worst_continuum, bound);
}

// ---------------------------------------------------------------------------------------------------
// Darcy drag, eq. (10) third term in the interstitial form -(eps mu/(K rho)) v.

ModelParameters model_with(DarcyForm form) {
  ModelParameters m;
  m.rest_density = rho0;
  m.viscosity = mu;
  m.porosity = eps;
  m.permeability = K;
  m.spacing = dx;
  m.smoothing_length = ratio * dx;
  m.sound_speed = 231.5;
  m.gradient_correction = 1.0;
  m.darcy = form;
  return m;
}

TEST_P(PhysicsTerms, LocalDarcyDragIsMinusEpsMuOverKRhoTimesV) {
  Lattice L(GetParam());
  for (std::size_t i = 0; i < L.P.size(); ++i) {
    L.P.vx[i] = 0.1 * std::sin(100.0 * L.P.x[i]);
    L.P.vy[i] = -0.05 + 2.0 * L.P.y[i];
    L.P.rho[i] = rho0 * (1.0 + 0.01 * std::cos(300.0 * L.P.y[i]));
  }
  L.prepare();
  const ModelParameters m = model_with(DarcyForm::local);
  EXPECT_DOUBLE_EQ(m.darcy_coefficient(), eps * mu / K);
  add_darcy_drag(L.P, L.lists, L.pairs, m, L.kernel.value(0.0), L.F);
  for (std::size_t i = 0; i < L.P.size(); ++i) {
    const double rate = eps * mu / (K * L.P.rho[i]);
    EXPECT_NEAR(L.F.ax[i], -rate * L.P.vx[i], 1e-12 * rate * 0.1) << i;
    EXPECT_NEAR(L.F.ay[i], -rate * L.P.vy[i], 1e-12 * rate * 0.1) << i;
  }
}

TEST_P(PhysicsTerms, SmoothedDarcyDragEqualsLocalForUniformVelocityEvenAtTheFrontAndNextToWalls) {
  Lattice L(GetParam());
  const double vx = 0.1, vy = -0.04;
  for (std::size_t i = 0; i < L.P.size(); ++i) { L.P.vx[i] = vx; L.P.vy[i] = vy; }
  // Three rows of wall particles (at rest) below the lattice: the bottom edge is a wall, the other
  // three edges are free fronts.
  for (long l = 1; l <= L.reach; ++l)
    for (long i = -L.reach; i < n_side + L.reach; ++i)
      L.P.push_back(i * dx, -l * dx, 0.0, 0.0, rho0, rho0 * dx * dx, ParticleKind::wall, -1);
  L.prepare();
  const ModelParameters m = model_with(DarcyForm::smoothed);
  add_darcy_drag(L.P, L.lists, L.pairs, m, L.kernel.value(0.0), L.F);
  const double rate = eps * mu / (K * rho0);
  const std::size_t resin = static_cast<std::size_t>(n_side * n_side);
  for (std::size_t i = 0; i < resin; ++i) {
    EXPECT_NEAR(L.F.ax[i], -rate * vx, 1e-12 * rate * vx) << i;
    EXPECT_NEAR(L.F.ay[i], -rate * vy, 1e-12 * rate * vx) << i;
  }
  for (std::size_t i = resin; i < L.P.size(); ++i) EXPECT_EQ(L.F.ax[i], 0.0) << "wall " << i;

  // The paper's unnormalised sum_j V_j v_j W_ij (with the self term) falls at the front: the top-left
  // corner particle (front on two sides) and the middle of the top edge.
  auto paper_smoothed_vx = [&](std::size_t i) {
    double s = L.P.m[i] / L.P.rho[i] * L.kernel.value(0.0) * L.P.vx[i];
    for (std::uint32_t k = L.lists.offsets[i]; k < L.lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = L.lists.indices[k];
      if (L.P.kind[j] == ParticleKind::resin) s += L.P.m[j] / L.P.rho[j] * L.pairs.w[k] * L.P.vx[j];
    }
    return s;
  };
  const std::size_t corner = static_cast<std::size_t>((n_side - 1) * n_side);
  const std::size_t top_edge = static_cast<std::size_t>((n_side - 1) * n_side + n_side / 2);
  const std::size_t centre = static_cast<std::size_t>(n_side / 2 * n_side + n_side / 2);
  const double at_corner = paper_smoothed_vx(corner) / vx, at_edge = paper_smoothed_vx(top_edge) / vx,
               at_centre = paper_smoothed_vx(centre) / vx;
  std::printf("[ %s ] unnormalised smoothed velocity / v: centre %.4f, front edge %.4f, front corner %.4f "
              "(Shepard-normalised: 1 everywhere)\n",
              kernel_name(L.type).c_str(), at_centre, at_edge, at_corner);
  EXPECT_NEAR(at_centre, 1.0, 0.05);
  EXPECT_LT(at_edge, 0.8);
  EXPECT_LT(at_corner, 0.6);
  EXPECT_NEAR(L.F.ax[corner], -rate * vx, 1e-12 * rate * vx);
  EXPECT_NEAR(L.F.ax[top_edge], -rate * vx, 1e-12 * rate * vx);
}

TEST_P(PhysicsTerms, SmoothedDarcyDragReproducesALinearVelocityInside) {
  Lattice L(GetParam());
  for (std::size_t i = 0; i < L.P.size(); ++i) L.P.vx[i] = 0.1 + 5.0 * L.P.x[i] - 2.0 * L.P.y[i];
  L.prepare();
  add_darcy_drag(L.P, L.lists, L.pairs, model_with(DarcyForm::smoothed), L.kernel.value(0.0), L.F);
  const double rate = eps * mu / (K * rho0);
  for (std::size_t i : L.interior(L.reach))
    EXPECT_NEAR(L.F.ax[i], -rate * L.P.vx[i], 1e-12 * rate) << i;  // symmetric support: exact
}

// ---------------------------------------------------------------------------------------------------
// Forchheimer and gravity.

TEST(BodyForces, ForchheimerIsOffForZeroCoefficient) {
  Particles P;
  P.push_back(0.0, 0.0, 0.3, -0.4, rho0, rho0 * dx * dx, ParticleKind::resin, 0);
  FlowFields F;
  F.resize(1);
  F.ax[0] = 1.25;
  F.ay[0] = -2.5;
  ModelParameters m = model_with(DarcyForm::local);
  m.forchheimer = 0.0;
  add_forchheimer_drag(P, m, F);
  EXPECT_EQ(F.ax[0], 1.25);
  EXPECT_EQ(F.ay[0], -2.5);
}

TEST(BodyForces, ForchheimerIsMinusEpsCubedFOverSqrtKTimesSpeedTimesV) {
  Particles P;
  P.push_back(0.0, 0.0, 0.3, -0.4, rho0, rho0 * dx * dx, ParticleKind::resin, 0);  // |v| = 0.5
  P.push_back(dx, 0.0, 0.3, -0.4, rho0, rho0 * dx * dx, ParticleKind::wall, -1);
  P.push_back(2 * dx, 0.0, 0.3, -0.4, rho0, rho0 * dx * dx, ParticleKind::inlet, 0);
  FlowFields F;
  F.resize(3);
  ModelParameters m = model_with(DarcyForm::local);
  m.forchheimer = 0.5;
  add_forchheimer_drag(P, m, F);
  const double coefficient = eps * eps * eps * 0.5 / std::sqrt(K);  // 1/m
  EXPECT_NEAR(F.ax[0], -coefficient * 0.5 * 0.3, 1e-12 * coefficient * 0.25);
  EXPECT_NEAR(F.ay[0], coefficient * 0.5 * 0.4, 1e-12 * coefficient * 0.25);
  for (std::size_t i : {1u, 2u}) { EXPECT_EQ(F.ax[i], 0.0); EXPECT_EQ(F.ay[i], 0.0); }
  // Quadratic in the speed: doubling v quadruples the force.
  P.vx[0] = 0.6; P.vy[0] = -0.8;
  F.resize(3);
  add_forchheimer_drag(P, m, F);
  EXPECT_NEAR(F.ax[0], -coefficient * 1.0 * 0.6, 1e-12 * coefficient);
}

TEST(BodyForces, GravityAddsGToResinOnly) {
  Particles P;
  P.push_back(0.0, 0.0, 0.0, 0.0, rho0, rho0 * dx * dx, ParticleKind::resin, 0);
  P.push_back(dx, 0.0, 0.0, 0.0, rho0, rho0 * dx * dx, ParticleKind::wall, -1);
  P.push_back(2 * dx, 0.0, 0.0, 0.0, rho0, rho0 * dx * dx, ParticleKind::inlet, 0);
  FlowFields F;
  F.resize(3);
  F.ax[0] = 1.0;
  add_gravity(P, Vec2{0.5, -9.81}, F);
  EXPECT_DOUBLE_EQ(F.ax[0], 1.5);
  EXPECT_DOUBLE_EQ(F.ay[0], -9.81);
  for (std::size_t i : {1u, 2u}) { EXPECT_EQ(F.ax[i], 0.0); EXPECT_EQ(F.ay[i], 0.0); }
}

// ---------------------------------------------------------------------------------------------------
// Equation of state, eq. (13).

TEST(EquationOfState, LinearInDensityAndInvertible) {
  const double c = 231.5;
  EXPECT_EQ(pressure_from_density(rho0, rho0, c), 0.0);
  EXPECT_NEAR(pressure_from_density(1.01 * rho0, rho0, c), c * c * 0.01 * rho0, 1e-9 * c * c * 0.01 * rho0);
  EXPECT_NEAR(pressure_from_density(0.99 * rho0, rho0, c), -c * c * 0.01 * rho0, 1e-9 * c * c * 0.01 * rho0);
  for (double p : {-1e7, -424.0, 0.0, 3.75e5, 7.5e5}) {
    const double rho = density_from_pressure(p, rho0, c);
    EXPECT_NEAR(rho, rho0 + p / (c * c), 1e-12 * rho0) << p;
    EXPECT_NEAR(pressure_from_density(rho, rho0, c), p, 1e-9 * std::max(1.0, std::abs(p))) << p;
  }
}

// ---------------------------------------------------------------------------------------------------
// Derived parameters of the 1D validation case (eq. 14 and the time step).

std::string strip_case_path() {
  const std::filesystem::path root = std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
  return (root / "examples" / "validation" / "strip_1d_u01.toml").string();
}

TEST(DerivedParameters, SoundSpeedTimeStepAndGroupsOfTheStrip) {
  const Case c = load_case(strip_case_path());
  const Mold mold(c.mold, c.gates, c.vents);
  const DerivedParameters d = derive_parameters(c, mold);
  const double U = 0.1, L = 0.15, zeta = 0.01, h = 1.5e-3;
  EXPECT_NEAR(d.flow_length, L, 1e-12);
  const double cs = std::sqrt(eps * mu * U * L / (K * rho0 * zeta));
  std::printf("[ strip_1d_u01 ] c_s = %.4f m/s (%s), dt = %.4e s (%s), t_fill >= %.4f s, Re = %.4e, r_c = %.4e m\n",
              d.model.sound_speed, d.sound_speed_source.c_str(), d.time_step, d.time_step_limit.c_str(),
              d.fill_time_lower_bound, d.reynolds_number, d.pore_radius);
  EXPECT_NEAR(d.model.sound_speed, cs, 1e-9 * cs);
  EXPECT_NEAR(d.model.sound_speed, 231.5, 0.05);
  EXPECT_NEAR(d.time_step, 0.25 * h / (cs + U), 1e-9 * d.time_step);
  EXPECT_EQ(d.time_step_limit, "CFL");
  EXPECT_NEAR(d.fill_time_lower_bound, 1.5, 1e-9);
  EXPECT_NEAR(d.reynolds_number, rho0 * eps * U * std::sqrt(K) / mu, 1e-12);
  EXPECT_LT(d.reynolds_number, 0.1);  // Re << 1 (docs/model.md)
  EXPECT_NEAR(d.pore_radius, std::sqrt(8.0 * K / eps), 1e-15);
  EXPECT_NEAR(d.pore_radius, 1.265e-4, 0.001e-4);
  EXPECT_NEAR(d.darcy_relaxation_time, rho0 * K / (eps * mu), 1e-15);
  EXPECT_NEAR(d.model.gradient_correction * d.gradient_moment, 1.0, 1e-15);
}

// capillary.method = "csf": the resin is in tension by |p_c|, which c_s must keep within zeta.
TEST(DerivedParameters, SoundSpeedCoversALargeCapillaryPressureWithTheCsfMethod) {
  const Case c = load_case(strip_case_path(), {"capillary.pressure=-1e7", "capillary.method=\"csf\""});
  const Mold mold(c.mold, c.gates, c.vents);
  const DerivedParameters d = derive_parameters(c, mold);
  EXPECT_EQ(d.model.capillary_pressure, -1e7);
  const double zeta = 0.01, h = 1.5e-3, U = 0.1;
  const double cs = std::sqrt(1e7 / (rho0 * zeta));  // 845 m/s
  std::printf("[ strip_1d_u01, p_c = -1e7 Pa ] c_s = %.2f m/s (%s), dt = %.4e s (%s)\n", d.model.sound_speed,
              d.sound_speed_source.c_str(), d.time_step, d.time_step_limit.c_str());
  EXPECT_GE(d.model.sound_speed * d.model.sound_speed * rho0 * zeta, 1e7 * (1 - 1e-12));
  EXPECT_NEAR(d.model.sound_speed, cs, 1e-9 * cs);
  // The tension |p_c| stays within zeta of the rest density.
  EXPECT_LE(std::abs(rho0 - density_from_pressure(-1e7, rho0, d.model.sound_speed)) / rho0, zeta * (1 + 1e-12));
  EXPECT_LE(d.time_step, 0.25 * h / (cs + U) * (1 + 1e-12));
  EXPECT_EQ(d.model.pressure_datum, 0.0);
}

// The default background method measures the solver's pressure from p_c: no capillary tension, so the
// sound speed and the time step are those without capillary pressure, and no CSF jump is left.
TEST(DerivedParameters, BackgroundMethodMeasuresPressureFromTheCapillaryPressure) {
  const Case dry = load_case(strip_case_path(), {});
  const Case wet = load_case(strip_case_path(), {"capillary.pressure=-1e7"});
  const Mold mold(dry.mold, dry.gates, dry.vents);
  const DerivedParameters d0 = derive_parameters(dry, mold), d1 = derive_parameters(wet, mold);
  EXPECT_EQ(d1.model.capillary_pressure, -1e7);
  EXPECT_EQ(d1.model.pressure_datum, -1e7);
  EXPECT_EQ(d1.model.capillary_jump(), 0.0);
  EXPECT_EQ(d1.model.sound_speed, d0.model.sound_speed);
  EXPECT_EQ(d1.time_step, d0.time_step);
}

// ---------------------------------------------------------------------------------------------------
// Wall particles (Adami et al. 2012): pressure continued from the resin with the tangential Darcy
// gradient, no-slip mirror velocity.

// A resin layer on x in [0, nx dx), y in (0, ny dx) over a wall of `reach` rows below y = 0, in a
// rectangular mold (so the wall normals come from wall_normals()).
struct WallLayer {
  Lattice L;
  std::vector<Vec2> walls;
  std::vector<Vec2> normals;
  static constexpr long nx = 30, ny = 8;

  explicit WallLayer(KernelType t, const std::function<void(Particles&, std::size_t)>& set_resin) : L(t, 0, 0) {
    for (long l = 0; l < L.reach; ++l)
      for (long i = -L.reach; i < nx + L.reach; ++i) walls.push_back({(i + 0.5) * dx, -(l + 0.5) * dx});
    const double W = nx * dx, H = ny * dx;
    MoldGeometry geometry;
    geometry.outline.points = {{0.0, 0.0}, {W, 0.0}, {W, H}, {0.0, H}};
    const Mold mold(geometry, {}, {});
    normals = wall_normals(mold, walls);
    for (const Vec2& w : walls) L.P.push_back(w.x, w.y, 0.0, 0.0, rho0, rho0 * dx * dx, ParticleKind::wall, -1);
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i) {
        L.P.push_back((i + 0.5) * dx, (j + 0.5) * dx, 0.0, 0.0, rho0, rho0 * dx * dx, ParticleKind::resin, 0);
        set_resin(L.P, L.P.size() - 1);
      }
  }

  void update(const ModelParameters& m) {
    L.prepare();
    update_wall_particles(L.P, L.lists, L.pairs, m, dx * dx, normals, L.F);
  }

  // Wall particles of the first row (just below y = 0) whose x lies in [x0, x1].
  std::vector<std::size_t> first_row(double x0, double x1) const {
    std::vector<std::size_t> out;
    for (std::size_t w = 0; w < walls.size(); ++w)
      if (walls[w].y > -dx && walls[w].x >= x0 && walls[w].x <= x1) out.push_back(w);
    return out;
  }

  // Shepard average of the resin around particle w with weights max(W, 0), as a reference.
  template <class F>
  double shepard(std::size_t w, F value) const {
    double sw = 0.0, sv = 0.0;
    for (std::uint32_t k = L.lists.offsets[w]; k < L.lists.offsets[w + 1]; ++k) {
      const std::uint32_t j = L.lists.indices[k];
      if (L.P.kind[j] != ParticleKind::resin) continue;
      const double wt = std::max(0.0, L.pairs.w[k]);
      sw += wt;
      sv += wt * value(j);
    }
    return sv / sw;
  }
};

TEST_P(PhysicsTerms, WallNormalsBelowABottomEdgePointDown) {
  const WallLayer layer(GetParam(), [](Particles&, std::size_t) {});
  for (std::size_t w : layer.first_row(0.0, WallLayer::nx * dx)) {
    EXPECT_NEAR(layer.normals[w].x, 0.0, 1e-12) << w;
    EXPECT_NEAR(layer.normals[w].y, -1.0, 1e-12) << w;
  }
  // Beyond the corner (x < 0, y < 0): along the diagonal from the corner.
  for (std::size_t w = 0; w < layer.walls.size(); ++w) {
    if (layer.walls[w].x > 0.0) continue;
    const Vec2 d = layer.walls[w];
    EXPECT_NEAR(layer.normals[w].x, d.x / norm(d), 1e-12);
    EXPECT_NEAR(layer.normals[w].y, d.y / norm(d), 1e-12);
  }
}

TEST_P(PhysicsTerms, WallPressureContinuesTheResinPressureAlongTheWall) {
  // Steady Darcy flow along the wall: p = p0 + G x with v = -G K/(eps mu) (grad p = -D v). A small
  // velocity into the wall (v_y < 0) must not enter: no resin flows through the wall.
  const ModelParameters m = model_with(DarcyForm::local);
  const double D = m.darcy_coefficient();
  const double p0 = 4.0e5, G = -2.5e6;  // Pa, Pa/m: flow towards +x at 0.05 m/s
  const double vx = -G / D, vy_into_wall = -0.01;
  WallLayer layer(GetParam(), [&](Particles& P, std::size_t i) {
    P.p[i] = p0 + G * P.x[i];
    P.vx[i] = vx;
    P.vy[i] = vy_into_wall;
  });
  layer.update(m);
  const double span = std::abs(G) * WallLayer::nx * dx;  // pressure range along the layer
  double worst = 0.0, worst_shepard = 0.0;
  // Every wall particle under the resin, including those at the ends of the layer, where the resin
  // lies on one side only (a front).
  for (std::size_t w : layer.first_row(0.0, WallLayer::nx * dx)) {
    const double expected = p0 + G * layer.L.P.x[w];
    worst = std::max(worst, std::abs(layer.L.P.p[w] - expected) / span);
    worst_shepard = std::max(worst_shepard,
                             std::abs(layer.shepard(w, [&](std::size_t j) { return layer.L.P.p[j]; }) - expected) / span);
    EXPECT_NEAR(layer.L.P.p[w], expected, 1e-6 * span) << "wall at x = " << layer.L.P.x[w];
    EXPECT_NEAR(layer.L.P.rho[w], density_from_pressure(layer.L.P.p[w], rho0, m.sound_speed), 1e-12 * rho0);
  }
  std::printf("[ %s ] wall pressure vs p0 + G x: worst %.2e of the range (plain Shepard average: %.2e)\n",
              kernel_name(GetParam()).c_str(), worst, worst_shepard);
  // The continuation matters at the ends: a plain average is off there by a sizeable fraction of G h.
  EXPECT_GT(worst_shepard * span, 0.2 * std::abs(G) * dx);
}

TEST_P(PhysicsTerms, WallMirrorVelocityIsMinusTheShepardAverageOfTheResin) {
  const ModelParameters m = model_with(DarcyForm::local);
  WallLayer layer(GetParam(), [](Particles& P, std::size_t i) {
    P.vx[i] = 0.05 + 20.0 * P.y[i] + 3.0 * P.x[i];
    P.vy[i] = -0.01 * std::cos(500.0 * P.x[i]);
  });
  layer.update(m);
  std::size_t checked = 0;
  for (std::size_t w = 0; w < layer.walls.size(); ++w) {
    if (layer.L.lists.count(w) == 0) continue;
    double sw = 0.0;
    for (std::uint32_t k = layer.L.lists.offsets[w]; k < layer.L.lists.offsets[w + 1]; ++k)
      if (layer.L.P.kind[layer.L.lists.indices[k]] == ParticleKind::resin) sw += std::max(0.0, layer.L.pairs.w[k]);
    if (sw == 0.0) continue;
    const double ex = -layer.shepard(w, [&](std::size_t j) { return layer.L.P.vx[j]; });
    const double ey = -layer.shepard(w, [&](std::size_t j) { return layer.L.P.vy[j]; });
    EXPECT_NEAR(layer.L.F.visc_vx[w], ex, 1e-12 * 0.2) << w;
    EXPECT_NEAR(layer.L.F.visc_vy[w], ey, 1e-12 * 0.2) << w;
    ++checked;
  }
  EXPECT_GT(checked, static_cast<std::size_t>(WallLayer::nx));
  // Uniform resin velocity: the mirror of every wall particle under the resin is exactly -v, so the
  // velocity interpolated halfway between resin and wall, on the wall line, vanishes (no slip).
  WallLayer uniform(GetParam(), [](Particles& P, std::size_t i) { P.vx[i] = 0.05; P.vy[i] = 0.0; });
  uniform.update(m);
  for (std::size_t w : uniform.first_row(0.0, WallLayer::nx * dx)) EXPECT_NEAR(uniform.L.F.visc_vx[w], -0.05, 1e-14);
}

INSTANTIATE_TEST_SUITE_P(Kernels, PhysicsTerms, ::testing::Values(KernelType::quartic, KernelType::wendland_c2),
                         [](const ::testing::TestParamInfo<KernelType>& info) { return kernel_name(info.param); });

}  // namespace
}  // namespace lcmsph
