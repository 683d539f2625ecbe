#include "geometry/part_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/triangle_queries.hpp"

namespace lcmsph {
namespace {

// One bit per lattice node of a box of nodes.
class NodeSet {
 public:
  NodeSet(std::array<int, 3> first, std::array<int, 3> count) : first_(first), count_(count) {
    bits_.assign((static_cast<std::size_t>(count[0]) * count[1] * count[2] + 63) / 64, 0);
  }
  bool contains(const std::array<int, 3>& n) const {
    const long k = index(n);
    return k >= 0 && ((bits_[static_cast<std::size_t>(k) / 64] >> (k % 64)) & 1u);
  }
  // Adds n (inside the box); returns whether it was new.
  bool insert(const std::array<int, 3>& n) {
    const long k = index(n);
    if (k < 0) throw std::logic_error("NodeSet: a node outside its box");
    std::uint64_t& word = bits_[static_cast<std::size_t>(k) / 64];
    const std::uint64_t bit = std::uint64_t{1} << (k % 64);
    const bool fresh = (word & bit) == 0;
    word |= bit;
    return fresh;
  }

 private:
  long index(const std::array<int, 3>& n) const {
    long k = 0;
    for (int a = 2; a >= 0; --a) {
      const int local = n[a] - first_[a];
      if (local < 0 || local >= count_[a]) return -1;
      k = k * count_[a] + local;
    }
    return k;
  }
  std::array<int, 3> first_, count_;
  std::vector<std::uint64_t> bits_;
};

constexpr std::int32_t kNotInBand = -2;

int index_below(double coordinate, double origin, double dx) {
  return static_cast<int>(std::floor((coordinate - origin) / dx - 0.5));
}

// The lattice nodes outside the part within `band` of its surface.
std::vector<BoundaryNode> outside_band(const SeededPart& part, const PartOpenings& openings, double band) {
  const SurfaceMesh& mesh = part.surface;
  const Lattice3& lattice = part.lattice;
  const double dx = lattice.spacing;
  const Vec3 lower = mesh.lower(), upper = mesh.upper();
  std::array<int, 3> first{}, count{};
  const int margin = static_cast<int>(std::ceil(band / dx)) + 2;
  for (int a = 0; a < 3; ++a) {
    first[a] = index_below(lower[a], lattice.origin[a], dx) - margin;
    count[a] = index_below(upper[a], lattice.origin[a], dx) + margin - first[a] + 1;
  }
  NodeSet inside(first, count), visited(first, count);
  for (const auto& n : part.nodes) inside.insert(n);
  // The candidates first (each node once, by the boxes of the triangles near it), in one pass; then their
  // nearest surface points, in parallel.
  std::vector<std::array<int, 3>> candidates;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Box3 box = triangle_box(mesh, t);
    std::array<int, 3> from{}, to{};
    for (int a = 0; a < 3; ++a) {
      from[a] = index_below(box.low[a] - band, lattice.origin[a], dx);
      to[a] = index_below(box.high[a] + band, lattice.origin[a], dx) + 1;
    }
    for (int k = from[2]; k <= to[2]; ++k)
      for (int j = from[1]; j <= to[1]; ++j)
        for (int i = from[0]; i <= to[0]; ++i) {
          const std::array<int, 3> n{i, j, k};
          if (!inside.contains(n) && visited.insert(n)) candidates.push_back(n);
        }
  }
  const TriangleBins bins(mesh, std::max(dx, band));
  std::vector<BoundaryNode> found(candidates.size());
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const Vec3 p = lattice.node(candidates[c]);
    const NearestSurfacePoint q = nearest_surface_point(mesh, bins, p, band * (1.0 + 1e-12));
    if (q.triangle < 0 || q.distance <= 0.0) {
      found[c].opening = kNotInBand;
      continue;
    }
    found[c] = {candidates[c], openings.at(q.point, static_cast<std::uint32_t>(q.triangle)), q.distance,
                (1.0 / q.distance) * (q.point - p)};
  }
  std::vector<BoundaryNode> nodes;
  for (const BoundaryNode& b : found)
    if (b.opening != kNotInBand) nodes.push_back(b);
  std::sort(nodes.begin(), nodes.end(), [](const BoundaryNode& a, const BoundaryNode& b) {
    return std::array{a.node[2], a.node[1], a.node[0]} < std::array{b.node[2], b.node[1], b.node[0]};
  });
  return nodes;
}

}  // namespace

std::vector<BoundaryNode> seed_part_boundary(SeededPart& part, const PartOpenings& openings, int layers) {
  if (layers < 1) throw std::invalid_argument("seed_part_boundary: layers must be >= 1");
  const double band = layers * part.lattice.spacing;
  std::vector<BoundaryNode> nodes = outside_band(part, openings, band);
  std::vector<std::array<int, 3>> cavity;
  cavity.reserve(part.nodes.size());
  std::vector<BoundaryNode> ports;
  for (const auto& n : part.nodes) {
    const Vec3 p = part.lattice.node(n);
    const int port = openings.port_at(p);
    if (port < 0) {
      cavity.push_back(n);
      continue;
    }
    const PartPlace& place = openings.all()[static_cast<std::size_t>(port)].place;
    const Vec3 out = p - place.centre;
    const double r = norm(out), depth = place.radius - r;
    if (depth > band) continue;  // deeper than the support: no part in the flow
    ports.push_back({n, port, depth, r > 0.0 ? (1.0 / r) * out : Vec3{1.0, 0.0, 0.0}});
  }
  std::stable_sort(ports.begin(), ports.end(), [](const BoundaryNode& a, const BoundaryNode& b) { return a.opening < b.opening; });
  nodes.insert(nodes.end(), ports.begin(), ports.end());
  part.nodes = std::move(cavity);
  return nodes;
}

}  // namespace lcmsph
