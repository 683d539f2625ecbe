#pragma once
// Wall layers fitted to the axis-parallel edges of the mold (outline and polygon holes).
//
// The particle lattice has one phase per axis, and seed_wall_particles takes its walls from the
// lattice nodes outside the cavity. Where the edges of a mold fall at several phases (the comb of case
// 2 at 2 mm: at 0, 1/4, 1/2 and 3/4 of a spacing along x), no phase keeps every edge's first wall node
// half a spacing behind it: some edge gets its first wall layer 7/8 of a spacing deep. The resin comes
// to rest about a spacing from the wall particles and is pushed closer still where the flow turns
// round a corner, so behind such an edge it slides along 0.3 dx inside the mold's wall (case 2, three
// gates at 2 mm: a particle 0.57 dx from the wall layer, 0.27 dx beyond the face of the tooth between
// branches 3 and 4, removed as leaked). The walls then stand not where the mold is, by up to 3/8 of a
// spacing either way.
//
// Here each axis-parallel edge gets its own layers, first_depth + k dx behind it for k = 0 .. layers - 1,
// first_depth half a spacing (as the rings of a circle hole and the rows of a gate buffer lie), or the
// lattice's first node's depth where that is less: moving a shallower layer back to half a spacing let
// resin through there instead (case 2, three gates at 2 mm: pressed to 0.37 dx of a wall particle
// between the gates, a particle went 0.25 dx past the top edge, whose lattice layer is 0.25 dx deep).
// Along each part of an edge (between its ends and its openings) a layer's particles are spread evenly
// from its first to its last, whose distances from the part's ends make the layers of neighbouring
// edges meet on one grid: at a corner of the wall itself (the tooth's top corners) the other edge's
// first-layer depth, so both edges' layers cross at the same points; where the wall turns round a
// right-angled corner of the cavity, a spacing from the square of layers x layers particles that fills
// the corner beyond it (at the two edges' layer depths); a spacing from a gate buffer's last column;
// half a spacing from a vent or a slanted edge. On a mold of whole spacings on the lattice's phase
// these are the lattice nodes exactly. Where layers overlap (a corner of the wall, a wall thinner than
// two bands) the shallower are placed first and a particle closer than dx/2 to one already placed is
// left out. The lattice walls of the other edges (slanted ones) stay as they are, less those closer
// than dx/2 to a fitted particle.
#include <vector>

#include "common/vec2.hpp"
#include "geometry/mold.hpp"
#include "geometry/seeding.hpp"

namespace lcmsph {

// The walls of `lattice_walls` (lattice nodes of the wall band, openings already left out) with those
// behind axis-parallel edges replaced by fitted layers, in the lattice's row order (bottom row first,
// then by x): on a mold whose axis-parallel edges lie half a spacing from the lattice nodes the result
// is `lattice_walls`, node for node. No particle is put in the cavity or within `opening_depth` behind
// a gate or a vent.
std::vector<Vec2> fit_walls_to_edges(const Mold& mold, const Lattice& lattice, int layers, double opening_depth,
                                     const std::vector<Vec2>& lattice_walls);

}  // namespace lcmsph
