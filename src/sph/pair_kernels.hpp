#pragma once
// Kernel values and gradients for every listed pair, computed once per force evaluation and read
// by every physics term (so a term costs loads and multiplies, not square roots).
#include <vector>

#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

struct PairKernels {
  std::vector<double> w;         // W_ij (0 beyond the support, may be slightly negative for the quartic)
  std::vector<double> grad_x;    // d W_ij / d x_i
  std::vector<double> grad_y;
};

// Like every per-evaluation pass of the solver, its loop is orphaned: called inside a parallel region
// it shares the work among the threads (one block of particles each, of equal pair counts) and ends
// with a barrier, called outside one it runs serially.
void compute_pair_kernels(const Particles& particles, const NeighbourLists& lists, const Kernel& kernel,
                          PairKernels& out);

}  // namespace lcmsph
