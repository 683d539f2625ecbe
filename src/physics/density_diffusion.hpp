#pragma once
// Density diffusion of delta-SPH (Molteni & Colagrossi 2009, with the renormalised gradients of
// Antuono et al. 2010): the weakly compressible closure (eq. 13) lets the density, and with it the
// pressure, carry noise of a spacing's wavelength that the symmetric pressure gradient hardly sees
// (the columns of a lattice crossing a porosity step ring at their crossing rate). The term
//   D_i = delta h c_s sum_j psi_ij . grad_i W_ij V_j,
//   psi_ij = 2 (rho_j - rho_i) (x_j - x_i) / |x_ij|^2 - (<grad rho>_i + <grad rho>_j),
// is a Laplacian of the density less its linear part: it vanishes for a linear density, as the
// Darcy flow's is, also where the support is cut by the front or a wall, so it damps the noise
// without moving the front or the pressure gradient. It acts on the intrinsic density rho* / s
// (docs/model.md, "Porosity that varies in space"), so a porosity step is not diffused as a compression.
#include "physics/flow_fields.hpp"
#include "sph/pair_kernels.hpp"

namespace lcmsph {

// <grad rho>_i of the intrinsic density, renormalised by the inverse of the moment matrix
// sum_j V_j (x_j - x_i) grad_i W_ij (exact for a linear field), from the resin neighbours: fills
// fields.density_gradient_x/_y of the resin; and fields.full_support, 1 where the moment over all
// neighbours (walls too) is within 20 % of the lattice's 1 / `correction` on both axes.
void renormalised_density_gradient(const Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                                   double correction, FlowFields& fields);

// Adds s_i D_i to fields.drho of the resin, with `coefficient` = delta h c_s, over the pairs whose both
// supports are full: the front keeps the jumps that the CSF force (eq. 18) and the trapped air put
// across its first layers (diffused, a zone's capillary jump read 16 % low).
void add_density_diffusion(const Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                           double coefficient, FlowFields& fields);

}  // namespace lcmsph
