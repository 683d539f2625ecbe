#include "sph/lattice_neighbours.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace lcmsph {

std::vector<LatticeIndex> lattice_offsets(double radius) {
  const int reach = static_cast<int>(radius) + 1;
  const double r2 = radius * radius;
  std::vector<LatticeIndex> offsets;
  for (int k = -reach; k <= reach; ++k)
    for (int j = -reach; j <= reach; ++j)
      for (int i = -reach; i <= reach; ++i) {
        const int d2 = i * i + j * j + k * k;
        if (d2 > 0 && d2 < r2) offsets.push_back({i, j, k});
      }
  return offsets;
}

namespace {

// Node number by lattice index over the nodes' bounding box (-1: no node).
class DenseNodeIndex {
 public:
  explicit DenseNodeIndex(const std::vector<LatticeIndex>& nodes) {
    if (nodes.empty()) return;
    lower_ = upper_ = nodes.front();
    for (const LatticeIndex& n : nodes)
      for (int a = 0; a < 3; ++a) {
        lower_[a] = std::min(lower_[a], n[a]);
        upper_[a] = std::max(upper_[a], n[a]);
      }
    for (int a = 0; a < 3; ++a) size_[a] = static_cast<std::int64_t>(upper_[a]) - lower_[a] + 1;
    slot_.assign(static_cast<std::size_t>(size_[0] * size_[1] * size_[2]), -1);
    for (std::size_t p = 0; p < nodes.size(); ++p) {
      std::int32_t& s = slot_[static_cast<std::size_t>(cell(nodes[p]))];
      if (s >= 0)
        throw std::invalid_argument(fmt::format("two particles on the lattice node ({}, {}, {})", nodes[p][0],
                                                nodes[p][1], nodes[p][2]));
      s = static_cast<std::int32_t>(p);
    }
  }
  std::int32_t at(const LatticeIndex& n) const {
    for (int a = 0; a < 3; ++a)
      if (n[a] < lower_[a] || n[a] > upper_[a]) return -1;
    return slot_[static_cast<std::size_t>(cell(n))];
  }

 private:
  std::int64_t cell(const LatticeIndex& n) const {
    return ((static_cast<std::int64_t>(n[2]) - lower_[2]) * size_[1] + (n[1] - lower_[1])) * size_[0] + (n[0] - lower_[0]);
  }
  LatticeIndex lower_{}, upper_{};
  std::int64_t size_[3] = {0, 0, 0};
  std::vector<std::int32_t> slot_;
};

}  // namespace

NeighbourLists lattice_neighbours(const std::vector<LatticeIndex>& nodes, const NeighbourSearchOptions& options) {
  const std::size_t n = nodes.size();
  if (n >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::invalid_argument("too many particles for 32-bit neighbour indices");
  const DenseNodeIndex index(nodes);
  const std::vector<LatticeIndex> offsets = lattice_offsets(options.radius);
  auto wants = [&](std::size_t i) { return options.wants_list.empty() || options.wants_list[i] != 0; };
  auto skipped = [&](std::size_t i, std::size_t j) {
    return !options.group.empty() && options.group[i] == 1 && options.group[j] == 1;
  };
  auto for_each_neighbour = [&](std::size_t i, auto&& visit) {
    for (const LatticeIndex& o : offsets) {
      const std::int32_t j = index.at({nodes[i][0] + o[0], nodes[i][1] + o[1], nodes[i][2] + o[2]});
      if (j >= 0 && !skipped(i, static_cast<std::size_t>(j))) visit(static_cast<std::uint32_t>(j));
    }
  };
  NeighbourLists lists;
  lists.offsets.assign(n + 1, 0);
#pragma omp parallel for schedule(static, 1024)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t count = 0;
    if (wants(i)) for_each_neighbour(i, [&count](std::uint32_t) { ++count; });
    lists.offsets[i + 1] = count;
  }
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    total += lists.offsets[i + 1];
    if (total > std::numeric_limits<std::uint32_t>::max())
      throw std::invalid_argument("too many neighbour pairs for 32-bit list offsets");
    lists.offsets[i + 1] = static_cast<std::uint32_t>(total);
  }
  lists.indices.resize(total);
#pragma omp parallel for schedule(static, 1024)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t at = lists.offsets[i];
    if (wants(i)) for_each_neighbour(i, [&](std::uint32_t j) { lists.indices[at++] = j; });
  }
  return lists;
}

}  // namespace lcmsph
