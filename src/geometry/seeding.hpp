#pragma once
// Initial particle positions: the square lattice, the cavity nodes, the wall particles and the
// gate buffer rows. Runs once per simulation; O(nodes * boundary edges).
#include <vector>

#include "geometry/mold.hpp"
#include "common/vec2.hpp"

namespace lcmsph {

// node(i, j) = origin + ((i + 0.5) dx, (j + 0.5) dx) for any integers i, j (negative ones lie left
// of / below the origin). Everything seeded on a lattice (resin, walls, the air lattice, the
// fill-time map) takes it from make_lattice(), so that they all share one set of nodes.
struct Lattice {
  Vec2 origin;
  double spacing = 0.0;
  Vec2 node(int i, int j) const { return origin + spacing * Vec2{i + 0.5, j + 0.5}; }
};

// The lattice of spacing dx whose nodes keep as far as possible from the axis-parallel boundary
// lines, so that no node sits on an edge (where inside/outside would be decided by rounding).
// Per axis: the lines are x of vertical edges and y of horizontal edges of the outline and the
// polygon holes, plus, for axis-parallel gates and vents, their end points on the axis along them
// (where the walls stop). Their phases (coordinate - lower corner, mod dx) are snapped to a grid of
// 1e-9 dx, so rounding noise cannot matter; the nodes go in the middle of the largest gap between
// the phases, going round [0, dx). Of equal gaps the one whose middle is nearest dx/2 wins, then the
// lower middle. No axis-parallel lines on an axis: nodes at phase dx/2. origin = lower corner +
// offset, offset in [0, dx) per axis. Slanted edges, circles and gates round them do not take part.
// Consequences: an outline and holes whose axis-parallel edges all lie on multiples of dx from the
// lower corner (e.g. an axis-aligned rectangle of whole spacings) give origin = lower corner exactly,
// nodes half a spacing from every edge; the comb of case 2 (edges on whole and half millimetres,
// dx = 1 mm) gets nodes a quarter spacing from every vertical edge (x phase 0.25 dx), the best
// possible. Throws std::invalid_argument unless spacing > 0.
Lattice make_lattice(const Mold& mold, double spacing);

// All lattice nodes inside the cavity, row by row from the bottom (used for the wetted-area map and
// for virtual particles).
std::vector<Vec2> seed_cavity_nodes(const Mold& mold, const Lattice& lattice);

enum class CircleWalls {
  rings,    // concentric rings inside each circle hole that follow the curve (default)
  lattice,  // lattice nodes inside the hole within the wall band, like for polygon holes
};

// Wall particles: lattice nodes outside the cavity within `layers` spacings of a straight boundary
// edge, except those in the opening region of a gate or a vent (depth (layers + 1) spacings): those
// are openings. The band is measured in the max-norm, so that corners are filled with full squares
// of nodes and no resin can leak through a corner; it contains the Euclidean band
// (distance_to_boundary <= layers * dx). Circle holes get circle_ring_particles() by default. A
// circle hole that is a gate gets no walls at all: it is an opening, filled by
// seed_circle_gate_buffer().
// layers == 0 gives no walls; throws std::invalid_argument if layers < 0.
std::vector<Vec2> seed_wall_particles(const Mold& mold, const Lattice& lattice, int layers,
                                      CircleWalls circles = CircleWalls::rings);

// The wall particles vent `vent` gets when it closes: those seed_wall_particles leaves out of its opening
// region while it is open. `open`: the mold before it closed, `closed`: after.
std::vector<Vec2> seed_closed_vent_walls(const Mold& open, const Mold& closed, std::size_t vent, const Lattice& lattice,
                                         int layers);

// Wall particles inside a circle hole on rings of radius r_k = radius - (k + 0.5) dx, k = 0..layers-1
// (rings with r_k <= 0 are skipped), each with n_k = max(1, round(2 pi r_k / dx)) evenly spaced
// points, one fewer while two neighbours would be closer than dx / 2 (only for r_k < dx / 4, where
// n_k = 2 becomes 1); a ring of one point is put at the centre. Odd rings are turned by half a
// step so that neighbouring rings interleave. So ring points are at least dx / 2 apart (rings are
// dx apart radially), and at least dx / 2 from any point outside the circle.
std::vector<Vec2> circle_ring_particles(const Circle& hole, double dx, int layers);

// One row of gate buffer particles on the gate line (segment gates only): from + (k + 0.5) *
// row_spacing * tangent, k = 0..n-1, n = max(1, round(width / dx)), row_spacing = width / n. The caller offsets a row to
// depth d behind the gate by -d * inward_normal.
struct GateRow {
  std::vector<Vec2> points;
  double row_spacing = 0.0;
};
GateRow gate_row(const Opening& gate, double dx);

// The row that continues the walls on either side of the gate. The walls beside a gate are fitted to
// its edge (fitted_walls.hpp) and keep their particles a spacing from the buffer's last column, the
// buffer's columns spread evenly along the gate, gate_row(gate, lattice.spacing). (Columns on the
// lattice's nodes, as before the walls were fitted, would leave 1.375 dx at one end of the centre
// gate of the comb at 2 mm and 0.625 dx at the other.)
GateRow gate_row(const Opening& gate, const Lattice& lattice);

// The full inflow buffer of one gate: `layers` rows at depths (l + 0.5) dx, l = 0..layers-1,
// behind the gate line, row by row starting nearest the gate. A gate round a circle hole gets
// seed_circle_gate_buffer(gate, dx, layers) from both.
std::vector<Vec2> seed_gate_buffer(const Opening& gate, double dx, int layers);
std::vector<Vec2> seed_gate_buffer(const Opening& gate, const Lattice& lattice, int layers);  // rows of gate_row(gate, lattice)

// The inflow buffer (or ghost layer) of a gate round a circle hole: `layers` rings inside the hole
// at radii radius - (l + 0.5) dx, l = 0..layers-1, ring by ring from the gate inwards, i.e. exactly
// circle_ring_particles() of the hole (same point counts, turns and centre point; rings at radius
// <= 0 are left out). Throws std::invalid_argument for a segment gate.
std::vector<Vec2> seed_circle_gate_buffer(const Opening& gate, double dx, int layers);

// How far p lies behind the gate, outside the cavity: > 0 behind it, < 0 in front of it (in the
// cavity side). Segment: -dot(p - from, inward_normal), the distance behind the gate line; circle:
// radius - |p - centre|, the depth inside the hole.
double gate_depth(const Opening& gate, Vec2 p);

// The unit normal of the gate pointing into the cavity, at (or opposite) p: the segment's
// inward_normal, or for a circle gate the radial direction (p - centre) / |p - centre|, (1, 0) at the
// centre itself.
Vec2 gate_inward_normal(const Opening& gate, Vec2 p);

}  // namespace lcmsph
