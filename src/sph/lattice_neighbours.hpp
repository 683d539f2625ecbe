#pragma once
// Neighbour lists of particles that sit on the nodes of one cubic lattice (a 3D part's cavity, walls,
// buffers and ambient nodes: geometry/part_seeding, part_boundary), found from their integer indices:
// the pairs are the lattice's offsets within the radius, looked up in a dense index of the nodes'
// bounding box. No distances are computed, and none is rounded: a pair at exactly the radius is out.
#include <array>
#include <cstdint>
#include <vector>

#include "sph/neighbour_search.hpp"

namespace lcmsph {

using LatticeIndex = std::array<int, 3>;

// The offsets (i, j, k) != 0 with i^2 + j^2 + k^2 < radius^2 (radius in spacings), by k, then j, then i.
std::vector<LatticeIndex> lattice_offsets(double radius);

// Each node's neighbours within `radius` spacings, in the storage order of `nodes` when they are
// stored by k, then j, then i (as the part's are). `options.radius` is in spacings here; its
// wants_list and group are read as find_neighbours() reads them; its cell_size is not used. Two
// particles on one node: std::invalid_argument.
NeighbourLists lattice_neighbours(const std::vector<LatticeIndex>& nodes, const NeighbourSearchOptions& options);

}  // namespace lcmsph
