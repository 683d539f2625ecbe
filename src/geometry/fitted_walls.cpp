#include "geometry/fitted_walls.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "geometry/polygon.hpp"

namespace lcmsph {

namespace {

// An axis-parallel edge: from + s tangent for s in [0, length], the wall on the side of `into_wall`,
// its first layer `first_depth` behind it.
struct WallEdge {
  Vec2 from, tangent, into_wall;
  double length = 0.0, first_depth = 0.0;
  double start_offset = 0.0, end_offset = 0.0;  // of the first and last particle of a layer from its ends
};

// How deep behind the edge the first lattice line on the wall's side lies, in (0, 1] spacings.
double lattice_depth(const WallEdge& edge, const Lattice& lattice) {
  const bool vertical = std::abs(edge.tangent.x) < 0.5;
  const double across = vertical ? edge.from.x : edge.from.y, origin = vertical ? lattice.origin.x : lattice.origin.y;
  const double side = vertical ? edge.into_wall.x : edge.into_wall.y;
  const double t = (across - origin) / lattice.spacing - 0.5;  // the edge's position in node indices
  const double depth = side > 0.0 ? std::ceil(t) - t : t - std::floor(t);
  return depth > 1e-9 ? depth : 1.0;
}

// The edges of a polygon in order; a slanted one is empty (its walls stay on the lattice).
std::vector<std::optional<WallEdge>> polygon_edges(const Mold& mold, const Polygon& polygon, const Lattice& lattice) {
  std::vector<std::optional<WallEdge>> edges;
  const double dx = lattice.spacing, tolerance = 1e-9 * dx;
  for (std::size_t e = 0; e < polygon.points.size(); ++e) {
    const Vec2 a = edge_start(polygon, e), b = edge_end(polygon, e);
    const bool same_x = std::abs(a.x - b.x) <= tolerance, same_y = std::abs(a.y - b.y) <= tolerance;
    if (same_x == same_y) {  // slanted (or of no length)
      edges.emplace_back();
      continue;
    }
    const double length = norm(b - a);
    const Vec2 tangent = (1.0 / length) * (b - a), normal{-tangent.y, tangent.x};
    const bool cavity_on_normal = mold.inside_cavity(0.5 * (a + b) + (1e-3 * dx) * normal);
    WallEdge edge{a, tangent, cavity_on_normal ? -1.0 * normal : normal, length, 0.0, 0.0, 0.0};
    // Half a spacing behind the edge, or as shallow as the lattice's first node if that is less (header).
    edge.first_depth = std::min(lattice_depth(edge, lattice), 0.5) * dx;
    edges.push_back(edge);
  }
  return edges;
}

// A stretch of an edge, [lo, hi] along it, and how far from its ends its first and last particles lie.
struct Part {
  double lo, hi, lo_offset, hi_offset;
};

// The stretches of the edge that gates and vents lying on it take, sorted, each with the offset the
// wall's particles beside it keep from its ends: a spacing from the gate buffer's last column
// (gate_row: half its column spacing inside the gate), half a spacing from a vent's end.
std::vector<Part> openings_on(const WallEdge& edge, const Mold& mold, double dx) {
  std::vector<Part> taken;
  const double on_line = 1e-3 * dx;
  auto add = [&](const Opening& o, double offset) {
    if (o.is_circle()) return;
    const double off_a = dot(o.from - edge.from, edge.into_wall), off_b = dot(o.to - edge.from, edge.into_wall);
    if (std::abs(off_a) > on_line || std::abs(off_b) > on_line) return;
    const double a = dot(o.from - edge.from, edge.tangent), b = dot(o.to - edge.from, edge.tangent);
    const double lo = std::max(std::min(a, b), 0.0), hi = std::min(std::max(a, b), edge.length);
    if (hi > lo) taken.push_back({lo, hi, offset, offset});
  };
  for (const Opening& o : mold.gates()) add(o, dx - 0.5 * gate_row(o, dx).row_spacing);
  for (const Opening& o : mold.vents())
    if (!o.closed) add(o, 0.5 * dx);  // a closed vent is wall
  std::sort(taken.begin(), taken.end(), [](const Part& a, const Part& b) { return a.lo < b.lo; });
  return taken;
}

// The parts of the edge between its ends and its openings.
std::vector<Part> wall_parts(const WallEdge& edge, const Mold& mold, double dx) {
  std::vector<Part> parts;
  double start = 0.0, start_offset = edge.start_offset;
  for (const Part& o : openings_on(edge, mold, dx)) {
    if (o.lo > start) parts.push_back({start, o.lo, start_offset, o.lo_offset});
    if (o.hi >= start) start = o.hi, start_offset = o.hi_offset;
  }
  if (edge.length > start) parts.push_back({start, edge.length, start_offset, edge.end_offset});
  return parts;
}

// Where an edge meets the next one at a right angle, the wall either turns round the cavity (a
// square beyond the corner joins the two edges' layers) or is itself the corner (the two edges' layers
// overlap behind it). `in` ends where `out` starts.
bool wall_turns_round_cavity(const WallEdge& in, const WallEdge& out) {
  const Vec2 diagonal = in.into_wall + out.into_wall;
  return dot(diagonal, in.tangent) > 0.0 && dot(diagonal, out.tangent) < 0.0;
}
bool wall_has_corner(const WallEdge& in, const WallEdge& out) {
  const Vec2 diagonal = in.into_wall + out.into_wall;
  return dot(diagonal, in.tangent) < 0.0 && dot(diagonal, out.tangent) > 0.0;
}

// How far from the corner an edge's first particle lies, so that the layers meet on one grid: on the
// other edge's first layer where the two layers overlap (a corner of the wall), a spacing from the
// square's where the wall turns round the cavity, else half a spacing.
double corner_offset(const WallEdge& in, const WallEdge& out, const WallEdge& other, double dx) {
  if (std::abs(dot(in.tangent, out.tangent)) > 0.5) return 0.5 * dx;  // not a right angle
  if (wall_has_corner(in, out)) return other.first_depth;
  if (wall_turns_round_cavity(in, out)) return dx - other.first_depth;
  return 0.5 * dx;
}

// Each edge's offsets at its two corners, from its neighbours in the polygon.
void set_corner_offsets(std::vector<std::optional<WallEdge>>& edges, double dx) {
  const std::size_t n = edges.size();
  for (std::size_t e = 0; e < n; ++e) {
    if (!edges[e]) continue;
    const std::optional<WallEdge>& before = edges[(e + n - 1) % n];
    const std::optional<WallEdge>& after = edges[(e + 1) % n];
    edges[e]->start_offset = before ? corner_offset(*before, *edges[e], *before, dx) : 0.5 * dx;
    edges[e]->end_offset = after ? corner_offset(*edges[e], *after, *after, dx) : 0.5 * dx;
  }
}

// A wall particle to place and how deep it lies behind the edge (or corner) it belongs to.
struct Candidate {
  Vec2 at;
  double depth;
};

// An edge's layers, first_depth + k dx behind it: along each part, particles spread evenly from its
// first (lo_offset from its start) to its last (hi_offset from its end); one in the middle of a part
// too short for two.
void add_edge_layers(const WallEdge& edge, const std::vector<Part>& parts, int layers, double dx,
                     std::vector<Candidate>& out) {
  for (int k = 0; k < layers; ++k) {
    const double depth = edge.first_depth + k * dx;
    for (const Part& part : parts) {
      const double first = part.lo + part.lo_offset, last = part.hi - part.hi_offset;
      const long intervals = std::max(0L, std::lround((last - first) / dx));
      for (long i = 0; i <= intervals; ++i) {
        const double along = intervals == 0 ? 0.5 * (first + last) : first + (last - first) * static_cast<double>(i) / static_cast<double>(intervals);
        out.push_back({edge.from + along * edge.tangent + depth * edge.into_wall, depth});
      }
    }
  }
}

// A corner where the wall turns round the cavity (the edges' layers leave a square beyond it): the
// corner point and the two edges' directions into the wall.
struct WallCorner {
  Vec2 at, first, second;
  double first_depth, second_depth;  // of the two edges' first layers
};

// The square beyond a corner: each edge's layers continued past it.
void add_corner_square(const WallCorner& c, int layers, double dx, std::vector<Candidate>& out) {
  for (int a = 0; a < layers; ++a)
    for (int b = 0; b < layers; ++b) {
      const double along_first = c.first_depth + a * dx, along_second = c.second_depth + b * dx;
      out.push_back({c.at + along_first * c.first + along_second * c.second, std::max(along_first, along_second)});
    }
}

std::vector<WallCorner> wall_corners(const Polygon& polygon, const std::vector<std::optional<WallEdge>>& edges) {
  std::vector<WallCorner> corners;
  const std::size_t n = edges.size();
  for (std::size_t e = 0; e < n; ++e) {
    const std::optional<WallEdge>& in = edges[e];
    const std::optional<WallEdge>& out = edges[(e + 1) % n];
    if (!in || !out || std::abs(dot(in->tangent, out->tangent)) > 0.5) continue;  // not a right angle
    // The square lies beyond both edges' ends: past the end of the incoming one, before the start of
    // the outgoing one. Otherwise the two layers overlap there (a corner of the wall itself).
    if (wall_turns_round_cavity(*in, *out))
      corners.push_back({edge_end(polygon, e), in->into_wall, out->into_wall, in->first_depth, out->first_depth});
  }
  return corners;
}

// Whether p lies in the region an edge's layers stand for (beside the edge, up to `band` behind it)
// or in a corner's square.
bool in_edge_band(const WallEdge& edge, Vec2 p, double band) {
  const double along = dot(p - edge.from, edge.tangent), behind = dot(p - edge.from, edge.into_wall);
  return along >= 0.0 && along <= edge.length && behind > 0.0 && behind <= band;
}

bool in_corner_square(const WallCorner& c, Vec2 p, double band) {
  const double a = dot(p - c.at, c.first), b = dot(p - c.at, c.second);
  return a > 0.0 && a <= band && b > 0.0 && b <= band;
}

// Points with none closer than `radius` to another: each is kept unless one kept before is that close.
class SpacedPoints {
 public:
  explicit SpacedPoints(double radius) : radius_(radius) {}
  bool add(Vec2 p) {
    const auto [ci, cj] = cell(p);
    for (long j = cj - 1; j <= cj + 1; ++j)
      for (long i = ci - 1; i <= ci + 1; ++i) {
        const auto found = cells_.find(key(i, j));
        if (found == cells_.end()) continue;
        for (const std::size_t k : found->second)
          if (norm(points_[k] - p) < radius_) return false;
      }
    cells_[key(ci, cj)].push_back(points_.size());
    points_.push_back(p);
    return true;
  }
  std::vector<Vec2>& points() { return points_; }

