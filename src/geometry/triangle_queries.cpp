#include "geometry/triangle_queries.hpp"

#include <algorithm>
#include <limits>

namespace lcmsph {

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

TriangleBins::TriangleBins(const SurfaceMesh& mesh, double cell) : cell_(cell), origin_(mesh.lower()) {
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const Box3 box = triangle_box(mesh, t);
    for_cells(box.low, box.high, [&](std::uint64_t key) { bins_[key].push_back(t); });
  }
}

NearestSurfacePoint nearest_surface_point(const SurfaceMesh& mesh, const TriangleBins& bins, Vec3 p, double reach) {
  const Vec3 r{reach, reach, reach};
  NearestSurfacePoint nearest{p, reach, -1};
  bins.for_triangles(p - r, p + r, [&](std::uint32_t t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 q = closest_point_on_triangle(p, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
    const double d = norm(p - q);
    if (d < nearest.distance || (d == nearest.distance && nearest.triangle >= 0 && t < nearest.triangle)) {
      nearest = {q, d, t};
    }
  });
  return nearest;
}

}  // namespace lcmsph
