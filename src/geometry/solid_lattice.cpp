#include "geometry/solid_lattice.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lcmsph {
namespace {

// The phase of the nodes on one axis: in the middle of the largest gap between the planes' phases.
double node_phase(std::vector<double> phases, double dx) {
  if (phases.empty()) return 0.5 * dx;
  std::sort(phases.begin(), phases.end());
  phases.erase(std::unique(phases.begin(), phases.end()), phases.end());
  double best_gap = -1.0, best_middle = 0.5 * dx;
  for (std::size_t k = 0; k < phases.size(); ++k) {
    const double from = phases[k];
    const double to = k + 1 < phases.size() ? phases[k + 1] : phases.front() + dx;
    const double gap = to - from;
    if (gap > best_gap + 1e-9 * dx) {
      best_gap = gap;
      best_middle = std::fmod(from + 0.5 * gap, dx);
    }
  }
  return best_middle;
}

// orient(u, v, p) on the y-z plane, its sign broken by the perturbation p + (e, e^2) when it is zero,
// always computed from the edge's vertices in the order of their indices, so that the two triangles of
// an edge see the same value with opposite signs.
double edge_side(const Vec3& u, std::uint32_t iu, const Vec3& v, std::uint32_t iv, double py, double pz) {
  const bool forward = iu < iv;
  const Vec3& a = forward ? u : v;
  const Vec3& b = forward ? v : u;
  double side = (b.y - a.y) * (pz - a.z) - (b.z - a.z) * (py - a.y);
  if (side == 0.0) side = -(b.z - a.z) != 0.0 ? -(b.z - a.z) : (b.y - a.y);
  return forward ? side : -side;
}

struct Crossing {
  std::size_t line;  // (k - k0) * lines_y + (j - j0)
  double x;
  bool operator<(const Crossing& o) const { return line != o.line ? line < o.line : x < o.x; }
};

int first_index_at_or_above(double coordinate, double origin, double dx) {
  return static_cast<int>(std::ceil((coordinate - origin) / dx - 0.5));
}

}  // namespace

Lattice3 make_solid_lattice(const SurfaceMesh& mesh, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument("make_solid_lattice: spacing must be > 0");
  const Vec3 lower = mesh.lower();
  Lattice3 lattice{lower, spacing};
  const double snap = 1e-9 * spacing;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> phases;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const Box3 box = triangle_box(mesh, t);
      if (box.high[axis] - box.low[axis] > snap) continue;
      const double phase = std::fmod(mesh.vertices[mesh.triangles[t][0]][axis] - lower[axis], spacing);
      phases.push_back(std::fmod(std::round(phase / snap) * snap, spacing));
    }
    lattice.origin[axis] = lower[axis] + std::fmod(node_phase(std::move(phases), spacing) - 0.5 * spacing + spacing, spacing);
  }
  return lattice;
}

std::vector<std::array<int, 3>> solid_nodes(const SurfaceMesh& mesh, const Lattice3& lattice, const LengthUnit& unit) {
  const double dx = lattice.spacing;
  const Vec3 lower = mesh.lower(), upper = mesh.upper();
  const int j0 = first_index_at_or_above(lower.y, lattice.origin.y, dx);
  const int k0 = first_index_at_or_above(lower.z, lattice.origin.z, dx);
  const int j1 = first_index_at_or_above(upper.y, lattice.origin.y, dx);  // one past the last line
  const int k1 = first_index_at_or_above(upper.z, lattice.origin.z, dx);
  const std::size_t lines_y = static_cast<std::size_t>(std::max(0, j1 - j0));
  std::vector<Crossing> crossings;
  for (std::size_t n = 0; n < mesh.triangles.size(); ++n) {
    const auto& t = mesh.triangles[n];
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Vec3 normal = cross(b - a, c - a);
    if (normal.x == 0.0) continue;  // parallel to the lines
    const Box3 box = triangle_box(mesh, n);
    const int ja = first_index_at_or_above(box.low.y, lattice.origin.y, dx);
    const int jb = first_index_at_or_above(box.high.y, lattice.origin.y, dx);
    const int ka = first_index_at_or_above(box.low.z, lattice.origin.z, dx);
    const int kb = first_index_at_or_above(box.high.z, lattice.origin.z, dx);
    for (int k = std::max(ka - 1, k0); k <= std::min(kb, k1 - 1); ++k) {
      for (int j = std::max(ja - 1, j0); j <= std::min(jb, j1 - 1); ++j) {
        const double py = lattice.origin.y + (j + 0.5) * dx, pz = lattice.origin.z + (k + 0.5) * dx;
        const double s0 = edge_side(a, t[0], b, t[1], py, pz);
        const double s1 = edge_side(b, t[1], c, t[2], py, pz);
        const double s2 = edge_side(c, t[2], a, t[0], py, pz);
        if (!((s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0))) continue;
        const double x = a.x - (normal.y * (py - a.y) + normal.z * (pz - a.z)) / normal.x;
        crossings.push_back({static_cast<std::size_t>(k - k0) * lines_y + static_cast<std::size_t>(j - j0), x});
      }
    }
  }
  std::sort(crossings.begin(), crossings.end());
  std::vector<std::array<int, 3>> nodes;
  for (std::size_t first = 0; first < crossings.size();) {
    std::size_t last = first;
    while (last < crossings.size() && crossings[last].line == crossings[first].line) ++last;
    const int j = j0 + static_cast<int>(crossings[first].line % lines_y);
    const int k = k0 + static_cast<int>(crossings[first].line / lines_y);
    if ((last - first) % 2 != 0) {
      const Vec3 at = (1.0 / unit.metres) * lattice.node(0, j, k);
      throw CadError(fmt::format("the surface is not closed: the line y = {:.6g} {}, z = {:.6g} {} crosses it {} times",
                                 at.y, unit.name, at.z, unit.name, last - first));
    }
    for (std::size_t c = first; c < last; c += 2) {
      for (int i = first_index_at_or_above(crossings[c].x, lattice.origin.x, dx);; ++i) {
        const double x = lattice.origin.x + (i + 0.5) * dx;
        if (x <= crossings[c].x) continue;
        if (x >= crossings[c + 1].x) break;
        nodes.push_back({i, j, k});
      }
    }
    first = last;
  }
  return nodes;
}

}  // namespace lcmsph
