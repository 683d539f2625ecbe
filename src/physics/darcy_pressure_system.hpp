#pragma once
// The pressure equation of the Darcy limit, div(k (grad p - rho g)) = 0 with k = K / mu, on the
// particles: the symmetric SPH Laplacian of Cummins & Rudman (1999) with a per-pair mobility,
// written as fluxes between pairs of particles,
//   Q_ij = g_ij [p_i - p_j - rho g.(x_i - x_j)],   g_ij = 2 kappa V_i V_j k_ij max(0, -W'(r_ij) / r_ij),
// (V from laplacian_volumes)
// (resin volume per unit depth and time from i to j; k_ij the harmonic mean of k_i and k_j; kappa
// normalises the kernel's second moment on the particle lattice to one, so that a uniform gradient G
// carries exactly k G per unit width). The balance of each unknown is sum_j Q_ij = source_i, which is
// the minimum of a quadratic energy: the matrix is symmetric positive definite and conjugate gradients
// or algebraic multigrid solve it.
// Who takes part: resin particles (unknowns); wall particles (unknowns, as the preform mirrored in the
// wall: no wall-wall pairs and half the conductance to everything else, which makes a wall carry the
// tangential flux of the missing half support and no normal flux); ghosts of the free surface and the
// vents, and buffers of pressure gates (known values); buffers of constant-velocity gates (tied to their
// column's unknown gate pressure, plus a known offset). See darcy_gates.hpp and darcy_ghosts.hpp.
#include <cstdint>
#include <vector>

#include <Eigen/Sparse>

#include "common/vec2.hpp"
#include "physics/permeability_tensor.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

// kappa: 1 / (sum over the lattice of spacing dx of dx^2 x^2 max(0, -W'(r) / r)).
double laplacian_normalisation(const Kernel& kernel, double spacing);

// sum over the lattice of spacing dx of dx^2 W(r), the kernel sum of resin at rest on it.
double lattice_kernel_sum(const Kernel& kernel, double spacing);

// PressureRoles::unknown of a particle whose pressure is known (a ghost, a pressure gate's buffer).
inline constexpr int kKnown = -1;

// p_i = x[unknown[i]] + offset[i] when unknown[i] >= 0, else offset[i] (unknown[i] = kKnown).
struct PressureRoles {
  std::vector<int> unknown;
  std::vector<double> offset;
  std::vector<double> source;  // per unknown: the flux it must deliver (constant-velocity columns)
  // per unknown (empty: none): a storage added to its balance, source_i = C_i x_i + sum_j Q_ij with
  // source_i = C_i x_i(old): trapped air, whose volume V changes by dt Q and pressure by p dt Q / V
  // (backward Euler, C = V / (p dt)); C > 0 keeps the matrix symmetric positive definite.
  std::vector<double> storage;
  std::size_t unknowns = 0;
};

// The volumes V_i of the Laplacian: a resin particle's from its kernel sum, V_i = (m_i / rho_i) sigma_0 /
// sigma_i with sigma_i = sum_j (m_j / rho_j) W_ij over its whole list (resin, walls, buffers, ghosts and
// fillers, which complete its support) and sigma_0 the lattice's; m / rho for everything else. Where a
// spreading flow has bunched the resin (rows pack along the streamlines near a gate) the mass volumes
// would count the bunched region's pairs at full weight, over-conduct and lower the gate pressure (case 1
// at 1 mm: 17-23 % below the finite-volume oracle's with mass volumes); on the lattice they are m / rho.
void laplacian_volumes(const Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                       double self_weight, double lattice_sum, std::vector<double>& volume);
// The same with each pair's kernel taken at its distance when needed, for a solver that builds its
// operator once (the fixed-particle Darcy solver): the stored pair kernels, 24 bytes a pair, were the
// peak memory of its set-up (on the panel at 1 mm, 295 MB of 546).
void laplacian_volumes(const Particles& particles, const NeighbourLists& lists, const Kernel& kernel,
                       double lattice_sum, std::vector<double>& volume);

// g_ij per list entry, in single precision: with the neighbour lists the largest per-pair array of a
// large run (8 of its 12 bytes in double), and 7 digits lie far below the discretisation's error; the
// sums that use it are in double.
using PairConductances = std::vector<float>;

// g_ij for every list entry (CSR, aligned with lists.indices); 0 for pairs that take no part.
// `directional` empty: every particle isotropic with k = mobility[i]. Otherwise the per-particle B of
// directional_mobility.hpp, and k_ij the harmonic mean of the two ends' k(e_ij) = (e.B.e)^-2.
// `moment` empty: nothing more. Otherwise each resin particle's spacing moment (spacing_moments), and
// the pair's conductance is divided by the mean of e.M.e at its two ends.
void pair_conductances(const Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                       const std::vector<double>& mobility, const std::vector<Tensor2>& directional,
                       const std::vector<Tensor2>& moment, const std::vector<double>& volume, double kappa,
                       PairConductances& g);
void pair_conductances(const Particles& particles, const NeighbourLists& lists, const Kernel& kernel,
                       const std::vector<double>& mobility, const std::vector<Tensor2>& directional,
                       const std::vector<Tensor2>& moment, const std::vector<double>& volume, double kappa,
                       PairConductances& g);

// Removes the list entries of conductance 0 with their conductances, in place, keeping the order of
// the others: for a solver that reads its pairs only through g (the fixed-particle Darcy solver). With
// the quartic kernel at h = 1.5 dx the lattice's diagonal pairs at 2 sqrt(2) dx lie in its clipped tail
// (dW/dr > 0 for 1.8 h < r < 2 h) and those at 3 dx on the support's edge: 8 of an interior node's 28
// entries, over a quarter of the largest arrays.
void drop_pairs_without_conductance(NeighbourLists& lists, PairConductances& g);

// The second moment of the isotropic Laplacian's weights about each resin particle, in units of the
// lattice's, M_i = kappa sum_j V_j max(0, -W'/r) r_ij (x) r_ij over its whole list (the identity on the
// lattice of spacing dx; the identity for the other kinds). Where the preform's porosity varies the
// resin spreads to eps1/eps2 of its area in a zone of lower porosity: its spacing is then no longer the
// lattice's that kappa was measured on (a 1D strip's rows spread along it, to 1.25 dx from eps 0.5 to
// 0.4, where the moment along the strip is 0.914: the zone's pressure gradient read 3.9 % steep).
// Dividing a pair's conductance by e.M.e along it restores the moment along each direction.
void spacing_moments(const Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                     const std::vector<double>& volume, double kappa, std::vector<Tensor2>& moment);

using PressureMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

// Assembles A x = b from the pairs (each once) whose ends are not both known.
void assemble_pressure_system(const Particles& particles, const NeighbourLists& lists, const PairConductances& g,
                              const PressureRoles& roles, Vec2 rho_g, PressureMatrix& A, Eigen::VectorXd& b);

// Net flux out of the particles of `kind` (which must have neighbour lists) into all particles of other
// kinds, summed per tag: for gate buffers (tag = column) the flux of each column into the mold.
std::vector<double> flux_from_kind(const Particles& particles, const NeighbourLists& lists, const PairConductances& g,
                                   Vec2 rho_g, ParticleKind kind, std::size_t tags);

}  // namespace lcmsph
