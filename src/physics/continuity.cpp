#include "physics/continuity.hpp"

namespace lcmsph {

void continuity(const Particles& P, const NeighbourLists& lists, const PairKernels& K, FlowFields& F) {
  sum_pairs(indices_of(P, ParticleKind::resin), lists, K, ContinuityTerm{P, F});
}

}  // namespace lcmsph
