#include "physics/viscous_stress.hpp"

namespace lcmsph {

void strain_rate(const Particles& P, const NeighbourLists& lists, const PairKernels& K, FlowFields& F) {
  sum_pairs(indices_of(P, ParticleKind::resin), lists, K, StrainRateTerm{P, F});
}

void prepare_viscous_factors(const Particles& P, FlowFields& F) {
  const std::size_t n = P.size();
#pragma omp for schedule(static)
  for (std::size_t j = 0; j < n; ++j) set_viscous_factors(P, F, j);
}

void add_viscous_force(const Particles& P, const NeighbourLists& lists, const PairKernels& K, double mu,
                       FlowFields& F) {
  sum_pairs(indices_of(P, ParticleKind::resin), lists, K, ViscousForceTerm{P, F, mu});
}

}  // namespace lcmsph
