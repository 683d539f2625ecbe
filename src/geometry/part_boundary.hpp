#pragma once
// The boundary particles of a 3D part: the lattice nodes outside it within the kernel's support, each a
// wall or the buffer of the gate or the ambient air of the vent that its nearest surface point lies on,
// and the buffers of the ports cut out of it.
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/part_openings.hpp"
#include "geometry/part_seeding.hpp"

namespace lcmsph {

struct BoundaryNode {
  std::array<int, 3> node;  // lattice index
  std::int32_t opening;     // index into PartOpenings::all() (a gate's buffer, a vent's ambient); -1: a wall
  double depth;             // m, from the part's surface (a port's buffer: from its sphere)
  Vec3 inward;              // unit, from the node towards the part (a port's: out of its centre)
};

// The nodes outside the part within `layers` spacings of its surface (Euclidean), by k, then j, then i;
// then the cavity nodes within a port's sphere and `layers` spacings of its surface, which leave
// part.nodes (a port is a hole in the part), in the ports' order. `part.surface` oriented outward.
std::vector<BoundaryNode> seed_part_boundary(SeededPart& part, const PartOpenings& openings, int layers);

}  // namespace lcmsph
