#pragma once
// The resolution check of a 3D part: where its walls are too thin for the particle spacing.
#include <optional>
#include <vector>

#include "geometry/cad_surface.hpp"

namespace lcmsph {

struct ThinWall {
  double thickness = 0.0;  // m
  Vec3 where;              // the node it was measured through
};

// The thinnest wall through the inside `nodes` that is thinner than `minimum`, or nothing. Through a
// node within minimum / 2 of the surface: its distance d to the nearest surface point q, plus the
// distance from the node to the surface on the other side along q -> node (a ray). That is the wall's
// thickness through the node along the wall's normal, exact for a flat wall at any angle to the
// lattice; at an edge of 90 degrees or more the ray runs along the other face, so only acute edges
// count as thin. The triangles are binned in cubes of `minimum` / 2.
std::optional<ThinWall> thinnest_wall(const SurfaceMesh& mesh, const std::vector<Vec3>& nodes, double minimum);

}  // namespace lcmsph
