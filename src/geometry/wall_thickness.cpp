#include "geometry/wall_thickness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/triangle_queries.hpp"

namespace lcmsph {
namespace {

// The wall's thickness through p, or infinity when the surface is not within `reach` of p.
double thickness_through(const SurfaceMesh& mesh, const TriangleBins& bins, Vec3 p, double reach) {
  const NearestSurfacePoint found = nearest_surface_point(mesh, bins, p, reach);
  const double nearest = found.distance;
  const Vec3 foot = found.point;
  if (found.triangle < 0 || nearest <= 0.0) return std::numeric_limits<double>::infinity();
  const Vec3 u = (1.0 / nearest) * (p - foot);
  const double length = 2.0 * reach;  // far enough for any wall thinner than 2 reach
  const Vec3 end = p + length * u;
  const Vec3 low{std::min(p.x, end.x), std::min(p.y, end.y), std::min(p.z, end.z)};
  const Vec3 high{std::max(p.x, end.x), std::max(p.y, end.y), std::max(p.z, end.z)};
  double across = std::numeric_limits<double>::infinity();
  bins.for_triangles(low, high, [&](std::uint32_t t) {
    const auto& tri = mesh.triangles[t];
    across = std::min(across, ray_distance(p, u, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]));
  });
  return nearest + across;
}

}  // namespace

std::optional<ThinWall> thinnest_wall(const SurfaceMesh& mesh, const std::vector<Vec3>& nodes, double minimum) {
  const double reach = 0.5 * minimum;
  const TriangleBins bins(mesh, reach);
  std::vector<double> thickness(nodes.size());
#pragma omp parallel for schedule(dynamic, 4096)
  for (std::size_t n = 0; n < nodes.size(); ++n) thickness[n] = thickness_through(mesh, bins, nodes[n], reach);
  const auto thinnest = std::min_element(thickness.begin(), thickness.end());
  if (thinnest == thickness.end() || !(*thinnest < minimum)) return std::nullopt;
  return ThinWall{*thinnest, nodes[static_cast<std::size_t>(thinnest - thickness.begin())]};
}

}  // namespace lcmsph
