#pragma once
// The front's share of the flux out of the pressure domain, for both fixed-particle Darcy solvers (2D's
// darcy_cv_solver_fill.cpp, a 3D part's darcy_part_solver_fill.cpp): the Laplacian's support reaches
// three spacings, so what a wet particle sends to the dry nodes, all told, goes to the front nodes of
// its support in proportion to what each of them takes from it (or, taking nothing, to their
// conductances; a wet particle with no front node in reach shares it among its dry nodes by
// conductance). Without it the resin ran a trickle ahead of its front (darcy_cv_solver_fill.cpp).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "sph/neighbour_search.hpp"

namespace lcmsph {

enum class FrontShare : std::uint8_t { front_flux, front_conductance, conductance };

struct FrontShares {
  std::vector<double> scale;    // per particle: what it sends to the dry nodes over what it shares by
  std::vector<FrontShare> by;   // per particle
};

// For every particle i with wet(i): its share of the flux Q = flux(i, k, j) of each list entry k to a
// particle j with takes(j) (a dry node, or what stands for one). g: the pairs' conductances (0: none).
template <class Wet, class Takes, class Flux>
void share_flux_to_the_front_of(const NeighbourLists& lists, const std::vector<float>& g,
                             const std::vector<std::uint8_t>& at_front, Wet wet, Takes takes, Flux flux,
                             FrontShares& out) {
  const std::size_t n = at_front.size();
  out.scale.assign(n, 0.0);
  out.by.assign(n, FrontShare::front_flux);
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (!wet(i)) continue;
    double total = 0.0, by_flux = 0.0, by_front_conductance = 0.0, by_conductance = 0.0;
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists.indices[k];
      if (g[k] == 0.0 || !takes(j)) continue;
      const double q = flux(i, k, j);
      total += q;
      by_conductance += g[k];
      if (!at_front[j]) continue;
      by_flux += std::max(q, 0.0);
      by_front_conductance += g[k];
    }
    if (total == 0.0) continue;
    if (by_flux > 0.0) {
      out.scale[i] = total / by_flux;
    } else if (by_front_conductance > 0.0) {
      out.by[i] = FrontShare::front_conductance;
      out.scale[i] = total / by_front_conductance;
    } else {
      out.by[i] = FrontShare::conductance;
      out.scale[i] = total / by_conductance;
    }
  }
}

// inflow[i] of every i with takes(i): what the shares bring it (flux(j, k, i) of its list entry k from
// j), over volume(i); 0 for the others.
template <class Takes, class Flux, class Volume>
void front_inflows_of(const NeighbourLists& lists, const std::vector<float>& g, const std::vector<std::uint8_t>& at_front,
                   const FrontShares& shares, Takes takes, Flux flux, Volume volume, std::vector<double>& inflow) {
  const std::size_t n = at_front.size();
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    inflow[i] = 0.0;
    if (!takes(i)) continue;
    double q = 0.0;
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists.indices[k];
      if (g[k] == 0.0 || shares.scale[j] == 0.0) continue;
      switch (shares.by[j]) {
        case FrontShare::front_flux:
          if (at_front[i]) q += shares.scale[j] * std::max(flux(j, k, i), 0.0);
          break;
        case FrontShare::front_conductance:
          if (at_front[i]) q += shares.scale[j] * g[k];
          break;
        case FrontShare::conductance: q += shares.scale[j] * g[k]; break;
      }
    }
    inflow[i] = q / volume(i);
  }
}

}  // namespace lcmsph
