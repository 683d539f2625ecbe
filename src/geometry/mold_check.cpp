// check_geometry(): turns mistakes in the mold description into messages naming the case key at
// fault, before a Mold is built. Kept apart from mold.cpp because it is long and runs only once.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/mold.hpp"
#include "geometry/polygon.hpp"

namespace lcmsph {

namespace {

std::string point_text(Vec2 p) { return fmt::format("({:g}, {:g})", p.x, p.y); }

std::string edge_text(const Polygon& polygon, std::size_t i) {
  return fmt::format("edge {} {} -> {}", i, point_text(edge_start(polygon, i)),
                     point_text(edge_end(polygon, i)));
}

// Circles and polygons come from one [[mold.hole]] array in the case file but are stored apart, so
// the key is the array and the message says which hole ("circle hole 1", with its centre).
constexpr const char* kHoleKey = "mold.hole";

// Smallest distance between the boundaries of two polygons (0 when they touch or cross).
double boundary_gap(const Polygon& a, const Polygon& b) {
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    for (std::size_t j = 0; j < b.points.size(); ++j) {
      const Vec2 a0 = edge_start(a, i), a1 = edge_end(a, i);
      const Vec2 b0 = edge_start(b, j), b1 = edge_end(b, j);
      if (segments_intersect(a0, a1, b0, b1)) return 0.0;
      gap = std::min({gap, distance_point_segment(a0, b0, b1), distance_point_segment(b0, a0, a1)});
    }
  }
  return gap;
}

double boundary_distance(Vec2 p, const Polygon& polygon) {
  return closest_point_on_boundary(p, polygon).distance;
}

// A gate or a vent, with the key used in messages.
struct OpeningInput {
  std::string key;
  std::string label;  // "gate 'inlet'"
  Vec2 from, to;
  bool is_gate = false;
  int circle_hole = -1;  // >= 0: a gate round the whole of this circle hole (from, to unused)
};

class GeometryChecker {
 public:
  GeometryChecker(const MoldGeometry& geometry, std::vector<OpeningInput> openings, double spacing)
      : outline_(remove_repeated_points(geometry.outline)),
        circles_(geometry.circle_holes),
        openings_(std::move(openings)),
        spacing_(spacing) {
    for (const Polygon& hole : geometry.polygon_holes) {
      polygons_.push_back(remove_repeated_points(hole));
    }
    size_ = norm(bounding_upper(outline_) - bounding_lower(outline_));
    tol_ = 1e-9 + 1e-6 * size_;
  }

  std::vector<GeometryProblem> run() {
    // Everything else is measured against the outline: stop if there is none to speak of.
    if (!check_simple_polygon("mold.outline", "the outline", outline_)) return problems_;
    check_polygon_holes();
    check_circle_holes();
    check_hole_pairs();
    check_openings();
    check_spacing();
    return problems_;
  }

 private:
  void add(std::string key, std::string message) {
    problems_.push_back({std::move(key), std::move(message)});
  }

  std::string polygon_hole_text(std::size_t i) const {
    const auto& pts = polygons_[i].points;
    return pts.empty() ? fmt::format("polygon hole {}", i)
                       : fmt::format("polygon hole {} (first point {})", i, point_text(pts.front()));
  }

  std::string circle_hole_text(std::size_t i) const {
    const std::string name = circles_[i].name.empty() ? "" : fmt::format(" '{}'", circles_[i].name);
    return fmt::format("circle hole {}{} (centre {}, radius {:g})", i, name, point_text(circles_[i].centre),
                       circles_[i].radius);
  }

