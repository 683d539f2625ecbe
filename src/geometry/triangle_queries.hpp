#pragma once
// Queries on a part's surface triangles: the nearest point of a triangle, a ray's hit, and the
// triangles binned in cubes for the queries near a point.
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "geometry/cad_surface.hpp"

namespace lcmsph {

// The point of triangle abc nearest to p (the Voronoi regions of its vertices, edges and face).
Vec3 closest_point_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c);

// Distance along the unit direction u from p to triangle abc, or infinity (Moller-Trumbore).
double ray_distance(Vec3 p, Vec3 u, Vec3 a, Vec3 b, Vec3 c);

// The triangles by the cubes of side `cell` their bounding boxes touch.
class TriangleBins {
 public:
  TriangleBins(const SurfaceMesh& mesh, double cell);
  // Calls f(triangle) for each triangle binned in a cube that the box [low, high] touches (a triangle
  // may come more than once).
  template <class F>
  void for_triangles(Vec3 low, Vec3 high, F&& f) const {
    for_cells(low, high, [&](std::uint64_t key) {
      if (const auto found = bins_.find(key); found != bins_.end())
        for (std::uint32_t t : found->second) f(t);
    });
  }

 private:
  template <class F>
  void for_cells(Vec3 low, Vec3 high, F&& f) const {
    std::array<long, 3> from{}, to{};
    for (int a = 0; a < 3; ++a) {
      from[a] = static_cast<long>(std::floor((low[a] - origin_[a]) / cell_));
      to[a] = static_cast<long>(std::floor((high[a] - origin_[a]) / cell_));
    }
    for (long k = from[2]; k <= to[2]; ++k)
      for (long j = from[1]; j <= to[1]; ++j)
        for (long i = from[0]; i <= to[0]; ++i) f(key(i, j, k));
  }
  static std::uint64_t key(long i, long j, long k) {
    const auto part = [](long v) { return static_cast<std::uint64_t>(v + (1l << 20)) & 0x1fffffu; };
    return (part(k) << 42) | (part(j) << 21) | part(i);
  }
  double cell_;
  Vec3 origin_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> bins_;
};


// The point of the surface nearest to p within `reach`, with its triangle; triangle < 0 when none.
struct NearestSurfacePoint {
  Vec3 point;
  double distance = 0.0;
  std::int64_t triangle = -1;
};
NearestSurfacePoint nearest_surface_point(const SurfaceMesh& mesh, const TriangleBins& bins, Vec3 p, double reach);

}  // namespace lcmsph
