// Cell-linked-list neighbour search (src/sph/neighbour_search.hpp) against the O(n^2) reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "sph/neighbour_search.hpp"

namespace lcmsph {
namespace {

struct Cloud {
  std::vector<double> x, y;
  void add(double px, double py) {
    x.push_back(px);
    y.push_back(py);
  }
  std::size_t size() const { return x.size(); }
};

// Several thousand random points with the awkward ones mixed in: points exactly on cell edges
// (multiples of the radius from the bounding-box corner, which is placed at the origin), pairs
// 1 +- 1e-6 radii apart, coincident points and, with `ulp_cases`, points one ulp either side of an
// edge and pairs within an ulp of one radius apart straddling two edges.
Cloud awkward_cloud(double radius, double shift_x, double shift_y, unsigned seed, bool ulp_cases) {
  std::mt19937 rng(seed);
  const double lx = 37.3 * radius, ly = 21.7 * radius;
  std::uniform_real_distribution<double> ux(0.0, lx), uy(0.0, ly);
  Cloud c;
  c.add(0.0, 0.0);  // the bounding-box corner, so that cell edges lie at k * radius
  c.add(lx, ly);
  for (int k = 0; k < 4000; ++k) c.add(ux(rng), uy(rng));
  // On the cell edges: a grid of points at multiples of the radius.
  for (int i = 0; i <= 37; ++i)
    for (int j = 0; j <= 21; ++j) c.add(i * radius, j * radius);
  // One ulp either side of an edge, and pairs just under one radius apart across two edges.
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 1; ulp_cases && i <= 36; ++i) {
    const double edge = i * radius, y = uy(rng);
    c.add(std::nextafter(edge, -inf), y);
    c.add(std::nextafter(edge, inf), y);
    c.add(edge, y);
    c.add(std::nextafter(edge + radius, -inf), y);  // |dx| within an ulp of the radius
    c.add(std::nextafter(std::nextafter(edge + radius, -inf), -inf), uy(rng));
    const double x = ux(rng);
    c.add(x, std::nextafter(std::min(i, 21) * radius, -inf));
    c.add(x, std::nextafter(std::min(i, 21) * radius, -inf) + std::nextafter(radius, 0.0));
  }
  // Pairs at 0.999999 and 1.000001 radii along a diagonal.
  for (int k = 0; k < 50; ++k) {
    const double px = 0.8 * lx * (k + 0.5) / 50, py = uy(rng) * 0.5;
    c.add(px, py);
    c.add(px + 0.999999 * radius / std::sqrt(2.0), py + 0.999999 * radius / std::sqrt(2.0));
    c.add(px + 1.000001 * radius / std::sqrt(2.0), py - 1.000001 * radius / std::sqrt(2.0));
  }
  // Coincident points: duplicates (and a triplicate) of some of the above.
  const std::size_t n = c.size();
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  for (int k = 0; k < 200; ++k) {
    const std::size_t i = pick(rng);
    c.add(c.x[i], c.y[i]);
    if (k % 10 == 0) c.add(c.x[i], c.y[i]);
  }
  // Shuffle so that the coincident and edge points are not contiguous in memory.
  std::vector<std::size_t> order(c.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  Cloud out;
  for (std::size_t i : order) out.add(c.x[i] + shift_x, c.y[i] + shift_y);
  return out;
}

std::vector<std::uint32_t> sorted_list(const NeighbourLists& l, std::size_t i) {
  std::vector<std::uint32_t> v(l.indices.begin() + l.offsets[i], l.indices.begin() + l.offsets[i + 1]);
  std::sort(v.begin(), v.end());
  return v;
}

// Same neighbours of every particle, in the same CSR layout (both sorted per particle).
void expect_same_lists(const Cloud& c, const NeighbourSearchOptions& options, const char* what) {
  const NeighbourLists fast = find_neighbours(c.x, c.y, options);
  const NeighbourLists ref = find_neighbours_brute_force(c.x, c.y, options);
  ASSERT_EQ(fast.offsets.size(), c.size() + 1) << what;
  ASSERT_EQ(ref.offsets.size(), c.size() + 1) << what;
  EXPECT_EQ(fast.pairs(), ref.pairs()) << what;
  std::size_t mismatched = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto a = sorted_list(fast, i), b = sorted_list(ref, i);
    if (a != b) {
      if (++mismatched <= 5)
        ADD_FAILURE() << what << ": particle " << i << " at (" << c.x[i] << ", " << c.y[i] << ") has "
                      << a.size() << " neighbours, brute force " << b.size();
    }
    // Lists come out sorted (the pair loops rely on walking memory forwards).
    EXPECT_TRUE(std::is_sorted(fast.indices.begin() + fast.offsets[i], fast.indices.begin() + fast.offsets[i + 1]));
  }
  EXPECT_EQ(mismatched, 0u) << what;
}

TEST(NeighbourSearch, MatchesBruteForceOnRandomEdgeAndCoincidentPoints) {
  for (double radius : {3.2e-3, 1.0, 0.1}) {
    for (const auto& shift : {std::pair{0.0, 0.0}, std::pair{-0.37, 12.3}}) {
      const Cloud c = awkward_cloud(radius, shift.first * radius, shift.second * radius, 7u, false);
      ASSERT_GT(c.size(), 4000u);
      NeighbourSearchOptions options;
      options.radius = radius;
      expect_same_lists(c, options, "plain");
      // Sanity of the reference itself: symmetric lists, every pair strictly within the radius,
      // coincident points are neighbours, nobody is their own neighbour.
      const NeighbourLists ref = find_neighbours_brute_force(c.x, c.y, options);
      std::size_t coincident_pairs = 0;
      for (std::size_t i = 0; i < c.size(); ++i) {
        for (std::uint32_t k = ref.offsets[i]; k < ref.offsets[i + 1]; ++k) {
          const std::uint32_t j = ref.indices[k];
          ASSERT_NE(j, i);
          const double dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j];
          ASSERT_LT(dx * dx + dy * dy, radius * radius);
          if (dx == 0.0 && dy == 0.0) ++coincident_pairs;
          const auto back = sorted_list(ref, j);
          ASSERT_TRUE(std::binary_search(back.begin(), back.end(), static_cast<std::uint32_t>(i)));
        }
      }
      EXPECT_GE(coincident_pairs, 2u * 200u);  // at least the duplicates placed above
    }
  }
}

