#pragma once
#include "physics/flow_fields.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/pair_sum.hpp"

namespace lcmsph {
// Eq. (11) with the interstitial velocity: Drho_i/Dt = sum_j m_j (v_i - v_j) . grad_i W_ij, for resin.
// Walls enter with their own (zero) velocity, gate buffer particles with the infusion velocity.
// A term of sum_pairs (sph/pair_sum.hpp); it writes fields.drho.
struct ContinuityTerm {
  const Particles& P;
  FlowFields& F;
  double vx_i = 0.0, vy_i = 0.0, rate = 0.0;

  void begin(std::size_t i) {
    vx_i = P.vx[i];
    vy_i = P.vy[i];
    rate = 0.0;
  }
  void add(const NeighbourPair& p) {
    rate += P.m[p.j] * ((vx_i - P.vx[p.j]) * p.grad_x + (vy_i - P.vy[p.j]) * p.grad_y);
  }
  void end(std::size_t i) { F.drho[i] = rate; }
};

// The term alone, over the resin.
void continuity(const Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                FlowFields& fields);
}  // namespace lcmsph
