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

// Whether triangle u runs the edge a -> b (rather than b -> a).
bool runs(const std::array<std::uint32_t, 3>& u, std::uint32_t a, std::uint32_t b) {
  for (int e = 0; e < 3; ++e)
    if (u[e] == a && u[(e + 1) % 3] == b) return true;
  return false;
}

// How many times the ray from p along a generic direction crosses the triangles not in `piece`.
int crossings_outside(const SurfaceMesh& mesh, const std::vector<std::uint32_t>& piece_of, std::uint32_t piece, Vec3 p) {
  const Vec3 u = (1.0 / std::sqrt(1.0 + 2e-6 + 3e-6)) * Vec3{1.0, std::sqrt(2e-6), std::sqrt(3e-6)};
  int count = 0;
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    if (piece_of[t] == piece) continue;
    const Vec3 &a = mesh.vertices[mesh.triangles[t][0]], &b = mesh.vertices[mesh.triangles[t][1]],
               &c = mesh.vertices[mesh.triangles[t][2]];
    const Vec3 e1 = b - a, e2 = c - a, h = cross(u, e2);
    const double det = dot(e1, h);
    if (det == 0.0) continue;
    const Vec3 s = p - a;
    const double bu = dot(s, h) / det, bv = dot(u, cross(s, e1)) / det;
    if (bu >= 0.0 && bv >= 0.0 && bu + bv <= 1.0 && dot(e2, cross(s, e1)) / det > 0.0) ++count;
  }
  return count;
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> edge_neighbours(const SurfaceMesh& mesh) {
  struct Use {
    std::uint64_t key;
    std::uint32_t triangle, edge;
    bool operator<(const Use& o) const { return key < o.key; }
  };
  std::vector<Use> uses;
  uses.reserve(3 * mesh.triangles.size());
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::uint32_t e = 0; e < 3; ++e)
      uses.push_back({edge_key(mesh.triangles[t][e], mesh.triangles[t][(e + 1) % 3]), t, e});
  std::sort(uses.begin(), uses.end());
  std::vector<std::array<std::uint32_t, 3>> neighbour(mesh.triangles.size());
  for (std::size_t k = 0; k + 1 < uses.size(); k += 2) {  // closed and manifold: the uses come in pairs
    neighbour[uses[k].triangle][uses[k].edge] = uses[k + 1].triangle;
    neighbour[uses[k + 1].triangle][uses[k + 1].edge] = uses[k].triangle;
  }
  return neighbour;
}

void orient_outward(SurfaceMesh& mesh, const LengthUnit& unit) {
  auto neighbour = edge_neighbours(mesh);
  constexpr std::uint32_t kNone = 0xffffffffu;
  std::vector<std::uint32_t> piece_of(mesh.triangles.size(), kNone);
  std::vector<double> volume;  // six times each piece's signed volume
  for (std::uint32_t seed = 0; seed < mesh.triangles.size(); ++seed) {
    if (piece_of[seed] != kNone) continue;
    const auto piece = static_cast<std::uint32_t>(volume.size());
    volume.push_back(0.0);
    std::vector<std::uint32_t> stack{seed};
    piece_of[seed] = piece;
    while (!stack.empty()) {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      const auto& tri = mesh.triangles[t];
      volume[piece] += dot(mesh.vertices[tri[0]], cross(mesh.vertices[tri[1]], mesh.vertices[tri[2]]));
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t u = neighbour[t][e];
        const bool consistent = runs(mesh.triangles[u], tri[(e + 1) % 3], tri[e]);
        if (piece_of[u] == kNone) {
          if (!consistent) {  // turned over: its edges 0 and 2 trade places
            std::swap(mesh.triangles[u][1], mesh.triangles[u][2]);
            std::swap(neighbour[u][0], neighbour[u][2]);
          }
          piece_of[u] = piece;
          stack.push_back(u);
        } else if (!consistent) {
          throw CadError(fmt::format("the surface cannot be oriented (it is no solid's surface) at the edge near {}",
                                     where(mesh, edge_key(tri[e], tri[(e + 1) % 3]), unit)));
        }
      }
    }
  }
  // A piece inside an odd number of others bounds a void: its normals point into the void.
  std::vector<bool> flip(volume.size());
  std::vector<bool> seen(volume.size());
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::uint32_t piece = piece_of[t];
    if (seen[piece]) continue;
    seen[piece] = true;
    const bool void_surface = volume.size() > 1 && crossings_outside(mesh, piece_of, piece, mesh.vertices[mesh.triangles[t][0]]) % 2 == 1;
    flip[piece] = (volume[piece] < 0.0) != void_surface;
  }
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
    if (flip[piece_of[t]]) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
}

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