  // Enough distinct points, non-zero area, no self-intersection. False when the polygon is too
  // broken for the checks that use it.
  bool check_simple_polygon(const std::string& key, const std::string& what, const Polygon& p) {
    const std::size_t distinct = count_distinct_points(p);
    if (distinct < 3) {
      add(key, fmt::format("{} has {} distinct point(s); a polygon needs at least 3", what, distinct));
      return false;
    }
    // Collinear points first: they also "fold back", but "no area" is the better message.
    if (all_collinear(p)) {
      add(key, fmt::format("{} encloses no area (its points are collinear)", what));
      return false;
    }
    if (const auto pair = find_self_intersection(p)) {
      add(key, fmt::format("{} intersects itself: {} and {} cross or touch (edge i runs from point "
                           "i to point i+1; the polygon must be simple)",
                           what, edge_text(p, pair->first), edge_text(p, pair->second)));
      return false;
    }
    if (std::abs(signed_area(p)) <= tol_ * size_) {
      add(key, fmt::format("{} encloses no area", what));
      return false;
    }
    return true;
  }

  void check_polygon_holes() {
    polygon_ok_.assign(polygons_.size(), false);
    for (std::size_t i = 0; i < polygons_.size(); ++i) {
      const std::string what = polygon_hole_text(i);
      if (!check_simple_polygon(kHoleKey, what, polygons_[i])) continue;
      if (boundary_gap(polygons_[i], outline_) <= tol_) {
        add(kHoleKey, fmt::format("{} crosses or touches the mold outline", what));
      } else if (!point_in_polygon(polygons_[i].points.front(), outline_)) {
        add(kHoleKey, fmt::format("{} lies outside the mold outline", what));
      } else {
        polygon_ok_[i] = true;
      }
    }
  }

  void check_circle_holes() {
    circle_ok_.assign(circles_.size(), false);
    for (std::size_t i = 0; i < circles_.size(); ++i) {
      const Circle& c = circles_[i];
      const std::string what = circle_hole_text(i);
      if (!(c.radius > 0.0)) {
        add(kHoleKey, fmt::format("{}: the radius must be positive", what));
      } else if (boundary_distance(c.centre, outline_) <= c.radius + tol_) {
        add(kHoleKey, fmt::format("{} crosses or touches the mold outline", what));
      } else if (!point_in_polygon(c.centre, outline_)) {
        add(kHoleKey, fmt::format("{} lies outside the mold outline", what));
      } else {
        circle_ok_[i] = true;
      }
    }
  }

  // Only holes that passed their own checks are compared, so one bad hole gives one message.
  void check_hole_pairs() {
    for (std::size_t i = 0; i < polygons_.size(); ++i) {
      for (std::size_t j = i + 1; j < polygons_.size(); ++j) {
        if (polygon_ok_[i] && polygon_ok_[j] && polygons_overlap(polygons_[i], polygons_[j])) {
          add(kHoleKey, fmt::format("{} overlaps {}", polygon_hole_text(j), polygon_hole_text(i)));
        }
      }
    }
    for (std::size_t i = 0; i < circles_.size(); ++i) {
      for (std::size_t j = i + 1; j < circles_.size(); ++j) {
        const Circle &a = circles_[i], &b = circles_[j];
        if (circle_ok_[i] && circle_ok_[j] && norm(a.centre - b.centre) <= a.radius + b.radius + tol_) {
          add(kHoleKey, fmt::format("{} overlaps {}", circle_hole_text(j), circle_hole_text(i)));
        }
      }
    }
    for (std::size_t i = 0; i < circles_.size(); ++i) {
      for (std::size_t j = 0; j < polygons_.size(); ++j) {
        if (circle_ok_[i] && polygon_ok_[j] && circle_overlaps_polygon(circles_[i], polygons_[j])) {
          add(kHoleKey, fmt::format("{} overlaps {}", circle_hole_text(i), polygon_hole_text(j)));
        }
      }
    }
  }

  // All points within the tolerance of the line through the first point and the one farthest from it.
  bool all_collinear(const Polygon& p) const {
    const Vec2 origin = p.points.front();
    Vec2 far = origin;
    for (const Vec2 q : p.points) {
      if (norm(q - origin) > norm(far - origin)) far = q;
    }
    const Vec2 direction = (1.0 / norm(far - origin)) * (far - origin);
    return std::all_of(p.points.begin(), p.points.end(), [&](Vec2 q) {
      return std::abs(cross(direction, q - origin)) <= tol_;
    });
  }

  bool polygons_overlap(const Polygon& a, const Polygon& b) const {
    return boundary_gap(a, b) <= tol_ || point_in_polygon(a.points.front(), b) ||
           point_in_polygon(b.points.front(), a);
  }

