// The colour-function normal of eq. (19) (src/physics/capillary_csf.hpp) on a straight flow front held
// by the air lattice (src/sph/air_lattice.hpp), and the capillary pressure of eqs. (3)-(4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "sph/air_lattice.hpp"
#include "physics/capillary_csf.hpp"
#include "solvers/derived_parameters.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"

namespace lcmsph {
namespace {

constexpr double dx = 1e-3;
constexpr long nx = 40, ny = 20;
constexpr long front = 20;  // resin on nodes i < front: the front is the line x = 20 dx
constexpr double rho = 1000.0;

struct FrontCase {
  KernelType kernel;
  double ratio;  // h / dx
};

std::string case_name(const FrontCase& c) {
  const std::string k = c.kernel == KernelType::quartic ? "quartic" : "wendland_c2";
  return k + "_h" + std::to_string(static_cast<int>(std::lround(10 * c.ratio))) + "dx";
}

void PrintTo(const FrontCase& c, std::ostream* os) { *os << case_name(c); }

// Left half of a 40 x 20 cavity lattice filled with resin particles on the nodes.
struct StraightFront {
  Particles resin;
  AirLattice air;

  StraightFront() {
    air = AirLattice({0.0, 0.0}, dx, nx, ny, std::vector<LatticeNode>(nx * ny, LatticeNode::cavity));
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < front; ++i)
        resin.push_back((i + 0.5) * dx, (j + 0.5) * dx, 0.0, 0.0, rho, rho * dx * dx, ParticleKind::resin, 0);
    air.update(resin);
  }
};

// Rows whose support lies wholly inside the lattice in y (the lattice is only 20 nodes high).
bool interior_row(long j, const Kernel& k) {
  const long reach = static_cast<long>(std::ceil(k.support() / dx));
  return j >= reach && j < ny - reach;
}

// The normal at an air node a, from the resin side: n_a = sum_j V_j (c_j - c_a) grad_a W_aj with c_a = 0.
Vec2 air_side_normal(Vec2 a, const Particles& resin, const Kernel& kernel) {
  Vec2 n{0.0, 0.0};
  for (std::size_t j = 0; j < resin.size(); ++j) {
    const Vec2 d = a - Vec2{resin.x[j], resin.y[j]};
    const double r = norm(d);
    if (r >= kernel.support() || r == 0.0) continue;
    const double volume = resin.m[j] / resin.rho[j];
    n = n + volume * (kernel.derivative(r) / r) * d;
  }
  return n;
}

class CapillaryFront : public ::testing::TestWithParam<FrontCase> {};

TEST_P(CapillaryFront, AirLatticeHoldsTheComplementOfTheResin) {
  const StraightFront f;
  for (long j = 0; j < ny; ++j) {
    for (long i = 0; i < nx; ++i) {
      const double expected = i < front ? 0.0 : dx * dx;
      EXPECT_NEAR(f.air.air_volume(i, j), expected, 1e-12 * dx * dx) << i << " " << j;
    }
  }
}

TEST_P(CapillaryFront, NormalPointsIntoTheResinAndVanishesInside) {
  const StraightFront f;
  const Kernel kernel(GetParam().kernel, GetParam().ratio * dx, 2);
  const long reach = static_cast<long>(std::ceil(kernel.support() / dx));
  for (long j = 0; j < ny; ++j) {
    if (!interior_row(j, kernel)) continue;
    double n_front = 0.0;
    for (long i = 0; i < front; ++i) {
      const Vec2 x{(i + 0.5) * dx, (j + 0.5) * dx};
      const Vec2 n = colour_gradient(x, f.air, kernel);
      // Within the support of the first air column (x distance (front - i) dx) or not; a column at
      // exactly 2h (quartic at 1.5 dx) sees W' = 0 there and counts as deep inside.
      const bool near_front = (front - i) * dx < kernel.support() - 0.01 * dx;
      if (i == front - 1) n_front = std::abs(n.x);
      if (near_front) {
        EXPECT_LT(n.x, 0.0) << "row " << j << " column " << i;                      // into the resin, -x
        EXPECT_LT(std::abs(n.y), 1e-9 * std::abs(n.x)) << "row " << j << " column " << i;  // y symmetric
      } else {
        EXPECT_LT(norm(n), 1e-9 / kernel.h()) << "row " << j << " column " << i;  // deep inside: no air
      }
    }
    // The delta is of the width of the kernel: of order 1/h in the first resin column.
    EXPECT_GT(n_front * kernel.h(), 0.05);
    EXPECT_GE(front - reach, 1);  // the test lattice does hold a deep interior
  }
}

TEST_P(CapillaryFront, DeltaIntegratesToHalfOnTheResinSideAndOneAcrossTheFront) {
  const StraightFront f;
  const FrontCase fc = GetParam();
  const Kernel kernel(fc.kernel, fc.ratio * dx, 2);
  const double moment = lattice_gradient_moment(fc.kernel, fc.ratio);
  double worst_resin = 0.0, worst_total = 0.0;  // largest deviations from 0.5 and 1 over the rows
  int rows = 0;
  for (long j = 0; j < ny; ++j) {
    if (!interior_row(j, kernel)) continue;
    ++rows;
    double resin_side = 0.0, air_side = 0.0;
    for (long i = 0; i < front; ++i) resin_side += dx * norm(colour_gradient({(i + 0.5) * dx, (j + 0.5) * dx}, f.air, kernel));
    for (long i = front; i < nx; ++i) {
      const Vec2 n = air_side_normal(f.air.node(i, j), f.resin, kernel);
      if (norm(n) > 0.0) { EXPECT_LT(n.x, 0.0) << "air node " << i << " " << j; }  // toward the resin
      air_side += dx * norm(n);
    }
    const double total = resin_side + air_side;
    if (j == ny / 2)
      std::printf("[ %s ] integral of dx |n|: resin side %.5f, air side %.5f, total %.5f "
                  "(lattice gradient moment %.5f)\n",
                  case_name(fc).c_str(), resin_side, air_side, total, moment);
    // The discrete identity behind the numbers: on a lattice the jump integrates to the gradient
    // moment, split evenly between the two sides (the front lies midway between particle columns).
    EXPECT_NEAR(resin_side, air_side, 1e-9) << "row " << j;
    EXPECT_NEAR(total, moment, 1e-6) << "row " << j;
    // The solver applies the lattice correction 1 / moment to the normal (compute_colour_gradients).
    const double corrected_resin = resin_side / moment, corrected_total = total / moment;
    if (std::abs(corrected_resin - 0.5) > std::abs(worst_resin)) worst_resin = corrected_resin - 0.5;
    if (std::abs(corrected_total - 1.0) > std::abs(worst_total)) worst_total = corrected_total - 1.0;
  }
  ASSERT_GE(rows, 10);
  // The physics: half the unit jump of the colour on the resin side (2 %), all of it across the front (3 %).
  EXPECT_LT(std::abs(worst_resin), 0.02 * 0.5)
      << case_name(fc) << ": resin-side integral 0.5 " << (worst_resin < 0 ? "- " : "+ ") << std::abs(worst_resin)
      << " after the lattice correction 1/" << moment;
  EXPECT_LT(std::abs(worst_total), 0.03) << case_name(fc) << ": integral across the front 1 + " << worst_total;
}

INSTANTIATE_TEST_SUITE_P(Capillary, CapillaryFront,
                         ::testing::Values(FrontCase{KernelType::quartic, 1.5}, FrontCase{KernelType::quartic, 1.3},
                                           FrontCase{KernelType::wendland_c2, 1.5},
                                           FrontCase{KernelType::wendland_c2, 1.3}),
                         [](const ::testing::TestParamInfo<FrontCase>& info) { return case_name(info.param); });

// Eqs. (3)-(4) with Table 1: r_c = sqrt(8 K / eps) = 1.265e-4 m, p_c = -2 gamma cos(theta) / r_c = -424 Pa.
TEST(Capillary, PressureFromPoresMatchesTable1) {
  const double pc = capillary_pressure_from_pores(0.035, 40.0, 1e-9, 0.5);
  std::printf("[ capillary ] p_c = %.2f Pa\n", pc);
  EXPECT_NEAR(pc, -424.0, 1.0);
  // Non-wetting resin: the sign flips; theta = 90 degrees: no jump.
  EXPECT_NEAR(capillary_pressure_from_pores(0.035, 140.0, 1e-9, 0.5), 424.0, 1.0);
  EXPECT_NEAR(capillary_pressure_from_pores(0.035, 90.0, 1e-9, 0.5), 0.0, 1e-9);
  // Scaling: |p_c| ~ gamma sqrt(eps / K).
  EXPECT_NEAR(capillary_pressure_from_pores(0.035, 40.0, 4e-9, 0.5) / pc, 0.5, 1e-12);
}

}  // namespace
}  // namespace lcmsph
