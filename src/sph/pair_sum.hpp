#pragma once
// Several pair sums over the same neighbour lists in one pass (PySPH's groups of equations): each
// physics term is a small struct, and sum_pairs runs the terms given to it together, so that a
// particle's list, its kernel values and its neighbours' state are read once for all of them, not
// once per term. On the WCSPH block the continuity, pressure and strain-rate sums cost 1.4x less
// together than one after the other (docs/performance.md).
//
// A term is a copyable struct with
//   void begin(std::size_t i);            its sums for particle i start (it reads i's own state)
//   void add(const NeighbourPair& pair);  one neighbour of i
//   void end(std::size_t i);              it writes its results for i
// Each thread works on its own copies of the terms (they are taken by value). A term sums its pairs in
// list order whatever else runs beside it, so its results are bit for bit those of running it alone,
// on any number of threads.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"

namespace lcmsph {

struct NeighbourPair {
  std::uint32_t j;  // the neighbour
  double w;         // W_ij
  double grad_x;    // d W_ij / d x_i
  double grad_y;
};

// The terms over particle i's pairs, its begin and end included.
template <class... Terms>
inline void sum_pairs_of(std::size_t i, const NeighbourLists& lists, const PairKernels& kernels, Terms&... terms) {
  const std::uint32_t* __restrict indices = lists.indices.data();
  const double* __restrict w = kernels.w.data();
  const double* __restrict grad_x = kernels.grad_x.data();
  const double* __restrict grad_y = kernels.grad_y.data();
  (terms.begin(i), ...);
  for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
    const NeighbourPair pair{indices[k], w[k], grad_x[k], grad_y[k]};
    (terms.add(pair), ...);
  }
  (terms.end(i), ...);
}

// The particles `of` (indices, in storage order) are split into one contiguous block per thread
// (`schedule(static)`): a block's neighbours are then mostly its own, which the other core has not
// written. Like every per-evaluation pass, an orphaned `omp for`, with its barrier at the end.
template <class... Terms>
void sum_pairs(const std::vector<std::uint32_t>& of, const NeighbourLists& lists, const PairKernels& kernels,
               Terms... terms) {
#pragma omp for schedule(static)
  for (std::size_t q = 0; q < of.size(); ++q) sum_pairs_of(of[q], lists, kernels, terms...);
}

}  // namespace lcmsph