  bool circle_overlaps_polygon(const Circle& c, const Polygon& p) const {
    return boundary_distance(c.centre, p) <= c.radius + tol_ || point_in_polygon(c.centre, p) ||
           norm(p.points.front() - c.centre) < c.radius;
  }

  // The outline edge both end points of [from, to] are closest to, judged by the farther one.
  std::pair<std::size_t, double> host_edge(Vec2 from, Vec2 to) const {
    std::pair<std::size_t, double> best{0, std::numeric_limits<double>::infinity()};
    for (std::size_t i = 0; i < outline_.points.size(); ++i) {
      const Vec2 a = edge_start(outline_, i), b = edge_end(outline_, i);
      const double d = std::max(distance_point_segment(from, a, b), distance_point_segment(to, a, b));
      if (d < best.second) best = {i, d};
    }
    return best;
  }

  // A gate round a circle hole: the hole must exist, be sound, and feed one gate only (two gates on
  // one boundary would share their inflow).
  void check_hole_gate(std::size_t i) {
    const OpeningInput& o = openings_[i];
    const auto hole = static_cast<std::size_t>(o.circle_hole);
    if (hole >= circles_.size()) {
      add(o.key, fmt::format("{} runs round circle hole {}, which does not exist ({} circle hole(s))", o.label,
                             o.circle_hole, circles_.size()));
      return;
    }
    if (!circle_ok_[hole]) return;  // the hole's own message says what is wrong
    for (std::size_t j = 0; j < i; ++j) {
      if (opening_ok_[j] && openings_[j].circle_hole == o.circle_hole) {
        add(o.key, fmt::format("{} runs round {}, which is already the boundary of {}; a hole can be the "
                               "gate of one gate only", o.label, circle_hole_text(hole), openings_[j].label));
        return;
      }
    }
    opening_ok_[i] = true;
  }

  void check_openings() {
    opening_ok_.assign(openings_.size(), false);
    for (std::size_t i = 0; i < openings_.size(); ++i) {
      const OpeningInput& o = openings_[i];
      if (o.circle_hole >= 0) {
        check_hole_gate(i);
        continue;
      }
      const double width = norm(o.to - o.from);
      if (width <= tol_) {
        add(o.key, fmt::format("{} has zero length (from {} to {})", o.label, point_text(o.from),
                               point_text(o.to)));
        continue;
      }
      const auto [edge, off] = host_edge(o.from, o.to);
      if (off > tol_) {
        add(o.key, fmt::format("{} (from {} to {}) does not lie on one straight edge of the mold "
                               "outline: the nearest, {}, is {:g} m away",
                               o.label, point_text(o.from), point_text(o.to),
                               edge_text(outline_, edge), off));
        continue;
      }
      opening_ok_[i] = true;
    }
    for (std::size_t i = 0; i < openings_.size(); ++i) {
      for (std::size_t j = i + 1; j < openings_.size(); ++j) {
        // A hole gate's circle lies clear of the outline (check_circle_holes), so of everything else.
        const bool segments = openings_[i].circle_hole < 0 && openings_[j].circle_hole < 0;
        if (segments && opening_ok_[i] && opening_ok_[j] && openings_overlap(openings_[i], openings_[j])) {
          add(openings_[j].key, fmt::format("{} overlaps {}", openings_[j].label, openings_[i].label));
        }
      }
    }
  }

  // Openings on different edges can share at most a corner; on the same line they overlap when
  // their stretches along it share more than the tolerance.
  bool openings_overlap(const OpeningInput& a, const OpeningInput& b) const {
    const double width = norm(a.to - a.from);
    const Vec2 t = (1.0 / width) * (a.to - a.from);
    const Vec2 n{-t.y, t.x};
    if (std::abs(dot(b.from - a.from, n)) > tol_ || std::abs(dot(b.to - a.from, n)) > tol_) return false;
    const double s0 = dot(b.from - a.from, t), s1 = dot(b.to - a.from, t);
    const double shared = std::min(width, std::max(s0, s1)) - std::max(0.0, std::min(s0, s1));
    return shared > tol_;
  }

