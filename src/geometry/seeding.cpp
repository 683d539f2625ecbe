#include "geometry/seeding.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>

#include "geometry/fitted_walls.hpp"
#include "geometry/polygon.hpp"

namespace lcmsph {

namespace {

// Index box of the lattice nodes that cover [lower - margin, upper + margin].
struct NodeRange {
  int i0, i1, j0, j1;  // inclusive
};

NodeRange node_range(const Lattice& lattice, Vec2 lower, Vec2 upper, double margin) {
  const double dx = lattice.spacing;
  auto first = [&](double lo, double origin) {
    return static_cast<int>(std::floor((lo - margin - origin) / dx - 0.5));
  };
  auto last = [&](double hi, double origin) {
    return static_cast<int>(std::ceil((hi + margin - origin) / dx - 0.5));
  };
  return {first(lower.x, lattice.origin.x), last(upper.x, lattice.origin.x),
          first(lower.y, lattice.origin.y), last(upper.y, lattice.origin.y)};
}

template <class Visit>
void for_each_node(const Lattice& lattice, const NodeRange& range, Visit visit) {
  for (int j = range.j0; j <= range.j1; ++j) {
    for (int i = range.i0; i <= range.i1; ++i) visit(lattice.node(i, j));
  }
}

bool within_max_norm_band(Vec2 p, const Polygon& polygon, double band) {
  for (std::size_t e = 0; e < polygon.points.size(); ++e) {
    if (max_norm_distance_point_segment(p, edge_start(polygon, e), edge_end(polygon, e)) <= band) {
      return true;
    }
  }
  return false;
}

bool near_straight_boundary(const Mold& mold, Vec2 p, double band) {
  if (within_max_norm_band(p, mold.outline(), band)) return true;
  return std::any_of(mold.polygon_holes().begin(), mold.polygon_holes().end(),
                     [&](const Polygon& hole) { return within_max_norm_band(p, hole, band); });
}

const Circle* circle_hole_containing(const Mold& mold, Vec2 p) {
  for (const Circle& c : mold.circle_holes()) {
    if (norm(p - c.centre) <= c.radius) return &c;
  }
  return nullptr;
}

bool is_gate_hole(const Mold& mold, std::size_t circle) {
  return std::any_of(mold.gates().begin(), mold.gates().end(),
                     [&](const Opening& g) { return g.circle_hole == static_cast<int>(circle); });
}

// Whether lattice node p (outside the cavity) is a wall particle.
bool is_wall_node(const Mold& mold, Vec2 p, double band, CircleWalls circles) {
  if (const Circle* c = circle_hole_containing(mold, p)) {
    if (circles == CircleWalls::rings) return false;  // the rings stand in for these nodes
    if (c->radius - norm(p - c->centre) <= band) return true;
  }
  return near_straight_boundary(mold, p, band);
}

// ---- lattice phase -----------------------------------------------------------------------------

// Phases (coordinate mod dx, in units of dx) are snapped to a grid of kPhaseSteps steps and held as
// integers in [0, kPhaseSteps), so that rounding noise cannot decide a tie.
constexpr long long kPhaseSteps = 1'000'000'000;

long long snapped_phase(double coordinate, double reference, double dx) {
  const double t = (coordinate - reference) / dx;
  return std::llround((t - std::floor(t)) * static_cast<double>(kPhaseSteps)) % kPhaseSteps;
}

// The phases of the axis-parallel boundary lines, one list per axis: x of vertical edges, y of
// horizontal edges (outline and polygon holes), and for axis-parallel gates and vents also their end
// points on the axis along them (where the wall band stops). Slanted edges add nothing.
struct PhaseCollector {
  Vec2 reference;
  double dx;
  std::vector<long long> x, y;