 private:
  std::pair<long, long> cell(Vec2 p) const {
    return {static_cast<long>(std::floor(p.x / radius_)), static_cast<long>(std::floor(p.y / radius_))};
  }
  static std::int64_t key(long i, long j) { return (static_cast<std::int64_t>(j) << 32) ^ static_cast<std::uint32_t>(i); }

  double radius_;
  std::vector<Vec2> points_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
};

// The lattice node a point is (to rounding) placed on, or the point itself: on a mold of whole
// spacings the fitted layers are then the lattice walls bit for bit.
Vec2 snapped_to_node(Vec2 p, const Lattice& lattice) {
  const double dx = lattice.spacing;
  const Vec2 node = lattice.node(static_cast<int>(std::lround((p.x - lattice.origin.x) / dx - 0.5)),
                                 static_cast<int>(std::lround((p.y - lattice.origin.y) / dx - 0.5)));
  return std::abs(node.x - p.x) <= 1e-6 * dx && std::abs(node.y - p.y) <= 1e-6 * dx ? node : p;
}

// Sorted as the lattice is scanned: by row, then by column; within a cell by y, then x.
void sort_in_lattice_order(std::vector<Vec2>& points, const Lattice& lattice) {
  const double dx = lattice.spacing;
  auto key = [&](Vec2 p) {
    return std::tuple{std::floor((p.y - lattice.origin.y) / dx), std::floor((p.x - lattice.origin.x) / dx), p.y, p.x};
  };
  std::sort(points.begin(), points.end(), [&](Vec2 a, Vec2 b) { return key(a) < key(b); });
}

}  // namespace

std::vector<Vec2> fit_walls_to_edges(const Mold& mold, const Lattice& lattice, int layers, double opening_depth,
                                     const std::vector<Vec2>& lattice_walls) {
  const double dx = lattice.spacing, band = layers * dx * (1.0 + 1e-9);
  std::vector<WallEdge> edges;
  std::vector<std::vector<Part>> parts;
  std::vector<WallCorner> corners;
  auto collect = [&](const Polygon& polygon) {
    std::vector<std::optional<WallEdge>> of_polygon = polygon_edges(mold, polygon, lattice);
    set_corner_offsets(of_polygon, dx);
    for (const std::optional<WallEdge>& e : of_polygon) {
      if (!e) continue;
      edges.push_back(*e);
      parts.push_back(wall_parts(*e, mold, dx));
    }
    const std::vector<WallCorner> c = wall_corners(polygon, of_polygon);
    corners.insert(corners.end(), c.begin(), c.end());
  };
  collect(mold.outline());
  for (const Polygon& hole : mold.polygon_holes()) collect(hole);

  std::vector<Candidate> candidates;
  for (std::size_t e = 0; e < edges.size(); ++e) add_edge_layers(edges[e], parts[e], layers, dx, candidates);
  for (const WallCorner& c : corners) add_corner_square(c, layers, dx, candidates);
  // Shallow ones first: where two edges' layers meet, those nearest an edge are kept.
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.depth < b.depth; });
  SpacedPoints walls(0.5 * dx);
  for (const Candidate& c : candidates) {
    const Vec2 p = c.at;
    if (mold.inside_cavity(p) || mold.gate_region(p, opening_depth) >= 0 || mold.vent_region(p, opening_depth) >= 0) continue;
    walls.add(snapped_to_node(p, lattice));
  }
  for (const Vec2& p : lattice_walls) {
    const bool fitted_there = std::any_of(edges.begin(), edges.end(), [&](const WallEdge& e) { return in_edge_band(e, p, band); }) ||
                              std::any_of(corners.begin(), corners.end(), [&](const WallCorner& c) { return in_corner_square(c, p, band); });
    if (!fitted_there) walls.add(p);
  }
  std::vector<Vec2> result = std::move(walls.points());
  sort_in_lattice_order(result, lattice);
  return result;
}

}  // namespace lcmsph
