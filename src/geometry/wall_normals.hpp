#pragma once
#include <vector>

#include "geometry/mold.hpp"

namespace lcmsph {
// Unit normal of the mold boundary nearest to a wall particle, pointing from the cavity into the wall
// (at a corner, along the diagonal from the corner). The wall extrapolation uses it to keep only the
// tangential part of the Darcy pressure gradient.
std::vector<Vec2> wall_normals(const Mold& mold, const std::vector<Vec2>& wall_positions);
}  // namespace lcmsph