  void add_x(double c) { x.push_back(snapped_phase(c, reference.x, dx)); }
  void add_y(double c) { y.push_back(snapped_phase(c, reference.y, dx)); }
  void add_segment(Vec2 a, Vec2 b, bool with_ends) {
    const double tolerance = 1e-9 * dx;
    const bool same_x = std::abs(a.x - b.x) <= tolerance, same_y = std::abs(a.y - b.y) <= tolerance;
    if (same_x && !same_y) {  // vertical
      add_x(a.x), add_x(b.x);
      if (with_ends) add_y(a.y), add_y(b.y);
    } else if (same_y && !same_x) {  // horizontal
      add_y(a.y), add_y(b.y);
      if (with_ends) add_x(a.x), add_x(b.x);
    }
  }
  void add_polygon(const Polygon& polygon) {
    for (std::size_t e = 0; e < polygon.points.size(); ++e) {
      add_segment(edge_start(polygon, e), edge_end(polygon, e), false);
    }
  }
};

PhaseCollector boundary_phases(const Mold& mold, double dx) {
  PhaseCollector phases{mold.lower(), dx, {}, {}};
  phases.add_polygon(mold.outline());
  for (const Polygon& hole : mold.polygon_holes()) phases.add_polygon(hole);
  for (const Opening& o : mold.gates()) {
    if (!o.is_circle()) phases.add_segment(o.from, o.to, true);  // a hole gate has no end points
  }
  for (const Opening& o : mold.vents()) phases.add_segment(o.from, o.to, true);
  return phases;
}

// The node phase (in units of dx, in [0, 1)) in the middle of the largest gap between the given
// line phases, going round the circle [0, 1). Equal gaps: the one whose middle is nearest 0.5 (the
// phase of a lattice with nodes half a spacing from the reference), then the lowest middle. No
// lines: 0.5.
double node_phase_in_largest_gap(std::vector<long long> phases) {
  if (phases.empty()) return 0.5;
  std::sort(phases.begin(), phases.end());
  phases.erase(std::unique(phases.begin(), phases.end()), phases.end());
  // Middles in half steps (units of 1 / (2 kPhaseSteps)), so that they are exact integers.
  const long long turn = 2 * kPhaseSteps, half_turn = kPhaseSteps;
  auto rank = [&](long long width, long long middle) {
    return std::tuple{width, -std::llabs(middle - half_turn), -middle};
  };
  long long best_width = -1, best_middle = 0;
  for (std::size_t k = 0; k < phases.size(); ++k) {
    const long long start = phases[k];
    const long long end = k + 1 < phases.size() ? phases[k + 1] : phases.front() + kPhaseSteps;
    const long long width = end - start, middle = (start + end) % turn;
    if (rank(width, middle) > rank(best_width, best_middle)) best_width = width, best_middle = middle;
  }
  return static_cast<double>(best_middle) / static_cast<double>(turn);
}

// Origin offset in [0, dx) from the lower corner that puts the nodes at the given phase.
double origin_offset(double node_phase, double dx) {
  const double offset = node_phase - 0.5;
  return (offset < 0.0 ? offset + 1.0 : offset) * dx;
}

// ---- circle rings --------------------------------------------------------------------------------

// About one point per spacing of arc, but no two closer than dx / 2 (a chord 2 r sin(pi / n)).
long ring_point_count(double radius, double dx) {
  long n = std::max(1L, std::lround(2.0 * std::numbers::pi * radius / dx));
  while (n > 1 && 2.0 * radius * std::sin(std::numbers::pi / static_cast<double>(n)) < 0.5 * dx) --n;
  return n;
}

}  // namespace

Lattice make_lattice(const Mold& mold, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument("lattice spacing must be positive");
  const PhaseCollector phases = boundary_phases(mold, spacing);
  const Vec2 offset{origin_offset(node_phase_in_largest_gap(phases.x), spacing),
                    origin_offset(node_phase_in_largest_gap(phases.y), spacing)};
  return {mold.lower() + offset, spacing};
}

std::vector<Vec2> seed_cavity_nodes(const Mold& mold, const Lattice& lattice) {
  std::vector<Vec2> nodes;
  for_each_node(lattice, node_range(lattice, mold.lower(), mold.upper(), 0.0), [&](Vec2 p) {
    if (mold.inside_cavity(p)) nodes.push_back(p);
  });
  return nodes;
}

std::vector<Vec2> seed_closed_vent_walls(const Mold& open, const Mold& closed, std::size_t vent, const Lattice& lattice,
                                         int layers) {
  std::vector<Vec2> walls;
  const double opening_depth = layers * lattice.spacing + lattice.spacing;  // as seed_wall_particles'
  // The walls beside the vent were fitted to the edge's parts on each side of it; where the closed
  // edge's layers, spread over the whole edge, come closer than half a spacing to one of those, the
  // one already there stays.
  const std::vector<Vec2> beside = seed_wall_particles(open, lattice, layers);
  const double too_close = 0.25 * lattice.spacing * lattice.spacing;
  for (const Vec2& p : seed_wall_particles(closed, lattice, layers)) {
    if (open.vent_region(p, opening_depth) != static_cast<int>(vent)) continue;
    const bool taken = std::any_of(beside.begin(), beside.end(), [&](const Vec2& q) {
      const Vec2 d = p - q;
      return d.x * d.x + d.y * d.y < too_close;
    });
    if (!taken) walls.push_back(p);
  }
  return walls;
}

std::vector<Vec2> seed_wall_particles(const Mold& mold, const Lattice& lattice, int layers,
                                      CircleWalls circles) {
  if (layers < 0) throw std::invalid_argument("wall layers must not be negative");
  std::vector<Vec2> walls;
  if (layers == 0) return walls;
  const double dx = lattice.spacing;
  // A hair of slack so that a node exactly layers * dx away is not lost to rounding.
  const double band = layers * dx * (1.0 + 1e-9);
  // One row deeper than the buffer, so no wall node sits right behind the last buffer row.
  const double opening_depth = layers * dx + dx;
  for_each_node(lattice, node_range(lattice, mold.lower(), mold.upper(), band + dx), [&](Vec2 p) {
    if (mold.inside_cavity(p) || !is_wall_node(mold, p, band, circles)) return;
    if (mold.gate_region(p, opening_depth) >= 0 || mold.vent_region(p, opening_depth) >= 0) return;
    walls.push_back(p);
  });
  walls = fit_walls_to_edges(mold, lattice, layers, opening_depth, walls);
  if (circles == CircleWalls::rings) {
    for (std::size_t k = 0; k < mold.circle_holes().size(); ++k) {
      if (is_gate_hole(mold, k)) continue;  // an opening: its rings are the gate's buffer
      const std::vector<Vec2> ring = circle_ring_particles(mold.circle_holes()[k], dx, layers);
      walls.insert(walls.end(), ring.begin(), ring.end());
    }
  }
  return walls;
}

std::vector<Vec2> circle_ring_particles(const Circle& hole, double dx, int layers) {
  std::vector<Vec2> points;
  for (int k = 0; k < layers; ++k) {
    const double radius = hole.radius - (k + 0.5) * dx;
    if (radius <= 0.0) break;
    const long n = ring_point_count(radius, dx);
    if (n == 1) {
      points.push_back(hole.centre);
      continue;
    }
    const double step = 2.0 * std::numbers::pi / static_cast<double>(n);
    const double turn = (k % 2 == 1) ? 0.5 : 0.0;
    for (long m = 0; m < n; ++m) {
      const double angle = (static_cast<double>(m) + turn) * step;
      points.push_back(hole.centre + radius * Vec2{std::cos(angle), std::sin(angle)});
    }
  }
  return points;
}

GateRow gate_row(const Opening& gate, double dx) {
  const long n = std::max(1L, std::lround(gate.width / dx));
  GateRow row;
  row.row_spacing = gate.width / static_cast<double>(n);
  row.points.reserve(static_cast<std::size_t>(n));
  for (long k = 0; k < n; ++k) {
    row.points.push_back(gate.from + ((static_cast<double>(k) + 0.5) * row.row_spacing) * gate.tangent);
  }
  return row;
}

GateRow gate_row(const Opening& gate, const Lattice& lattice) { return gate_row(gate, lattice.spacing); }

namespace {

std::vector<Vec2> buffer_rows(const Opening& gate, const GateRow& row, double dx, int layers) {
  std::vector<Vec2> points;
  points.reserve(row.points.size() * static_cast<std::size_t>(std::max(layers, 0)));
  for (int l = 0; l < layers; ++l) {
    const Vec2 offset = -((l + 0.5) * dx) * gate.inward_normal;
    for (const Vec2 p : row.points) points.push_back(p + offset);
  }
  return points;
}

}  // namespace

std::vector<Vec2> seed_gate_buffer(const Opening& gate, double dx, int layers) {
  if (gate.is_circle()) return seed_circle_gate_buffer(gate, dx, layers);
  return buffer_rows(gate, gate_row(gate, dx), dx, layers);
}

std::vector<Vec2> seed_gate_buffer(const Opening& gate, const Lattice& lattice, int layers) {
  if (gate.is_circle()) return seed_circle_gate_buffer(gate, lattice.spacing, layers);
  return buffer_rows(gate, gate_row(gate, lattice), lattice.spacing, layers);
}

std::vector<Vec2> seed_circle_gate_buffer(const Opening& gate, double dx, int layers) {
  if (!gate.is_circle()) {
    throw std::invalid_argument("seed_circle_gate_buffer: gate '" + gate.name + "' is a segment");
  }
  // The same rings as the walls of a circle hole that is no gate: the buffer then stands where the
  // wall would, and the lattice nodes of the cavity around it see the same neighbourhood.
  return circle_ring_particles(Circle{gate.centre, gate.radius, gate.name}, dx, layers);
}

double gate_depth(const Opening& gate, Vec2 p) {
  if (gate.is_circle()) return gate.radius - norm(p - gate.centre);
  return -dot(p - gate.from, gate.inward_normal);
}

Vec2 gate_inward_normal(const Opening& gate, Vec2 p) {
  if (!gate.is_circle()) return gate.inward_normal;
  const Vec2 r = p - gate.centre;
  const double length = norm(r);
  // At the centre every direction is as good; a fixed one keeps the result deterministic.
  return length > 0.0 ? (1.0 / length) * r : Vec2{1.0, 0.0};
}

}  // namespace lcmsph