  void check_spacing() {
    if (!(spacing_ > 0.0) || !std::isfinite(spacing_)) {
      add("sph.spacing", fmt::format("the particle spacing must be positive (got {:g})", spacing_));
      return;
    }
    for (std::size_t i = 0; i < openings_.size(); ++i) {
      const OpeningInput& o = openings_[i];
      if (!opening_ok_[i]) continue;
      if (o.circle_hole >= 0) {
        // Buffer rings go inside the hole at radii r - (l + 1/2) dx: two spacings keep the first two
        // rings at a radius of dx / 2 or more, so that they are rings and not a point.
        const Circle& c = circles_[static_cast<std::size_t>(o.circle_hole)];
        if (c.radius < 2.0 * spacing_) {
          add(o.key, fmt::format("{} runs round {}, whose radius is less than 2 particle spacings ({:g} m): "
                                 "refine sph.spacing or enlarge the hole",
                                 o.label, circle_hole_text(static_cast<std::size_t>(o.circle_hole)),
                                 2.0 * spacing_));
        }
        continue;
      }
      // A gate needs at least two particles across to push resin in with a sensible profile; a
      // vent at least one lattice node in its opening or nothing can leave through it.
      const double needed = (o.is_gate ? 2.0 : 1.0) * spacing_;
      const double width = norm(o.to - o.from);
      if (width < needed) {
        add(o.key, fmt::format("{} is {:g} m wide, less than {} particle spacing(s) ({:g} m): "
                               "refine sph.spacing or widen it",
                               o.label, width, o.is_gate ? 2 : 1, needed));
      }
    }
    for (std::size_t i = 0; i < circles_.size(); ++i) {
      if (circle_ok_[i] && circles_[i].radius < spacing_) {
        add(kHoleKey, fmt::format("{} is smaller than the particle spacing {:g} m: it would not "
                                  "be resolved", circle_hole_text(i), spacing_));
      }
    }
    for (std::size_t i = 0; i < polygons_.size(); ++i) {
      if (polygon_ok_[i] && std::abs(signed_area(polygons_[i])) < spacing_ * spacing_) {
        add(kHoleKey, fmt::format("{} is smaller than one particle (spacing {:g} m): it would not "
                                  "be resolved", polygon_hole_text(i), spacing_));
      }
    }
    const double area = cavity_area();
    if (area < 10.0 * spacing_ * spacing_) {
      add("sph.spacing", fmt::format("the cavity ({:g} m^2) holds fewer than 10 particles at spacing "
                                     "{:g} m: refine the spacing", area, spacing_));
    }
  }

  double cavity_area() const {
    double area = std::abs(signed_area(outline_));
    for (const Polygon& p : polygons_) area -= std::abs(signed_area(p));
    for (const Circle& c : circles_) area -= std::numbers::pi * c.radius * c.radius;
    return area;
  }

  Polygon outline_;
  std::vector<Polygon> polygons_;
  std::vector<Circle> circles_;
  std::vector<OpeningInput> openings_;
  double spacing_;
  double size_ = 0.0;  // bounding-box diagonal of the outline
  double tol_ = 0.0;   // length below which two points count as the same
  std::vector<bool> polygon_ok_, circle_ok_, opening_ok_;
  std::vector<GeometryProblem> problems_;
};

}  // namespace

std::vector<GeometryProblem> check_geometry(const MoldGeometry& geometry,
                                            const std::vector<GateSpec>& gates,
                                            const std::vector<VentSpec>& vents, double spacing) {
  std::vector<OpeningInput> openings;
  for (const GateSpec& g : gates) {
    openings.push_back({"gate." + g.name, fmt::format("gate '{}'", g.name), g.from, g.to, true, g.hole});
  }
  for (const VentSpec& v : vents) {
    openings.push_back({"vent." + v.name, fmt::format("vent '{}'", v.name), v.from, v.to, false});
  }
  return GeometryChecker(geometry, std::move(openings), spacing).run();
}

}  // namespace lcmsph
