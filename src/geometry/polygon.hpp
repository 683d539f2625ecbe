#pragma once
// Plane-geometry primitives on simple polygons: the building blocks of the mold (mold.hpp) and of the
// particle seeding (seeding.hpp). A polygon is closed implicitly (edge i runs from points[i] to
// points[(i + 1) % n]) and may have either orientation.
#include <cstddef>
#include <optional>
#include <vector>

#include "case/case.hpp"
#include "common/vec2.hpp"

namespace lcmsph {

// Shoelace formula: positive for a counter-clockwise polygon, negative for a clockwise one.
double signed_area(const Polygon& polygon);

// Even-odd (crossing number) rule, so it is correct for concave polygons. Points exactly on an
// edge may go either way; callers that care use a distance test instead.
bool point_in_polygon(Vec2 p, const Polygon& polygon);

// Closest point of the closed segment [a, b] to p (a when the segment has zero length).
Vec2 closest_point_on_segment(Vec2 p, Vec2 a, Vec2 b);
double distance_point_segment(Vec2 p, Vec2 a, Vec2 b);

// Distance from p to the segment in the max-norm, min over q in [a, b] of max(|p.x - q.x|, |p.y - q.y|).
// The particle lattice is square, so this is the metric in which a band of wall layers has full
// square corners.
double max_norm_distance_point_segment(Vec2 p, Vec2 a, Vec2 b);

struct BoundaryPoint {
  Vec2 point;            // closest point on the polygon boundary
  double distance = 0.0; // |p - point|
  std::size_t edge = 0;  // index of the edge it lies on
};
// Closest point on the boundary of a polygon with at least one point.
BoundaryPoint closest_point_on_boundary(Vec2 p, const Polygon& polygon);

// Closed segments [a, b] and [c, d] share at least one point (touching and collinear overlap count).
bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

struct EdgePair {
  std::size_t first = 0;   // first < second
  std::size_t second = 0;
};
// The first pair of edges that makes the polygon non-simple: two non-adjacent edges that touch or
// cross, or two adjacent edges that fold back onto each other. Repeated consecutive points are an
// error of their own (count_distinct_points), so call remove_repeated_points() first.
std::optional<EdgePair> find_self_intersection(const Polygon& polygon);

// Drops points equal to their predecessor (including the last one repeating the first, a common
// way to write a closed ring), so that every edge has non-zero length.
Polygon remove_repeated_points(const Polygon& polygon);
std::size_t count_distinct_points(const Polygon& polygon);

// Axis-aligned bounding box; both are {0, 0} for an empty polygon.
Vec2 bounding_lower(const Polygon& polygon);
Vec2 bounding_upper(const Polygon& polygon);

// Edge i of the polygon, as its end points.
inline Vec2 edge_start(const Polygon& polygon, std::size_t i) { return polygon.points[i]; }
inline Vec2 edge_end(const Polygon& polygon, std::size_t i) {
  return polygon.points[(i + 1) % polygon.points.size()];
}

}  // namespace lcmsph
