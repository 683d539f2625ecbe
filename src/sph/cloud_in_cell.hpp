#pragma once
// Cloud-in-cell (bilinear) deposit of the resin volume on a square node grid: the resin's occupancy of
// each node's cell, shared by the virtual-air lattice (CSF) and the fill-time map.
#include <vector>

#include "common/vec2.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

struct NodeGrid {          // nodes at origin + ((i + 0.5) dx, (j + 0.5) dx), 0 <= i < nx, 0 <= j < ny
  Vec2 origin;
  double spacing = 0.0;
  long nx = 0, ny = 0;
  std::size_t index(long i, long j) const { return static_cast<std::size_t>(j * nx + i); }
};

// Resin volume m/rho of every resin particle spread on its four surrounding nodes with bilinear
// weights, in units of the cell volume dx^2 (a particle on a node at rest density gives that node 1).
// Index with grid.index(i, j); deposits that fall off the grid are dropped. `with_gate_buffers`: the
// gate buffers' particles count too (resin about to enter, so the nodes at a gate are never empty).
std::vector<double> resin_occupancy(const Particles& particles, const NodeGrid& grid, bool with_gate_buffers = false);

}  // namespace lcmsph