TEST(NeighbourSearch, WantsListAndGroupFilteringMatchBruteForce) {
  const double radius = 2.6e-3;
  const Cloud c = awkward_cloud(radius, 0.0, 0.0, 99u, false);
  std::mt19937 rng(2024);
  std::bernoulli_distribution wants(0.7), walls(0.4);
  NeighbourSearchOptions options;
  options.radius = radius;
  options.wants_list.resize(c.size());
  options.group.resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    options.wants_list[i] = wants(rng) ? 1 : 0;
    options.group[i] = walls(rng) ? 1 : 0;
  }
  {
    NeighbourSearchOptions only_wants = options;
    only_wants.group.clear();
    expect_same_lists(c, only_wants, "wants_list");
    const NeighbourLists l = find_neighbours(c.x, c.y, only_wants);
    for (std::size_t i = 0; i < c.size(); ++i)
      if (!only_wants.wants_list[i]) { EXPECT_EQ(l.count(i), 0u); }
  }
  {
    NeighbourSearchOptions only_group = options;
    only_group.wants_list.clear();
    expect_same_lists(c, only_group, "group");
    const NeighbourLists l = find_neighbours(c.x, c.y, only_group);
    std::size_t group_one_pairs_with_other = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      for (std::uint32_t k = l.offsets[i]; k < l.offsets[i + 1]; ++k) {
        const std::uint32_t j = l.indices[k];
        EXPECT_FALSE(only_group.group[i] == 1 && only_group.group[j] == 1) << i << " " << j;
        if (only_group.group[i] == 1) ++group_one_pairs_with_other;
      }
    }
    EXPECT_GT(group_one_pairs_with_other, 0u);  // group-1 particles still see group-0 ones
  }
  expect_same_lists(c, options, "wants_list and group");
  // Filtering only removes pairs: the filtered lists are subsets of the plain ones.
  NeighbourSearchOptions plain;
  plain.radius = radius;
  const NeighbourLists all = find_neighbours(c.x, c.y, plain);
  const NeighbourLists filtered = find_neighbours(c.x, c.y, options);
  EXPECT_LT(filtered.pairs(), all.pairs());
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto a = sorted_list(all, i), f = sorted_list(filtered, i);
    EXPECT_TRUE(std::includes(a.begin(), a.end(), f.begin(), f.end()));
  }
}

