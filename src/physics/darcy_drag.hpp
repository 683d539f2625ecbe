#pragma once
#include "physics/flow_fields.hpp"
#include "physics/model_parameters.hpp"
#include "sph/pair_kernels.hpp"

namespace lcmsph {
// Third term of eq. (10) in the interstitial form of docs/model.md: the Darcy drag -(eps mu / (K rho_i)) v.
// local:    evaluated at the particle, -(eps mu/(K rho_i)) v_i (the default: exact for a homogeneous
//           preform, no neighbour loop, and it will not smear the drag across zones of different K).
// smoothed: the paper's kernel-smoothed velocity sum_j V_j v_j W_ij, Shepard-normalised over resin
//           particles only so that it does not fall by half at the front or next to walls
//           (docs/numerics.md); weights clipped at zero against the quartic's negative tail.
void add_darcy_drag(const Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                    const ModelParameters& model, double self_weight, FlowFields& fields);
}  // namespace lcmsph
