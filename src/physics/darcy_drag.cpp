#include "physics/darcy_drag.hpp"

namespace lcmsph {

void add_darcy_drag(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                    const ModelParameters& model, double self_weight, FlowFields& F) {
  sum_pairs(indices_of(P, ParticleKind::resin), lists, K, DarcyDragTerm(P, model, self_weight, F));
}

}  // namespace lcmsph
