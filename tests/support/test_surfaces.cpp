#include "test_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace lcmsph::test_surfaces {
namespace {

void add_quad(SurfaceMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}

}  // namespace

SurfaceMesh finished(SurfaceMesh m) {
  m.face_of_triangle.assign(m.triangles.size(), 1);
  return m;
}

// An axis-parallel box, outward triangles.
SurfaceMesh box(Vec3 lo, Vec3 hi, bool numbered_faces) {
  SurfaceMesh m;
  for (int k = 0; k < 8; ++k) m.vertices.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
  add_quad(m, 0, 2, 3, 1);  // z low
  add_quad(m, 4, 5, 7, 6);  // z high
  add_quad(m, 0, 1, 5, 4);  // y low
  add_quad(m, 2, 6, 7, 3);  // y high
  add_quad(m, 0, 4, 6, 2);  // x low
  add_quad(m, 1, 3, 7, 5);  // x high
  m = finished(m);
  if (numbered_faces)
    for (std::size_t t = 0; t < m.triangles.size(); ++t) m.face_of_triangle[t] = static_cast<int>(t / 2 + 1);
  return m;
}

// |x - c.x| + |y - c.y| + |z - c.z| <= r.
SurfaceMesh octahedron(Vec3 c, double r) {
  SurfaceMesh m;
  m.vertices = {c + Vec3{r, 0, 0}, c + Vec3{-r, 0, 0}, c + Vec3{0, r, 0}, c + Vec3{0, -r, 0}, c + Vec3{0, 0, r}, c + Vec3{0, 0, -r}};
  for (std::uint32_t x : {0u, 1u})
    for (std::uint32_t y : {2u, 3u})
      for (std::uint32_t z : {4u, 5u}) m.triangles.push_back({x, y, z});
  return finished(m);
}

// The icosahedron subdivided `levels` times, on the sphere of radius r.
SurfaceMesh sphere(Vec3 c, double r, int levels) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                         {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::array<std::uint32_t, 3>> t = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                                                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (auto& p : v) p = (1.0 / norm(p)) * p;
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
    const auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      if (const auto found = middle.find(key); found != middle.end()) return found->second;
      const Vec3 p = 0.5 * (v[a] + v[b]);
      v.push_back((1.0 / norm(p)) * p);
      return middle[key] = static_cast<std::uint32_t>(v.size() - 1);
    };
    std::vector<std::array<std::uint32_t, 3>> finer;
    for (const auto& [a, b, d] : t) {
      const std::uint32_t ab = mid(a, b), bd = mid(b, d), da = mid(d, a);
      finer.insert(finer.end(), {{a, ab, da}, {b, bd, ab}, {d, da, bd}, {ab, bd, da}});
    }
    t = std::move(finer);
  }
  SurfaceMesh m;
  for (const Vec3& p : v) m.vertices.push_back(c + r * p);
  m.triangles = t;
  return finished(m);
}

double enclosed_volume(const SurfaceMesh& m) {
  double six = 0.0;
  for (const auto& t : m.triangles) six += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]]));
  return std::abs(six) / 6.0;
}

// A slab of thickness t between two planes with unit normal n, 40 dx square: its 8 corners.
SurfaceMesh tilted_slab(double t, Vec3 n, double dx) {
  const Vec3 a = (1.0 / norm(cross(n, {0, 0, 1}))) * cross(n, {0, 0, 1});
  const Vec3 b = cross(n, a);
  const double half = 20 * dx;
  SurfaceMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back((k & 1 ? half : -half) * a + (k & 2 ? half : -half) * b + (k & 4 ? t : 0.0) * n);
  add_quad(m, 0, 2, 3, 1);
  add_quad(m, 4, 5, 7, 6);
  add_quad(m, 0, 1, 5, 4);
  add_quad(m, 2, 6, 7, 3);
  add_quad(m, 0, 4, 6, 2);
  add_quad(m, 1, 3, 7, 5);
  return finished(m);
}


}  // namespace lcmsph::test_surfaces
