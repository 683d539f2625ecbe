#include "geometry/preform_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geometry/polygon.hpp"

namespace lcmsph {

PreformMap::PreformMap(const PreformProperties& bulk, const std::vector<ZoneSpec>& zones) {
  properties_.push_back(bulk);
  names_.emplace_back("preform");
  for (const ZoneSpec& spec : zones) {
    zones_.push_back({spec.outline, spec.holes, bounding_lower(spec.outline), bounding_upper(spec.outline)});
    properties_.push_back(spec.preform);
    names_.push_back(spec.name);
  }
}

std::uint16_t PreformMap::region_at(Vec2 p) const {
  for (std::size_t k = zones_.size(); k-- > 0;) {
    const Zone& z = zones_[k];
    if (p.x < z.lower.x || p.x > z.upper.x || p.y < z.lower.y || p.y > z.upper.y) continue;
    if (!point_in_polygon(p, z.outline)) continue;
    bool in_hole = false;
    for (const Polygon& hole : z.holes) in_hole = in_hole || point_in_polygon(p, hole);
    if (!in_hole) return static_cast<std::uint16_t>(k + 1);
  }
  return 0;
}

namespace {

// Empty when the polygon is simple and encloses an area, else what is wrong with it.
std::string polygon_problem(const Polygon& polygon) {
  const Polygon p = remove_repeated_points(polygon);
  if (count_distinct_points(p) < 3) return "has fewer than 3 distinct points";
  if (const auto pair = find_self_intersection(p))
    return fmt::format("intersects itself: edges {} and {} cross or touch", pair->first, pair->second);
  if (std::abs(signed_area(p)) == 0.0) return "encloses no area";
  return {};
}

}  // namespace

std::vector<GeometryProblem> check_zones(const std::vector<ZoneSpec>& zones, const Mold& mold) {
  std::vector<GeometryProblem> problems;
  for (const ZoneSpec& zone : zones) {
    const std::string key = "zone." + zone.name;
    if (const std::string problem = polygon_problem(zone.outline); !problem.empty()) {
      problems.push_back({key, fmt::format("the outline of zone '{}' {}", zone.name, problem)});
      continue;
    }
    for (std::size_t h = 0; h < zone.holes.size(); ++h) {
      if (const std::string problem = polygon_problem(zone.holes[h]); !problem.empty()) {
        problems.push_back({key, fmt::format("hole {} of zone '{}' {}", h + 1, zone.name, problem)});
      } else if (!point_in_polygon(zone.holes[h].points.front(), zone.outline)) {
        problems.push_back({key, fmt::format("hole {} of zone '{}' lies outside the zone", h + 1, zone.name)});
      }
    }
    // The zone covers some of the cavity: a vertex of it inside the cavity, a vertex of the mold
    // outline inside it, or their boundaries cross.
    bool overlaps = false;
    const Polygon& outline = mold.outline();
    for (const Vec2& p : zone.outline.points) overlaps = overlaps || mold.inside_cavity(p);
    for (const Vec2& p : outline.points) overlaps = overlaps || point_in_polygon(p, zone.outline);
    for (std::size_t a = 0; a < zone.outline.points.size() && !overlaps; ++a)
      for (std::size_t b = 0; b < outline.points.size() && !overlaps; ++b)
        overlaps = segments_intersect(edge_start(zone.outline, a), edge_end(zone.outline, a), edge_start(outline, b),
                                      edge_end(outline, b));
    if (!overlaps)
      problems.push_back({key, fmt::format("zone '{}' does not overlap the mold's cavity", zone.name)});
  }
  return problems;
}

}  // namespace lcmsph
