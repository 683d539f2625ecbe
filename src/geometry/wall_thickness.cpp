#include "geometry/wall_thickness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace lcmsph {
namespace {

// The point of triangle abc nearest to p (the Voronoi regions of its vertices, edges and face).
Vec3 closest_point_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denominator = 1.0 / (va + vb + vc);
  return a + (vb * denominator) * ab + (vc * denominator) * ac;
}

// Distance along the unit direction u from p to triangle abc, or infinity (Moller-Trumbore).
double ray_distance(Vec3 p, Vec3 u, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 e1 = b - a, e2 = c - a, h = cross(u, e2);
  const double det = dot(e1, h);
  if (std::abs(det) < 1e-300) return std::numeric_limits<double>::infinity();
  const double inverse = 1.0 / det;
  const Vec3 s = p - a;
  const double bu = inverse * dot(s, h);
  if (bu < 0.0 || bu > 1.0) return std::numeric_limits<double>::infinity();
  const Vec3 q = cross(s, e1);
  const double bv = inverse * dot(u, q);
  if (bv < 0.0 || bu + bv > 1.0) return std::numeric_limits<double>::infinity();
  const double t = inverse * dot(e2, q);
  return t > 0.0 ? t : std::numeric_limits<double>::infinity();
}

// The triangles by the cubes of side `cell` their bounding boxes touch.
class TriangleBins {
 public:
  TriangleBins(const SurfaceMesh& mesh, double cell) : cell_(cell), origin_(mesh.lower()) {
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      Vec3 low = mesh.vertices[tri[0]], high = low;
      for (int v = 1; v < 3; ++v)
        for (int a = 0; a < 3; ++a) {
          low[a] = std::min(low[a], mesh.vertices[tri[v]][a]);
          high[a] = std::max(high[a], mesh.vertices[tri[v]][a]);
        }
      for_cells(low, high, [&](std::uint64_t key) { bins_[key].push_back(t); });
    }
  }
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

// The wall's thickness through p, or infinity when the surface is not within `reach` of p.
double thickness_through(const SurfaceMesh& mesh, const TriangleBins& bins, Vec3 p, double reach) {
  const Vec3 r{reach, reach, reach};
  double nearest = reach;
  Vec3 foot{};
  bins.for_triangles(p - r, p + r, [&](std::uint32_t t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 q = closest_point_on_triangle(p, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
    const double d = norm(p - q);
    if (d < nearest) {
      nearest = d;
      foot = q;
    }
  });
  if (!(nearest < reach) || nearest <= 0.0) return std::numeric_limits<double>::infinity();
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
