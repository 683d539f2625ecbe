// Units of the Darcy-projection solver on hand-made particle sets: the Laplacian's volumes and
// normalisation (physics/darcy_pressure_system) and the classification of empty nodes into air and
// gaps (boundary/darcy_ghosts).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <tuple>

#include "sph/air_lattice.hpp"
#include "boundary/darcy_ghosts.hpp"
#include "case/case_loader.hpp"
#include "geometry/mold.hpp"
#include "geometry/seeding.hpp"
#include "physics/darcy_pressure_system.hpp"
#include "physics/directional_mobility.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"

namespace {

using namespace lcmsph;

constexpr double kDx = 1e-3;
constexpr double kRho = 1000.0;

// A square block of resin on the lattice (n x n particles, spacing dx, y scaled by `squeeze`).
Particles block(int n, double squeeze) {
  Particles P;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      P.push_back((i + 0.5) * kDx, squeeze * (j + 0.5) * kDx, 0.0, 0.0, kRho, kRho * kDx * kDx, ParticleKind::resin, 0);
  return P;
}

struct Pairs {
  NeighbourLists lists;
  PairKernels kernels;
};

Pairs pairs(const Particles& P, const Kernel& kernel) {
  NeighbourSearchOptions options;
  options.radius = kernel.support();
  Pairs p;
  p.lists = find_neighbours(P.x, P.y, options);
  compute_pair_kernels(P, p.lists, kernel, p.kernels);
  return p;
}

// Two supports inside the block: the particles whose neighbours all have complete supports (the block
// has no ghosts round it, so its edge particles' kernel-sum volumes are larger).
bool interior(const Particles& P, std::size_t i, int n, double squeeze, const Kernel& kernel) {
  const double m = 2.0 * kernel.support();
  const double lo = m, hi_x = n * kDx - m, hi_y = squeeze * n * kDx - m;
  return P.x[i] > lo && P.x[i] < hi_x && P.y[i] > lo && P.y[i] < hi_y;
}

TEST(DarcyLaplacian, KernelSumVolumesAreTheLatticeCellAndFollowACompression) {
  const Kernel kernel(KernelType::quartic, 1.5 * kDx, 2);
  const double sigma0 = lattice_kernel_sum(kernel, kDx);
  for (double squeeze : {1.0, 0.9}) {
    const Particles P = block(20, squeeze);
    const Pairs p = pairs(P, kernel);
    std::vector<double> volume;
    laplacian_volumes(P, p.lists, p.kernels, kernel.value(0.0), sigma0, volume);
    int checked = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!interior(P, i, 20, squeeze, kernel)) continue;
      // On the lattice exactly the cell; squeezed by 10 % in y, the kernel sum reads the packing.
      EXPECT_NEAR(volume[i], squeeze * kDx * kDx, (squeeze == 1.0 ? 1e-12 : 0.01) * kDx * kDx) << "squeeze " << squeeze;
      ++checked;
    }
    EXPECT_GT(checked, 40);
  }
}

// The conductances are stored in single precision (PairConductances), each within 6e-8 of its value;
// the sums below cancel terms of size x_i dx against the dx^2 of the result, up to 20 times larger in
// this block, so they hold to about 1e-6 of the result (in double they held to 1e-9).
constexpr double kStoredConductance = 1e-6;

