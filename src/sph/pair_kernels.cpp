#include "sph/pair_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>

namespace lcmsph {

namespace {

// Branch-free over a particle's list (a pair beyond the support, or a particle's own, gets zeros) and
// written for one kernel type, so that the compiler runs it in SIMD lanes: the offsets are gathered
// first into the gradient arrays, then turned into W and grad W in place.
template <KernelType type>
void fill_pair_kernels(const Particles& particles, const NeighbourLists& lists, const Kernel& kernel, PairKernels& out) {
  const std::size_t n = particles.size();
  const double support = kernel.support(), support2 = support * support;
  const double* __restrict x = particles.x.data();
  const double* __restrict y = particles.y.data();
  const std::uint32_t* __restrict indices = lists.indices.data();
  const Kernel local = kernel;  // a copy the stores below cannot alias
  double* __restrict w_out = out.w.data();
  double* __restrict gx_out = out.grad_x.data();
  double* __restrict gy_out = out.grad_y.data();
  // Each thread takes one contiguous block of particles holding an equal share of the pairs: a block's
  // neighbours are then mostly its own, and the walls (stored first, with short lists: no wall-wall
  // pairs) do not leave one thread with less to do.
  const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads());
  const std::size_t thread = static_cast<std::size_t>(omp_get_thread_num());
  const auto block_start = [&](std::size_t t) {
    const std::uint32_t pair = static_cast<std::uint32_t>(lists.pairs() * t / threads);
    return static_cast<std::size_t>(std::lower_bound(lists.offsets.begin(), lists.offsets.begin() + n, pair) -
                                    lists.offsets.begin());
  };
  const std::size_t first = thread == 0 ? 0 : block_start(thread), last = thread + 1 == threads ? n : block_start(thread + 1);
  for (std::size_t i = first; i < last; ++i) {
    const double xi = x[i], yi = y[i];
    const std::uint32_t begin = lists.offsets[i], end = lists.offsets[i + 1];
    for (std::size_t k = begin; k < end; ++k) {  // the gather, on its own (it does not vectorise here)
      const std::uint32_t j = indices[k];
      gx_out[k] = xi - x[j];
      gy_out[k] = yi - y[j];
    }
#pragma omp simd
    for (std::size_t k = begin; k < end; ++k) {
      const double dx = gx_out[k], dy = gy_out[k];
      const double r2 = dx * dx + dy * dy;
      const bool inside = (r2 < support2) & (r2 > 0.0);
      double w, f;
      local.value_and_gradient_factor_of<type>(std::sqrt(r2), w, f);
      w_out[k] = inside ? w : 0.0;
      f = inside ? f : 0.0;
      gx_out[k] = f * dx;
      gy_out[k] = f * dy;
    }
  }
#pragma omp barrier
}

}  // namespace

void compute_pair_kernels(const Particles& particles, const NeighbourLists& lists, const Kernel& kernel,
                          PairKernels& out) {
  const std::size_t npairs = lists.pairs();
#pragma omp single
  {
    out.w.resize(npairs);
    out.grad_x.resize(npairs);
    out.grad_y.resize(npairs);
  }  // implicit barrier: every thread sees the sized arrays
  if (kernel.type() == KernelType::quartic) fill_pair_kernels<KernelType::quartic>(particles, lists, kernel, out);
  else fill_pair_kernels<KernelType::wendland_c2>(particles, lists, kernel, out);
}

}  // namespace lcmsph