// The contract is every j with |x_i - x_j| < radius, to the last bit: a particle one ulp below a cell
// edge and a partner one ulp below the previous edge are (radius - 2 ulp) apart and must be found.
TEST(NeighbourSearch, MatchesBruteForceOneUlpFromCellEdges) {
  for (double radius : {3.2e-3, 1.0, 0.1}) {
    for (const auto& shift : {std::pair{0.0, 0.0}, std::pair{-0.37, 12.3}}) {
      const Cloud c = awkward_cloud(radius, shift.first * radius, shift.second * radius, 7u, true);
      NeighbourSearchOptions options;
      options.radius = radius;
      expect_same_lists(c, options, radius == 0.1 ? "ulp cases, radius 0.1" : "ulp cases");
      // Smaller cells (3 and 3 of 2.6 radii per support, and the cap of 8): the same lists.
      for (double cells : {3.0, 2.6, 40.0}) {
        options.cell_size = radius / cells;
        expect_same_lists(c, options, "ulp cases, smaller cells");
      }
    }
  }
}

// Stored row by row of cells of one spacing (what the Darcy solver does each step), with a support of
// 3 spacings: cells of one spacing give the lists sorted without sorting them, the same as the brute
// force's, also for points one ulp either side of a row edge.
TEST(NeighbourSearch, LatticeRowOrderWithCellsOfOneSpacing) {
  const double spacing = 1e-3, radius = 3.0 * spacing;
  for (const auto& shift : {std::pair{0.0, 0.0}, std::pair{-0.0371, 0.0123}}) {
    Cloud c = awkward_cloud(radius, shift.first, shift.second, 11u, true);
    std::vector<std::size_t> order(c.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    const auto key = [&](std::size_t i) {
      return std::pair{std::floor(c.y[i] / spacing), std::floor(c.x[i] / spacing)};
    };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
    Cloud sorted;
    for (std::size_t i : order) sorted.add(c.x[i], c.y[i]);
    NeighbourSearchOptions options;
    options.radius = radius;
    options.cell_size = spacing;
    expect_same_lists(sorted, options, "lattice row order");
  }
}

TEST(NeighbourSearch, SingleParticleAndEmptyInput) {
  NeighbourSearchOptions options;
  options.radius = 1e-3;
  const std::vector<double> none;
  const NeighbourLists empty = find_neighbours(none, none, options);
  EXPECT_EQ(empty.offsets, std::vector<std::uint32_t>{0});
  EXPECT_TRUE(empty.indices.empty());
  EXPECT_EQ(find_neighbours_brute_force(none, none, options).offsets, std::vector<std::uint32_t>{0});

  const std::vector<double> one_x{0.25}, one_y{-3.0};
  const NeighbourLists one = find_neighbours(one_x, one_y, options);
  EXPECT_EQ(one.offsets, (std::vector<std::uint32_t>{0, 0}));
  EXPECT_TRUE(one.indices.empty());
  EXPECT_EQ(one.count(0), 0u);

  // Two coincident particles, and two exactly one radius apart (strict <: not neighbours).
  options.radius = 0.5;  // exactly representable, as are the coordinates
  const std::vector<double> px{0.0, 0.0, 5.0, 5.5}, py{0.0, 0.0, 0.0, 0.0};
  const NeighbourLists two = find_neighbours(px, py, options);
  EXPECT_EQ(two.offsets, (std::vector<std::uint32_t>{0, 1, 2, 2, 2}));
  EXPECT_EQ(two.indices, (std::vector<std::uint32_t>{1, 0}));

  options.radius = 0.0;
  EXPECT_THROW(find_neighbours(one_x, one_y, options), std::invalid_argument);
}

}  // namespace
}  // namespace lcmsph
