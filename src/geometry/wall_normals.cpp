#include "geometry/wall_normals.hpp"

#include <limits>

#include "geometry/polygon.hpp"

namespace lcmsph {

std::vector<Vec2> wall_normals(const Mold& mold, const std::vector<Vec2>& walls) {
  std::vector<Vec2> normals;
  normals.reserve(walls.size());
  for (const Vec2& w : walls) {
    double best = std::numeric_limits<double>::max();
    Vec2 closest = w;
    auto consider = [&](Vec2 point) {
      const double d = norm(w - point);
      if (d < best) { best = d; closest = point; }
    };
    consider(closest_point_on_boundary(w, mold.outline()).point);
    for (const Polygon& hole : mold.polygon_holes()) consider(closest_point_on_boundary(w, hole).point);
    for (const Circle& hole : mold.circle_holes()) {
      const Vec2 r = w - hole.centre;
      const double len = norm(r);
      consider(len > 0 ? hole.centre + (hole.radius / len) * r : hole.centre + Vec2{hole.radius, 0.0});
    }
    const Vec2 d = w - closest;
    const double len = norm(d);
    normals.push_back(len > 0 ? (1.0 / len) * d : Vec2{0.0, 0.0});
  }
  return normals;
}

}  // namespace lcmsph
