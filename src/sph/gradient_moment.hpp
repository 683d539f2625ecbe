#pragma once
// The gradient moment of a particle's support, M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij: with
// grad_i W = W' (x_i - x_j) / r and W' < 0 it is +moment I on a full lattice support, and for a linear
// field f, sum_j V_j (f_j - f_i) grad_i W_ij = M^T grad f on any arrangement (renormalised gradients).
#include <cmath>

#include "common/vec2.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

struct GradientMoment {
  double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0;

  void add(double volume, double dx, double dy, double grad_x, double grad_y) {
    xx += volume * dx * grad_x;
    xy += volume * dx * grad_y;
    yx += volume * dy * grad_x;
    yy += volume * dy * grad_y;
  }
  double det() const { return xx * yy - xy * yx; }
  // Both diagonal entries within 20 % of the lattice's: no front within the support.
  bool complete(double lattice_moment) const {
    return std::abs(xx / lattice_moment - 1.0) < 0.2 && std::abs(yy / lattice_moment - 1.0) < 0.2 && det() > 0.0;
  }
  // M^-T a
  Vec2 solve_transposed(double ax, double ay) const { return {(yy * ax - yx * ay) / det(), (-xy * ax + xx * ay) / det()}; }
};

// The gradient moment of particle i's whole list, with the volumes `volume(j)`; and, in the same pass,
// `each_pair(j, V_j, dx, dy, grad_x, grad_y)` (dx, dy = x_j - x_i) for the sums a renormalised
// gradient needs beside it (a difference sum, a moment over part of the list).
template <class Volume, class EachPair>
GradientMoment support_moment(const Particles& P, const NeighbourLists& lists, const PairKernels& K, std::size_t i,
                              Volume&& volume, EachPair&& each_pair) {
  GradientMoment M;
  for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
    const std::uint32_t j = lists.indices[k];
    const double v = volume(j), dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i];
    M.add(v, dx, dy, K.grad_x[k], K.grad_y[k]);
    each_pair(j, v, dx, dy, K.grad_x[k], K.grad_y[k]);
  }
  return M;
}

}  // namespace lcmsph