TEST(DarcyLaplacian, ConductancesGiveTheLaplacianOfAQuadraticField) {
  // sum_j g_ij (p_j - p_i) = V_i div(k grad p) = 2 k V_i for p = x^2 (and for p = y^2), on the lattice.
  const Kernel kernel(KernelType::quartic, 1.5 * kDx, 2);
  const Particles P = block(20, 1.0);
  const Pairs p = pairs(P, kernel);
  const double k = 1e-8;  // K / mu, m^2 / (Pa s)
  std::vector<double> volume;
  PairConductances g;
  laplacian_volumes(P, p.lists, p.kernels, kernel.value(0.0), lattice_kernel_sum(kernel, kDx), volume);
  pair_conductances(P, p.lists, p.kernels, std::vector<double>(P.size(), k), {}, {}, volume,
                    laplacian_normalisation(kernel, kDx), g);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!interior(P, i, 20, 1.0, kernel)) continue;
    double lx = 0.0, ly = 0.0;
    for (std::uint32_t e = p.lists.offsets[i]; e < p.lists.offsets[i + 1]; ++e) {
      const std::uint32_t j = p.lists.indices[e];
      lx += g[e] * (P.x[j] * P.x[j] - P.x[i] * P.x[i]);
      ly += g[e] * (P.y[j] * P.y[j] - P.y[i] * P.y[i]);
    }
    EXPECT_NEAR(lx, 2.0 * k * volume[i], kStoredConductance * 2.0 * k * volume[i]);
    EXPECT_NEAR(ly, 2.0 * k * volume[i], kStoredConductance * 2.0 * k * volume[i]);
  }
}

// With a tensor mobility the pair conductances, with the lattice-calibrated directional weights, give
// div(k grad p) = k : H for the quadratic p = x.H.x / 2: p = x^2 gives 2 k_xx, y^2 gives 2 k_yy and
// xy gives 2 k_xy. The continuum's weight B = (det k)^(1/4) k^-1 alone is off by up to 16 % (4:1).
TEST(DarcyLaplacian, AnisotropicConductancesGiveTheTensorLaplacianOfQuadraticFields) {
  const Kernel kernel(KernelType::quartic, 1.5 * kDx, 2);
  const Particles P = block(20, 1.0);
  const Pairs p = pairs(P, kernel);
  for (const auto& [k1, k2, angle] : {std::tuple{4e-8, 1e-8, 0.0}, {4e-8, 1e-8, 30.0}, {1e-8, 1e-7, 75.0}}) {
    const Tensor2 k = principal_tensor(k1, k2, angle);
    const std::optional<Tensor2> B = calibrate_directional_mobility(kernel, kDx, k);
    ASSERT_TRUE(B.has_value());
    std::vector<double> volume;
    PairConductances g;
    laplacian_volumes(P, p.lists, p.kernels, kernel.value(0.0), lattice_kernel_sum(kernel, kDx), volume);
    pair_conductances(P, p.lists, p.kernels, std::vector<double>(P.size(), 0.0), std::vector<Tensor2>(P.size(), *B), {},
                      volume, laplacian_normalisation(kernel, kDx), g);
    int checked = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!interior(P, i, 20, 1.0, kernel)) continue;
      double lxx = 0.0, lyy = 0.0, lxy = 0.0;
      for (std::uint32_t e = p.lists.offsets[i]; e < p.lists.offsets[i + 1]; ++e) {
        const std::uint32_t j = p.lists.indices[e];
        lxx += g[e] * (P.x[j] * P.x[j] - P.x[i] * P.x[i]);
        lyy += g[e] * (P.y[j] * P.y[j] - P.y[i] * P.y[i]);
        lxy += g[e] * (P.x[j] * P.y[j] - P.x[i] * P.y[i]);
      }
      const double scale = 2.0 * std::max(k.xx, k.yy) * volume[i];
      EXPECT_NEAR(lxx, 2.0 * k.xx * volume[i], kStoredConductance * scale) << angle;
      EXPECT_NEAR(lyy, 2.0 * k.yy * volume[i], kStoredConductance * scale) << angle;
      EXPECT_NEAR(lxy, 2.0 * k.xy * volume[i], kStoredConductance * scale) << angle;
      ++checked;
    }
    EXPECT_GT(checked, 40);
  }
}

