// The 3D lattice's neighbour lists and SPH Laplacian (sph/lattice_neighbours, physics/part_laplacian):
// the lists against every pair by distance, the Laplacian of a quadratic field exact on the lattice, and
// the anisotropic calibration reproducing its tensor.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "physics/part_laplacian.hpp"

namespace lcmsph {
namespace {

std::vector<LatticeIndex> block(int nx, int ny, int nz) {
  std::vector<LatticeIndex> nodes;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) nodes.push_back({i, j, k});
  return nodes;
}

TEST(LatticeNeighbours, AreEveryOtherNodeCloserThanTheRadiusInStorageOrder) {
  std::vector<LatticeIndex> nodes = block(7, 6, 5);
  nodes.erase(nodes.begin() + 40);  // a hole
  NeighbourSearchOptions options;
  options.radius = 2.7;
  options.group.assign(nodes.size(), 0);
  for (std::size_t i = 0; i < nodes.size(); i += 3) options.group[i] = 1;
  const NeighbourLists lists = lattice_neighbours(nodes, options);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    std::vector<std::uint32_t> expected;
    for (std::size_t j = 0; j < nodes.size(); ++j) {
      int d2 = 0;
      for (int a = 0; a < 3; ++a) d2 += (nodes[j][a] - nodes[i][a]) * (nodes[j][a] - nodes[i][a]);
      if (j != i && d2 < 2.7 * 2.7 && !(options.group[i] && options.group[j])) expected.push_back(static_cast<std::uint32_t>(j));
    }
    const std::vector<std::uint32_t> got(lists.indices.begin() + lists.offsets[i], lists.indices.begin() + lists.offsets[i + 1]);
    ASSERT_EQ(got, expected) << i;
  }
  nodes.push_back(nodes.front());
  EXPECT_THROW(lattice_neighbours(nodes, options), std::invalid_argument);
}

// sum_j g_ij (p_j - p_i) / V_i = div(k grad p): for p = x^2 + 2 y z, 2 k at an interior node.
TEST(PartLaplacian, IsExactForAQuadraticFieldOnTheLattice) {
  const double dx = 1e-3, k = 3e-9;
  const Kernel kernel(KernelType::quartic, 1.5 * dx, 3);
  const std::vector<LatticeIndex> nodes = block(9, 9, 9);
  NeighbourSearchOptions options;
  options.radius = kernel.support() / dx;
  const NeighbourLists lists = lattice_neighbours(nodes, options);
  PartConductivity conductivity{std::vector<std::uint16_t>(nodes.size(), 0), {k}, {std::nullopt},
                                std::vector<std::uint8_t>(nodes.size(), 0)};
  const std::vector<float> g = part_pair_conductances(nodes, lists, kernel, dx, conductivity);
  const std::size_t centre = 4 + 9 * (4 + 9 * 4);
  auto p = [&](std::size_t i) {
    const double x = nodes[i][0] * dx, y = nodes[i][1] * dx, z = nodes[i][2] * dx;
    return x * x + 2.0 * y * z;
  };
  double sum = 0.0;
  for (std::uint32_t e = lists.offsets[centre]; e < lists.offsets[centre + 1]; ++e)
    sum += static_cast<double>(g[e]) * (p(lists.indices[e]) - p(centre));
  EXPECT_NEAR(sum / (dx * dx * dx), 2.0 * k, 1e-6 * 2.0 * k);
}

TEST(PartLaplacian, TheCalibratedDirectionsReproduceAnOrthotropicTensorOnTheLattice) {
  const double dx = 1e-3;
  const Kernel kernel(KernelType::quartic, 1.5 * dx, 3);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Tensor3 k = principal_tensor(4e-9, 2e-9, 1e-9, {R(0, 0), R(1, 0), R(2, 0)}, {R(0, 1), R(1, 1), R(2, 1)});
  EXPECT_NEAR((k * Eigen::Vector3d(R.col(2))).dot(R.col(2)), 1e-9, 1e-21);
  const std::optional<Tensor3> B = calibrate_directional_mobility_3d(kernel, dx, k);
  ASSERT_TRUE(B.has_value());
  EXPECT_LT((lattice_directional_moment_3d(kernel, dx, *B) - k).cwiseAbs().maxCoeff(), 1e-12 * 4e-9);
  // Isotropic: B = k^(-1/2) I, and each pair's mobility k.
  const std::optional<Tensor3> iso = calibrate_directional_mobility_3d(kernel, dx, 2e-9 * Tensor3::Identity());
  ASSERT_TRUE(iso.has_value());
  EXPECT_LT((*iso - Tensor3::Identity() / std::sqrt(2e-9)).cwiseAbs().maxCoeff(), 1e-9 / std::sqrt(2e-9));
  // Too strong an anisotropy for the kernel's directions: none.
  const double c = std::cos(0.4), s = std::sin(0.4);
  EXPECT_FALSE(calibrate_directional_mobility_3d(kernel, dx, principal_tensor(1e-9, 1e-9, 1e-11, {c, 0, s}, {0, 1, 0})));
}

}  // namespace
}  // namespace lcmsph
