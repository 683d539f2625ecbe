#include "geometry/mold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "geometry/polygon.hpp"

namespace lcmsph {

namespace {

Vec2 left_perpendicular(Vec2 v) { return {-v.y, v.x}; }

double polygon_boundary_distance(Vec2 p, const Polygon& polygon) {
  return closest_point_on_boundary(p, polygon).distance;
}

double circle_boundary_distance(Vec2 p, const Circle& circle) {
  return std::abs(norm(p - circle.centre) - circle.radius);
}

}  // namespace

Mold::Mold(const MoldGeometry& geometry, const std::vector<GateSpec>& gates,
           const std::vector<VentSpec>& vents)
    : outline_(remove_repeated_points(geometry.outline)), circle_holes_(geometry.circle_holes) {
  if (count_distinct_points(outline_) < 3) {
    throw std::invalid_argument("mold outline needs at least 3 distinct points");
  }
  for (const Polygon& hole : geometry.polygon_holes) {
    polygon_holes_.push_back(remove_repeated_points(hole));
  }
  lower_ = bounding_lower(outline_);
  upper_ = bounding_upper(outline_);
  for (const GateSpec& g : gates) {
    gates_.push_back(g.hole >= 0 ? make_hole_opening(g.name, g.hole) : make_opening(g.name, g.from, g.to));
  }
  for (const VentSpec& v : vents) vents_.push_back(make_opening(v.name, v.from, v.to));
}

Opening Mold::make_opening(const std::string& name, Vec2 from, Vec2 to) const {
  const double width = norm(to - from);
  if (!(width > 0.0)) throw std::invalid_argument("opening '" + name + "' has zero length");
  const Vec2 tangent = (1.0 / width) * (to - from);
  // Either perpendicular of the tangent could be "inward"; the outline edge the opening sits on
  // decides, which works for both outline orientations and both from/to orders.
  Vec2 normal = left_perpendicular(tangent);
  if (dot(normal, outline_inward_normal_near(from, to)) < 0.0) normal = -1.0 * normal;
  return {name, from, to, tangent, normal, width};
}

// The whole boundary of circle hole `hole`. from = to is one point on the circle so that code that
// only looks at segments sees a zero-length one there, never garbage; tangent and normal stay zero.
Opening Mold::make_hole_opening(const std::string& name, int hole) const {
  if (hole >= static_cast<int>(circle_holes_.size())) {
    throw std::invalid_argument("gate '" + name + "' names circle hole " + std::to_string(hole) +
                                ", which does not exist");
  }
  const Circle& c = circle_holes_[static_cast<std::size_t>(hole)];
  Opening o;
  o.name = name;
  o.from = o.to = c.centre + Vec2{c.radius, 0.0};
  o.width = 2.0 * std::numbers::pi * c.radius;
  o.circle_hole = hole;
  o.centre = c.centre;
  o.radius = c.radius;
  return o;
}

// Inward unit normal of the outline edge closest to the segment [from, to] (the edge it lies on
// when the geometry is valid). The interior of a counter-clockwise outline is left of its edges.
Vec2 Mold::outline_inward_normal_near(Vec2 from, Vec2 to) const {
  std::size_t best_edge = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < outline_.points.size(); ++i) {
    const Vec2 a = edge_start(outline_, i), b = edge_end(outline_, i);
    const double d = std::max(distance_point_segment(from, a, b), distance_point_segment(to, a, b));
    if (d < best_distance) best_distance = d, best_edge = i;
  }
  const Vec2 edge = edge_end(outline_, best_edge) - edge_start(outline_, best_edge);
  const double orientation = signed_area(outline_) >= 0.0 ? 1.0 : -1.0;
  return (orientation / norm(edge)) * left_perpendicular(edge);
}

bool Mold::inside_any_hole(Vec2 p) const {
  for (const Polygon& hole : polygon_holes_) {
    if (point_in_polygon(p, hole)) return true;
  }
  for (const Circle& c : circle_holes_) {
    if (norm(p - c.centre) <= c.radius) return true;
  }
  return false;
}

bool Mold::inside_cavity(Vec2 p) const {
  return point_in_polygon(p, outline_) && !inside_any_hole(p);
}

double Mold::cavity_area() const {
  double area = std::abs(signed_area(outline_));
  for (const Polygon& hole : polygon_holes_) area -= std::abs(signed_area(hole));
  for (const Circle& c : circle_holes_) area -= std::numbers::pi * c.radius * c.radius;
  return area;
}

double Mold::distance_to_boundary(Vec2 p) const {
  double d = polygon_boundary_distance(p, outline_);
  for (const Polygon& hole : polygon_holes_) d = std::min(d, polygon_boundary_distance(p, hole));
  for (const Circle& c : circle_holes_) d = std::min(d, circle_boundary_distance(p, c));
  return d;
}

int Mold::region_of(const std::vector<Opening>& openings, Vec2 p, double depth) const {
  // Cheap strip tests first; the point-in-cavity test runs only for candidates.
  for (std::size_t i = 0; i < openings.size(); ++i) {
    const Opening& o = openings[i];
    if (o.closed) continue;
    if (o.is_circle()) {
      // Inside the hole (outside the cavity by construction), within `depth` of its boundary.
      const double behind = o.radius - norm(p - o.centre);
      if (behind >= 0.0 && behind <= depth) return static_cast<int>(i);
      continue;
    }
    const double along = dot(p - o.from, o.tangent);
    const double behind = -dot(p - o.from, o.inward_normal);
    if (along < 0.0 || along > o.width || behind < 0.0 || behind > depth) continue;
    if (!inside_cavity(p)) return static_cast<int>(i);
  }
  return -1;
}

int Mold::gate_region(Vec2 p, double depth) const { return region_of(gates_, p, depth); }
int Mold::vent_region(Vec2 p, double depth) const { return region_of(vents_, p, depth); }

double Mold::max_flow_length() const {
  if (gates_.empty()) return norm(upper_ - lower_);
  // Far points of the cavity: every polygon vertex, and for a circle the point opposite the
  // gate, at (distance to centre + radius), which is exact for a segment and for a circle gate (the
  // distance to a circle gate is |q - centre| - radius, convex, so its maximum on a polygon is at a
  // vertex too).
  double longest = 0.0;
  for (const Opening& g : gates_) {
    auto reach = [&](Vec2 q) {
      return g.is_circle() ? std::max(0.0, norm(q - g.centre) - g.radius)
                           : distance_point_segment(q, g.from, g.to);
    };
    for (const Vec2 q : outline_.points) longest = std::max(longest, reach(q));
    for (const Polygon& hole : polygon_holes_) {
      for (const Vec2 q : hole.points) longest = std::max(longest, reach(q));
    }
    for (std::size_t k = 0; k < circle_holes_.size(); ++k) {
      if (static_cast<int>(k) == g.circle_hole) continue;  // the gate itself: no way to go
      const Circle& c = circle_holes_[k];
      longest = std::max(longest, reach(c.centre) + c.radius);
    }
  }
  return longest;
}

}  // namespace lcmsph
