#pragma once
// The mold cavity as the solver and the seeding see it: an outline minus holes, with gates (resin
// in) and vents (air and resin out) as segments on the outline, and gates round whole circle holes.
// Built from the validated case; run check_geometry() on the raw case data first to turn mistakes
// into readable messages.
#include <string>
#include <vector>

#include "case/case.hpp"
#include "common/vec2.hpp"

namespace lcmsph {

struct Opening {            // a gate or a vent: a segment on the cavity boundary, or a gate round a hole
  std::string name;
  Vec2 from, to;
  Vec2 tangent;             // unit, from -> to
  Vec2 inward_normal;       // unit, pointing into the cavity
  double width = 0.0;       // |to - from|; for a hole gate the circumference 2 pi r
  // Gates only: >= 0 when the gate is the whole boundary of circle hole `circle_hole` (a central
  // injection port). Then centre and radius describe it and from/to/tangent/inward_normal are unused
  // (the inward normal at a boundary point q is (q - centre) / radius; gate_inward_normal() and
  // gate_depth() of seeding.hpp handle both kinds). Mold sets from = to = centre + (radius, 0) and
  // leaves tangent and inward_normal zero.
  int circle_hole = -1;
  Vec2 centre{0.0, 0.0};
  double radius = 0.0;
  // Vents only: clamped shut (Mold::close_vent). A closed vent is wall: it has no opening region, and
  // the code that walks the vents skips it.
  bool closed = false;
  bool is_circle() const { return circle_hole >= 0; }
};

class Mold {                // immutable after construction, but for vents that close
 public:
  // Throws std::invalid_argument when the outline has fewer than 3 distinct points, an opening
  // has zero length or a gate names a circle hole that does not exist (nothing sensible can be
  // built); other mistakes are check_geometry()'s job.
  Mold(const MoldGeometry& geometry, const std::vector<GateSpec>& gates,
       const std::vector<VentSpec>& vents);

  bool inside_cavity(Vec2 p) const;           // inside the outline and outside every hole
  double cavity_area() const;                 // exact: polygon area minus holes (circles: pi r^2)
  double distance_to_boundary(Vec2 p) const;  // Euclidean, to outline and hole boundaries (circles exact)

  const std::vector<Opening>& gates() const { return gates_; }
  const std::vector<Opening>& vents() const { return vents_; }

  // Index of the gate/vent whose opening region contains p, or -1. The region of an opening is the
  // strip behind it: p outside the cavity, its projection on the segment inside the segment, and at
  // most `depth` behind the segment line (measured against the inward normal). For a gate round a
  // circle hole: p inside that hole, at most `depth` from its boundary.
  int gate_region(Vec2 p, double depth) const;
  int vent_region(Vec2 p, double depth) const;  // open vents only

  // Vent `vent` (the case's order) is a wall from now on; its index stays.
  void close_vent(std::size_t vent) { vents_.at(vent).closed = true; }

  Vec2 lower() const { return lower_; }       // bounding box of the outline
  Vec2 upper() const { return upper_; }

  // Longest distance resin may have to travel: the max over gates (segments, or the circle of a hole
  // gate) and over outline vertices, polygon-hole vertices and the far points of the other circle
  // holes of the gate-to-point distance. Used for the sound speed, so it errs on the long side.
  // Bounding-box diagonal when there is no gate.
  double max_flow_length() const;

  // The boundary as stored (repeated consecutive points removed), for seeding and output.
  const Polygon& outline() const { return outline_; }
  const std::vector<Polygon>& polygon_holes() const { return polygon_holes_; }
  const std::vector<Circle>& circle_holes() const { return circle_holes_; }

 private:
  Opening make_opening(const std::string& name, Vec2 from, Vec2 to) const;
  Opening make_hole_opening(const std::string& name, int hole) const;
  Vec2 outline_inward_normal_near(Vec2 from, Vec2 to) const;
  bool inside_any_hole(Vec2 p) const;
  int region_of(const std::vector<Opening>& openings, Vec2 p, double depth) const;

  Polygon outline_;
  std::vector<Polygon> polygon_holes_;
  std::vector<Circle> circle_holes_;
  std::vector<Opening> gates_;
  std::vector<Opening> vents_;
  Vec2 lower_, upper_;
};

// Geometry-level validation: human messages, empty if fine. Checks: outline with fewer than 3
// distinct points, zero area, self-intersecting (names the two edges); holes outside the outline,
// crossing it or each other; gates/vents of zero length, not on one straight outline edge (both end
// points within 1e-9 + 1e-6 * size of it), overlapping each other; spacing too coarse for the
// geometry (gate narrower than 2 spacings, vent narrower than 1, hole radius below 1 spacing,
// cavity area below 10 spacing^2). Gates round a circle hole: the hole exists and is the gate of no
// other gate, and its radius is at least 2 spacings (the segment checks do not apply to them).
struct GeometryProblem {
  // The case key at fault: "mold.outline"; "mold.hole" (the message names "circle hole i" or
  // "polygon hole i", counted separately, with its centre or first point); "gate.<name>",
  // "vent.<name>"; "sph.spacing".
  std::string key;
  std::string message;
};
std::vector<GeometryProblem> check_geometry(const MoldGeometry& geometry,
                                            const std::vector<GateSpec>& gates,
                                            const std::vector<VentSpec>& vents, double spacing);

}  // namespace lcmsph