TEST(DirectionalMobility, IsotropicIsTheInverseSquareRootAndStrongAnisotropyIsRefused) {
  const Kernel kernel(KernelType::quartic, 1.5 * kDx, 2);
  const double k = 2e-8;
  const std::optional<Tensor2> B = calibrate_directional_mobility(kernel, kDx, {k, 0.0, k});
  ASSERT_TRUE(B.has_value());
  EXPECT_NEAR(B->xx, 1.0 / std::sqrt(k), 1e-9 / std::sqrt(k));
  EXPECT_NEAR(B->yy, 1.0 / std::sqrt(k), 1e-9 / std::sqrt(k));
  EXPECT_NEAR(B->xy, 0.0, 1e-12 / std::sqrt(k));
  // 10:1 at any angle is reproduced; the uncalibrated continuum weight is far off on the lattice.
  for (double angle : {0.0, 20.0, 45.0}) {
    const Tensor2 target = principal_tensor(10 * k, k, angle);
    const std::optional<Tensor2> calibrated = calibrate_directional_mobility(kernel, kDx, target);
    ASSERT_TRUE(calibrated.has_value()) << angle;
    const Tensor2 m = lattice_directional_moment(kernel, kDx, *calibrated);
    EXPECT_NEAR(m.xx, target.xx, 1e-9 * 10 * k);
    EXPECT_NEAR(m.xy, target.xy, 1e-9 * 10 * k);
    EXPECT_NEAR(m.yy, target.yy, 1e-9 * 10 * k);
  }
  const Tensor2 continuum = lattice_directional_moment(kernel, kDx, std::pow(10 * k * k, 0.25) * inverse(Tensor2{10 * k, 0.0, k}));
  EXPECT_GT(continuum.xx, 1.3 * 10 * k);
  EXPECT_FALSE(calibrate_directional_mobility(kernel, kDx, principal_tensor(200 * k, k, 10.0)).has_value());
}

// A 3 cm square mold full of resin on its lattice but for the nodes `hole` says are empty.
std::size_t count_tag(const Particles& P, std::int32_t tag) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < P.size(); ++i) n += P.kind[i] == ParticleKind::air && P.tag[i] == tag;
  return n;
}

template <class Hole>
Particles mold_with_hole(const Mold& mold, const Lattice& lattice, const AirLattice& air_template, Hole hole,
                         AirLattice& air) {
  Particles P;
  for (const Vec2& x : seed_cavity_nodes(mold, lattice))
    if (!hole(x)) P.push_back(x.x, x.y, 0.0, 0.0, kRho, kRho * kDx * kDx, ParticleKind::resin, 0);
  air = air_template;
  air.update(P);
  return P;
}

TEST(DarcyGhosts, AnEnclosedEmptyNodeIsAGapAndALargeEmptyRegionIsAir) {
  const Case c = load_case_from_string(R"([simulation]
solver = "darcy"
end_time = 1
output_interval = 0.1
[resin]
viscosity = 0.1
density = 1000
[preform]
porosity = 0.5
permeability = 1e-9
[sph]
spacing = 0.001
[mold]
outline = [[0, 0], [0.03, 0], [0.03, 0.03], [0, 0.03]]
[[gate]]
name = "in"
from = [0, 0]
to = [0, 0.03]
velocity = 0.01
)",
                                       "gaps.toml");
  const Mold mold(c.mold, c.gates, c.vents);
  const Lattice lattice = make_lattice(mold, kDx);
  const Kernel kernel(KernelType::quartic, 1.5 * kDx, 2);
  const AirLattice empty_air = make_air_lattice(mold, lattice, 4);
  std::vector<std::uint8_t> stamp;

  // One node missing in the middle: a gap (a filler), no air ghost at p_c inside the resin.
  AirLattice air;
  Particles P = mold_with_hole(mold, lattice, empty_air, [](Vec2 x) {
    return std::abs(x.x - 0.0155) < 1e-6 && std::abs(x.y - 0.0155) < 1e-6;
  }, air);
  append_surface_ghosts(P, air, mold, kernel.support(), kRho, stamp);
  EXPECT_GE(count_tag(P, kFillerTag), 1u);
  EXPECT_EQ(count_tag(P, -1), 0u);

  // An 8 x 8 node region missing (larger than the support disc, about 28 nodes): air, with front ghosts.
  P = mold_with_hole(mold, lattice, empty_air, [](Vec2 x) {
    return x.x > 0.011 && x.x < 0.019 && x.y > 0.011 && x.y < 0.019;
  }, air);
  append_surface_ghosts(P, air, mold, kernel.support(), kRho, stamp);
  EXPECT_GT(count_tag(P, -1), 50u);
}

}  // namespace
