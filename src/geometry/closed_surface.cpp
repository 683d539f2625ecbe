#include "geometry/closed_surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <unordered_map>

namespace lcmsph {
namespace {

struct BitwiseHash {
  std::size_t operator()(const Vec3& v) const {
    std::size_t h = 0;
    for (int a = 0; a < 3; ++a) h = h * 0x9E3779B97F4A7C15ull + std::bit_cast<std::uint64_t>(v[a] == 0.0 ? 0.0 : v[a]);
    return h;
  }
};
struct SamePosition {
  bool operator()(const Vec3& a, const Vec3& b) const { return a.x == b.x && a.y == b.y && a.z == b.z; }
};

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t{a} << 32) | b : (std::uint64_t{b} << 32) | a;
}

std::string where(const SurfaceMesh& mesh, std::uint64_t key, const LengthUnit& unit) {
  const Vec3 a = mesh.vertices[key >> 32], b = mesh.vertices[key & 0xffffffffu];
  const Vec3 m = (1.0 / unit.metres) * (0.5 * (a + b));
  return fmt::format("({:.6g}, {:.6g}, {:.6g}) {}", m.x, m.y, m.z, unit.name);
}

}  // namespace

void weld_vertices(SurfaceMesh& mesh) {
  std::unordered_map<Vec3, std::uint32_t, BitwiseHash, SamePosition> first;
  first.reserve(mesh.vertices.size());
  std::vector<std::uint32_t> merged(mesh.vertices.size());
  std::vector<Vec3> kept;
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
    const auto [it, fresh] = first.try_emplace(mesh.vertices[k], static_cast<std::uint32_t>(kept.size()));
    if (fresh) kept.push_back(mesh.vertices[k]);
    merged[k] = it->second;
  }
  std::size_t out = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    auto tri = mesh.triangles[t];
    for (auto& v : tri) v = merged[v];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) continue;
    mesh.triangles[out] = tri;
    mesh.face_of_triangle[out] = mesh.face_of_triangle[t];
    ++out;
  }
  mesh.triangles.resize(out);
  mesh.face_of_triangle.resize(out);
  mesh.vertices = std::move(kept);
}

void check_closed(const SurfaceMesh& mesh, const LengthUnit& unit) {
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) edges.push_back(edge_key(t[e], t[(e + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  std::size_t open = 0, non_manifold = 0;
  std::uint64_t first_open = 0, first_non_manifold = 0;
  for (std::size_t k = 0; k < edges.size();) {
    std::size_t run = 1;
    while (k + run < edges.size() && edges[k + run] == edges[k]) ++run;
    if (run == 1 && open++ == 0) first_open = edges[k];
    if (run > 2 && non_manifold++ == 0) first_non_manifold = edges[k];
    k += run;
  }
  if (open > 0)
    throw CadError(fmt::format("the surface is not closed: {} edge(s) belong to one triangle only (the rim of a gap "
                               "or of an open shell), one at {}",
                               open, where(mesh, first_open, unit)));
  if (non_manifold > 0)
    throw CadError(fmt::format("the surface is not a solid's: {} edge(s) are shared by three triangles or more "
                               "(non-manifold: faces that touch along a line, or a face inside the solid), one at {}",
                               non_manifold, where(mesh, first_non_manifold, unit)));
}

}  // namespace lcmsph
