#pragma once
// Whether the triangles of a part bound a solid: what the inside test (solid_lattice.hpp) needs.
#include "geometry/cad_surface.hpp"

namespace lcmsph {

// Makes one vertex of the vertices at exactly the same position (an STL file repeats every vertex in
// each of its triangles) and drops the triangles that then have a repeated vertex (zero area).
void weld_vertices(SurfaceMesh& mesh);

// Throws CadError unless every edge of the (welded) surface belongs to exactly two triangles: an edge of
// one triangle only is the rim of a gap (an open shell), an edge of three or more is non-manifold (faces
// that touch along a line, or a face inside the solid). The message counts them and gives the middle of
// the first in `unit`.
void check_closed(const SurfaceMesh& mesh, const LengthUnit& unit);

}  // namespace lcmsph
