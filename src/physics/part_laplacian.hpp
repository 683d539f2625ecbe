#pragma once
// The Darcy pressure equation's SPH Laplacian on a 3D part's cubic lattice (darcy_pressure_system.hpp
// is the 2D one; the physics is the same): pair conductances
//   g_ij = 2 kappa V^2 k_ij max(0, -W'(r_ij) / r_ij),  V = dx^3,
// with kappa normalising the kernel's second moment on the lattice, kappa sum_j dx^3 x_j^2 F(r_j) = 1, so
// that a uniform gradient G carries exactly k G per unit area. Every particle of a part sits on the
// lattice (cavity, walls, buffers, ambient), so each pair's weight is that of its lattice offset.
// An anisotropic mobility k (a 3x3 tensor) gives the pair of direction e the directional mobility
// k(e) = (e . B . e)^-2, B calibrated on the lattice by Newton's method on the six equations
// kappa sum_j dx^3 F(r_j) r_j^2 (e_j . B . e_j)^-2 e_j (x) e_j = k (directional_mobility.hpp in 2D): the
// pairs stay positive conductances, so the matrix stays a symmetric M-matrix.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "common/vec3.hpp"
#include "sph/kernel.hpp"
#include "sph/lattice_neighbours.hpp"

namespace lcmsph {

using Tensor3 = Eigen::Matrix3d;  // symmetric

// k = R diag(k1, k2, k3) R^T with R's columns axis_1, axis_2 and axis_1 x axis_2 (unit, orthogonal).
Tensor3 principal_tensor(double k1, double k2, double k3, Vec3 axis_1, Vec3 axis_2);

// kappa on the lattice of spacing dx in 3D.
double laplacian_normalisation_3d(const Kernel& kernel, double spacing);

// B for the mobility tensor k; nullopt when no positive definite B reproduces it on the lattice.
std::optional<Tensor3> calibrate_directional_mobility_3d(const Kernel& kernel, double spacing, const Tensor3& k);
// The lattice second moment of the weight (e.B.e)^-2 (what the calibration matches).
Tensor3 lattice_directional_moment_3d(const Kernel& kernel, double spacing, const Tensor3& B);

// How each particle of a part conducts: `region` per particle indexes `mobility` (K / mu) and, where
// that is anisotropic, `directional` (its calibrated B; empty for an isotropic region).
struct PartConductivity {
  std::vector<std::uint16_t> region;
  std::vector<double> mobility;               // per region: the isotropic k (unused where directional)
  std::vector<std::optional<Tensor3>> directional;  // per region
  std::vector<std::uint8_t> is_wall;          // per particle
};

// g per list entry (aligned with lists.indices): k_ij the harmonic mean of the two ends' k(e); a pair
// with a wall at half its conductance (the preform mirrored in the wall: it carries the tangential flux
// of the missing half support and no normal flux); 0 beyond the kernel's positive -W'/r.
std::vector<float> part_pair_conductances(const std::vector<LatticeIndex>& nodes, const NeighbourLists& lists,
                                          const Kernel& kernel, double spacing, const PartConductivity& k);

// The directional mobility of a region along unit e: (e.B.e)^-2, or its isotropic k.
double region_mobility_along(const PartConductivity& k, std::size_t region, Vec3 e);

}  // namespace lcmsph
