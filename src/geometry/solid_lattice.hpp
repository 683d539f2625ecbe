#pragma once
// The cubic lattice of a 3D part and its nodes inside the solid: where the resin particles of a part read
// from a CAD file are seeded.
#include <array>
#include <vector>

#include "common/vec3.hpp"
#include "geometry/cad_surface.hpp"

namespace lcmsph {

// node(i, j, k) = origin + ((i + 0.5) dx, (j + 0.5) dx, (k + 0.5) dx), as the 2D Lattice.
struct Lattice3 {
  Vec3 origin;
  double spacing = 0.0;
  Vec3 node(int i, int j, int k) const { return origin + spacing * Vec3{i + 0.5, j + 0.5, k + 0.5}; }
  Vec3 node(const std::array<int, 3>& n) const { return node(n[0], n[1], n[2]); }
};

// The lattice of spacing dx whose nodes keep as far as possible from the part's axis-parallel plane
// faces (their triangles, within 1e-9 dx of one coordinate), as make_lattice() does in 2D: per axis the
// phases of those planes (coordinate - lower corner, mod dx, snapped to 1e-9 dx) and the nodes in the
// middle of the largest gap between them; at phase dx/2 without such a face. So a box of whole
// spacings gets nodes half a spacing from every face. Throws std::invalid_argument unless dx > 0.
Lattice3 make_solid_lattice(const SurfaceMesh& mesh, double spacing);

// The lattice nodes inside the closed surface `mesh` (check_closed() first), ordered by k, then j, then
// i. A node is inside when a ray from it along +x crosses the surface an odd number of times (so a
// void inside the part, an insert, stays empty whatever the triangles' orientation). The rays are the
// lattice's own lines, each triangle crossed by a line is found once from its projection on the y-z
// plane, and a line through an edge or a vertex counts exactly one crossing of the triangles around
// it: the point-in-triangle test breaks ties by a fixed perturbation of the line (simulation of
// simplicity), computed per edge from its two vertices in one order, so two triangles that share an
// edge always agree on which of them the line crosses. Throws CadError when a line crosses the surface
// an odd number of times (a surface that is not closed after all), naming where.
std::vector<std::array<int, 3>> solid_nodes(const SurfaceMesh& mesh, const Lattice3& lattice, const LengthUnit& unit);

}  // namespace lcmsph
