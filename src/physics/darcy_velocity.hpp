#pragma once
// Kernel-gradient-corrected SPH gradients of particle fields (Bonet & Lok 1999, Randles & Libersky 1996),
//   grad f_i = L_i sum_j V_j (f_j - f_i) grad_i W_ij,  L_i = (sum_j V_j grad_i W_ij (x) (x_j - x_i))^-1,
// exact for a linear field whatever the support holds, so also at walls, gates and the front, where the
// neighbours are walls and ghosts; and from them the interstitial Darcy velocity of the resin,
// v = -(k / eps) (grad p - rho g) with k = K / mu (eq. 1 in the interstitial form of docs/model.md).
#include <vector>

#include "common/vec2.hpp"
#include "physics/permeability_tensor.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

// The corrected gradient of `field` (one value per particle) at every resin particle into gx, gy
// (resized to the particle count; 0 elsewhere).
void corrected_gradients(const Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                         const std::vector<double>& field, std::vector<double>& gx, std::vector<double>& gy);

// Sets vx, vy of every resin particle from the pressures P.p, v = -(k / eps) (grad p - rho g) with the
// particle's mobility tensor and porosity; returns the largest speed. `gx`, `gy` are scratch.
double darcy_velocities(Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                        const std::vector<Tensor2>& mobility, const std::vector<double>& porosity, Vec2 rho_g,
                        std::vector<double>& gx, std::vector<double>& gy);

}  // namespace lcmsph
