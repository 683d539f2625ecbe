// The periodic density re-initialisation (physics/density_filter), on the lattice of test_physics_terms:
//   the first order (MLS) keeps a linear density exactly, at the lattice's edges and corners too, where
//   the zeroth order (Shepard) pulls it towards the interior's; both keep it in the interior;
//   one filtering removes a checkerboard (the noise of a spacing's wavelength that the symmetric
//   pressure gradient does not see) to under a tenth;
//   with a force at the front (CSF), the particles within a support of a cut support are left alone;
//   only the resin is changed, and it acts on the intrinsic density rho* / s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "physics/density_filter.hpp"
#include "sph_lattice.hpp"

namespace lcmsph {
namespace {

using namespace test_lattice;

class DensityFilterTerms : public ::testing::TestWithParam<KernelType> {};

void filter(Lattice& L, DensityFilter kind) {
  L.prepare();
  filter_density(L.P, L.lists, L.pairs, L.kernel.value(0.0), kind, L.F);
}

double linear(double x, double y) { return rho0 + 50.0 * x - 20.0 * y; }  // kg/m^3, x and y in m

TEST_P(DensityFilterTerms, ALinearDensityIsKeptAndACutSupportIsLeftAlone) {
  const double variation = 50.0 * n_side * dx;  // kg/m^3 across the lattice
  Lattice mls(GetParam()), shepard(GetParam());
  for (Lattice* L : {&mls, &shepard})
    for (std::size_t i = 0; i < L->P.size(); ++i) L->P.rho[i] = linear(L->P.x[i], L->P.y[i]);
  filter(mls, DensityFilter::mls);
  filter(shepard, DensityFilter::shepard);
  // The corner (i = 0, its support a quarter of a disc: a front) keeps its own density bit for bit,
  // where Shepard's average would have moved it by some |grad rho| 0.7 dx = 0.04 kg/m^3.
  EXPECT_EQ(shepard.P.rho[0], linear(0.0, 0.0));
  // In the interior the symmetric support cancels Shepard's first order; its volume weights m / rho_j
  // leave a second-order bias of about (|grad rho| h)^2 / rho0. The first order keeps the field exactly.
  const double second_order = std::pow(std::hypot(50.0, 20.0) * shepard.kernel.h(), 2) / rho0;
  for (std::size_t i : mls.interior(mls.reach)) {
    const double exact = linear(mls.P.x[i], mls.P.y[i]);
    EXPECT_NEAR(mls.P.rho[i], exact, 1e-9 * variation) << i;
    EXPECT_NEAR(shepard.P.rho[i], exact, second_order) << i;
  }
  // Nearer the edges, where the support is full but not symmetric, the first order stays exact.
  std::size_t filtered_off_centre = 0;
  for (std::size_t i = 0; i < mls.P.size(); ++i) {
    EXPECT_NEAR(mls.P.rho[i], linear(mls.P.x[i], mls.P.y[i]), 1e-9 * variation) << i;
    const long ix = std::lround(mls.P.x[i] / dx), iy = std::lround(mls.P.y[i] / dx);
    const bool near_edge = std::min({ix, iy, n_side - 1 - ix, n_side - 1 - iy}) < mls.reach;
    filtered_off_centre += near_edge && std::abs(shepard.P.rho[i] - linear(shepard.P.x[i], shepard.P.y[i])) > 0.0;
  }
  EXPECT_GT(filtered_off_centre, 0u);
}

TEST_P(DensityFilterTerms, OneFilteringRemovesACheckerboard) {
  for (DensityFilter kind : {DensityFilter::shepard, DensityFilter::mls}) {
    Lattice L(GetParam());
    const double amplitude = 0.01;  // kg/m^3: 0.5 kPa at c_s = 230 m/s
    set_checkerboard(L, amplitude);
    filter(L, kind);
    for (std::size_t i : L.interior(L.reach)) EXPECT_LT(std::abs(L.P.rho[i] - rho0), 0.1 * amplitude) << i;
  }
}

TEST_P(DensityFilterTerms, WithAForceAtTheFrontTheBandWithinASupportOfACutSupportIsSpared) {
  // The CSF force acts on the particles whose support the front cuts; their density profile balances
  // it. A filtered particle whose fit reached into that band broke the balance every 30 steps (case 3
  // with the literal CSF force at -0.1 MPa diverged at 0.12 s).
  const double amplitude = 0.01;
  Lattice spared(GetParam()), plain(GetParam());
  for (Lattice* L : {&spared, &plain}) {
    set_checkerboard(*L, amplitude);
    L->prepare();
  }
  const std::vector<double> before = spared.P.rho;
  filter_density(spared.P, spared.lists, spared.pairs, spared.kernel.value(0.0), DensityFilter::mls, spared.F, true);
  filter_density(plain.P, plain.lists, plain.pairs, plain.kernel.value(0.0), DensityFilter::mls, plain.F, false);
  const std::vector<std::size_t> deep = spared.interior(2 * spared.reach + 1);
  for (std::size_t i : deep) EXPECT_LT(std::abs(spared.P.rho[i] - rho0), 0.1 * amplitude) << i;
  std::size_t kept_in_the_band = 0;  // full supports (the plain filter changes them) next to a cut one
  for (std::size_t i = 0; i < spared.P.size(); ++i)
    kept_in_the_band += plain.P.rho[i] != before[i] && spared.P.rho[i] == before[i];
  EXPECT_GT(kept_in_the_band, 0u);
  for (std::size_t i = 0; i < spared.P.size(); ++i)  // what it changes, it changes as the plain filter does
    if (spared.P.rho[i] != before[i]) {
      EXPECT_EQ(spared.P.rho[i], plain.P.rho[i]) << i;
    }
}

TEST_P(DensityFilterTerms, OnlyTheResinChangesAndTheIntrinsicDensityIsWhatIsFiltered) {
  Lattice L(GetParam());
  const std::vector<double> s = set_smoothed_porosity_step(L);
  const std::size_t wall = 0, inlet = 1;  // a corner particle as a wall, its neighbour as a gate buffer
  L.P.kind[wall] = ParticleKind::wall;
  L.P.kind[inlet] = ParticleKind::inlet;
  L.P.rho[wall] = rho0 + 1.0;
  const std::vector<double> before = L.P.rho;
  L.F.resize(L.P.size());
  L.F.porosity_scale = s;
  L.prepare();
  L.F.porosity_scale = s;  // prepare() resized the fields
  filter_density(L.P, L.lists, L.pairs, L.kernel.value(0.0), DensityFilter::mls, L.F);
  EXPECT_EQ(L.P.rho[wall], before[wall]);
  EXPECT_EQ(L.P.rho[inlet], before[inlet]);
  for (std::size_t i : L.interior(L.reach)) EXPECT_NEAR(L.P.rho[i], before[i], 1e-9 * rho0) << i;
  // Read without the porosity scale, the same rho* is smoothed across the step.
  L.F.porosity_scale.clear();
  L.P.rho = before;
  filter_density(L.P, L.lists, L.pairs, L.kernel.value(0.0), DensityFilter::shepard, L.F);
  double moved = 0.0;
  for (std::size_t i : L.interior(L.reach)) moved = std::max(moved, std::abs(L.P.rho[i] - before[i]));
  EXPECT_GT(moved, 1e-3 * rho0);
}

INSTANTIATE_TEST_SUITE_P(Kernels, DensityFilterTerms, ::testing::Values(KernelType::quartic, KernelType::wendland_c2),
                         [](const auto& info) { return kernel_name(info.param); });

}  // namespace
}  // namespace lcmsph
