#pragma once
// Cell-linked-list neighbour search producing Verlet lists (CSR). The lists hold every j != i with
// |x_i - x_j| < radius, where radius = kernel support + skin; they stay valid until some particle has
// moved more than skin/2, so they are rebuilt only every few hundred steps of a filling simulation.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lcmsph {

struct NeighbourLists {
  std::vector<std::uint32_t> offsets;  // size n + 1; neighbours of i are indices[offsets[i] .. offsets[i+1])
  std::vector<std::uint32_t> indices;

  std::size_t count(std::size_t i) const { return offsets[i + 1] - offsets[i]; }
  std::size_t pairs() const { return indices.size(); }
};

// `wants_list(i)` false: i gets an empty list (it may still appear in others' lists).
// `skip_pair(i, j)` true: j is left out of i's list (e.g. wall-wall pairs nobody needs).
struct NeighbourSearchOptions {
  double radius = 0.0;
  std::vector<std::uint8_t> wants_list;  // empty: everybody wants one
  std::vector<std::uint8_t> group;       // empty: no filtering; else pairs with group[i] == group[j] == 1 are skipped
  // Cells of about this width (radius / R for a whole R) instead of one radius, aligned to multiples of
  // it from the origin. A caller whose particles are stored row by row of such cells (floor(y / cell),
  // then floor(x / cell)) gets lists that come out sorted without sorting them, and fewer candidates
  // (the (2R + 1)^2 cells hug the support disc closer than 3 x 3 cells of one radius). 0: one radius.
  double cell_size = 0.0;
};

NeighbourLists find_neighbours(const std::vector<double>& x, const std::vector<double>& y,
                               const NeighbourSearchOptions& options);

// O(n^2) reference used by the tests.
NeighbourLists find_neighbours_brute_force(const std::vector<double>& x, const std::vector<double>& y,
                                           const NeighbourSearchOptions& options);

}  // namespace lcmsph
