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

// For each triangle t and each of its edges e, (t[e], t[e + 1]): the other triangle on that edge. For a
// closed surface (check_closed() first).
std::vector<std::array<std::uint32_t, 3>> edge_neighbours(const SurfaceMesh& mesh);

// Turns the triangles of a closed surface (check_closed() first) so that their normals, (b - a) x (c - a),
// point out of the part: out of the solid on its outer surface and into a void inside it. Each connected
// piece is made consistent across its edges, then turned by the sign of its volume and by how many other
// pieces enclose it. Throws CadError for a piece that cannot be oriented (no solid's surface).
void orient_outward(SurfaceMesh& mesh, const LengthUnit& unit);

}  // namespace lcmsph
