#pragma once
// The rows of the Darcy pressure system, one unknown at a time: shared by its assembly into a matrix
// (darcy_pressure_system.hpp) and its matrix-free form (pair_pressure_system.hpp).
//
// Unknown u's row sums the pairs of every particle tied to u (one particle, or a constant-velocity
// column's buffer), each seen from that particle's own list. A pair of two listed particles is thus
// seen from both ends, with the same g (pair_conductances and the gate cut are symmetric), which keeps
// the matrix symmetric; a listless end (a ghost) is a known value.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/vec2.hpp"
#include "physics/darcy_pressure_system.hpp"

namespace lcmsph {

// The particles tied to each unknown, by a counting sort: those of unknown u are
// tied[start[u]] .. tied[start[u + 1] - 1], in storage order.
struct TiedParticles {
  std::vector<std::uint32_t> start, tied;
};

TiedParticles particles_of_unknowns(const PressureRoles& roles, std::size_t n);

// What the rows are built from.
struct RowSources {
  const Particles& P;
  const NeighbourLists& lists;
  const PairConductances& g;
  const PressureRoles& roles;
  const TiedParticles& tied;
  Vec2 rho_g;
};

// f(i, j, uj, g_ij) for every pair of a particle i tied to unknown u to a particle j that does not
// belong to u (uj = j's unknown, or kKnown), and whose conductance is not 0.
template <class F>
void for_each_pair_of(const RowSources& from, std::size_t u, F&& f) {
  const auto& [P, lists, g, roles, tied, rho_g] = from;
  for (std::uint32_t s = tied.start[u]; s < tied.start[u + 1]; ++s) {
    const std::uint32_t i = tied.tied[s];
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      if (g[k] == 0.0f) continue;
      const std::uint32_t j = lists.indices[k];
      const int uj = roles.unknown[j];
      if (uj == static_cast<int>(u)) continue;  // two buffer particles of one column
      f(i, j, uj, static_cast<double>(g[k]));
    }
  }
}

// The part of pair (i, j)'s flux that the unknowns do not carry, for b: the energy of a pair is
// 1/2 g (p_i - p_j - gamma)^2 with p = x_u + offset.
inline double known_pressure_drop(const RowSources& from, std::uint32_t i, std::uint32_t j) {
  const auto& [P, lists, g, roles, tied, rho_g] = from;
  return roles.offset[i] - roles.offset[j] - (rho_g.x * (P.x[i] - P.x[j]) + rho_g.y * (P.y[i] - P.y[j]));
}

// Which pairs a row sums: all, or (within > 0) of the pairs between unknowns only those of particles
// closer than `within` (a pair to a known value adds to the diagonal alone, and stays), for the sparser
// rows of a preconditioner (pair_pressure_system.hpp). A row left with no pair at all is the identity
// row x_u = 0 scaled by empty_diagonal.
struct RowPairs {
  double within = 0.0;
  double empty_diagonal = 1.0;
};

// Unknown u's row into col / val (its columns sorted, the diagonal among them) and its right-hand side;
// returns the row's length, at most 1 + the pairs of its particles. `slot`: where each column sits in
// the row being built (-1 elsewhere, as it is left; one entry per unknown).
int build_row(const RowSources& from, std::size_t u, int* col, double* val, double& rhs_out, std::vector<int>& slot,
              RowPairs pairs = {});

}  // namespace lcmsph
