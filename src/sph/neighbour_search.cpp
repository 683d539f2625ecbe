#include "sph/neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <omp.h>

namespace lcmsph {

namespace {

bool pair_skipped(const NeighbourSearchOptions& o, std::size_t i, std::size_t j) {
  return !o.group.empty() && o.group[i] == 1 && o.group[j] == 1;
}

// A thread's neighbour indices: room without zero-filling it (a std::vector's resize would memset
// every call's fresh buffer; measured 5x the search itself).
struct IndexBuffer {
  std::unique_ptr<std::uint32_t[]> data;
  std::size_t capacity = 0;

  void ensure(std::size_t needed, std::size_t used) {
    if (needed <= capacity) return;
    const std::size_t grown = std::max(needed, 2 * capacity);
    std::unique_ptr<std::uint32_t[]> bigger = std::make_unique_for_overwrite<std::uint32_t[]>(grown);
    std::copy_n(data.get(), used, bigger.get());
    data = std::move(bigger);
    capacity = grown;
  }
};

bool list_wanted(const NeighbourSearchOptions& o, std::size_t i) {
  return o.wants_list.empty() || o.wants_list[i] != 0;
}

// Cells `reach` of which span the radius (a hair more, so that no pair is more than `reach` cells apart
// by rounding), numbered from multiples of the cell width from the origin, so that a caller's lattice-row
// storage order is the cells' order; particles sorted by cell (a stable counting sort: ascending indices
// within a cell), with copies of their coordinates in that order, so that the scan of a cell reads
// contiguous memory.
struct CellGrid {
  double inv_cell = 0;
  long reach = 1;      // cells searched either side
  double ox = 0, oy = 0;  // where cell 0 starts: the origin, or the bounding box's corner far from it
  long ix0 = 0, iy0 = 0;  // the first cell's index from (ox, oy)
  long nx = 0, ny = 0;
  std::vector<std::uint32_t> cell_start;  // size nx*ny + 1
  std::vector<std::uint32_t> sorted;      // particle indices grouped by cell
  std::vector<double> sorted_x, sorted_y;

  long cell_x(double x) const { return std::clamp(static_cast<long>(std::floor((x - ox) * inv_cell)) - ix0, 0L, nx - 1); }
  long cell_y(double y) const { return std::clamp(static_cast<long>(std::floor((y - oy) * inv_cell)) - iy0, 0L, ny - 1); }
};

CellGrid build_grid(const std::vector<double>& x, const std::vector<double>& y, double radius, double cell_size) {
  CellGrid g;
  const std::size_t n = x.size();
  double xmin = std::numeric_limits<double>::max(), ymin = xmin;
  double xmax = std::numeric_limits<double>::lowest(), ymax = xmax;
  for (std::size_t i = 0; i < n; ++i) {
    xmin = std::min(xmin, x[i]); xmax = std::max(xmax, x[i]);
    ymin = std::min(ymin, y[i]); ymax = std::max(ymax, y[i]);
  }
  // reach cells of width w must span the radius: w = cell_size (1 + 1e-9), reach = ceil(radius / w), so
  // that a support of 3 spacings gives 3 cells of one spacing, aligned with the caller's lattice rows.
  constexpr long kMaxReach = 8;
  double width = radius * (1.0 + 1e-9);
  if (cell_size > 0.0) {
    width = cell_size * (1.0 + 1e-9);
    g.reach = std::max(1L, static_cast<long>(std::ceil(radius / width)));
    if (g.reach > kMaxReach) {
      g.reach = kMaxReach;
      width = radius / kMaxReach * (1.0 + 1e-9);
    }
  }
  g.inv_cell = 1.0 / width;
  // Cells counted from the origin are exact only while the rounding of x * inv_cell stays far below the
  // 1e-9 margin: within a million cells of it. Farther, they are counted from the bounding box (still
  // exact; the caller's row order is then merely not the cells' and the lists get sorted).
  const double extent = std::max({std::abs(xmin), std::abs(xmax), std::abs(ymin), std::abs(ymax)}) * g.inv_cell;
  if (!(extent < 1e6)) {
    g.ox = xmin;
    g.oy = ymin;
  }
  g.ix0 = static_cast<long>(std::floor((xmin - g.ox) * g.inv_cell));
  g.iy0 = static_cast<long>(std::floor((ymin - g.oy) * g.inv_cell));
  g.nx = static_cast<long>(std::floor((xmax - g.ox) * g.inv_cell)) - g.ix0 + 1;
  g.ny = static_cast<long>(std::floor((ymax - g.oy) * g.inv_cell)) - g.iy0 + 1;
  const std::size_t ncell = static_cast<std::size_t>(g.nx * g.ny);
  std::vector<std::uint32_t> cell_of(n);
  g.cell_start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = static_cast<std::uint32_t>(g.cell_y(y[i]) * g.nx + g.cell_x(x[i]));
    ++g.cell_start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) g.cell_start[c + 1] += g.cell_start[c];
  g.sorted.resize(n);
  g.sorted_x.resize(n);
  g.sorted_y.resize(n);
  std::vector<std::uint32_t> fill(g.cell_start.begin(), g.cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t at = fill[cell_of[i]]++;
    g.sorted[at] = static_cast<std::uint32_t>(i);
    g.sorted_x[at] = x[i];
    g.sorted_y[at] = y[i];
  }
  return g;
}

}  // namespace

NeighbourLists find_neighbours(const std::vector<double>& x, const std::vector<double>& y,
                               const NeighbourSearchOptions& options) {
  if (!(options.radius > 0.0)) throw std::invalid_argument("neighbour search radius must be positive");
  const std::size_t n = x.size();
  NeighbourLists lists;
  lists.offsets.assign(n + 1, 0);
  if (n == 0) return lists;
  const CellGrid grid = build_grid(x, y, options.radius, options.cell_size);
  const double r2 = options.radius * options.radius;

  // One sweep: each thread lists its contiguous block of particles into its own buffer (a static
  // schedule gives thread t the t-th block), then the buffers are copied into place in thread order.
  // The buffers are taken here, on the calling thread: taken inside the region, a worker's came from
  // its own malloc arena and stayed there once freed (glibc does not trim it with the settings hypre's
  // SuperLU_dist makes), 10 MB of the panel's resident size at 2 mm that no later allocation reused.
  const int threads = omp_get_max_threads();
  std::vector<IndexBuffer> found(static_cast<std::size_t>(threads));
  std::vector<std::size_t> found_size(found.size(), 0);
  for (IndexBuffer& buffer : found) buffer.ensure(n / found.size() * 40 + 64, 0);
  const std::uint8_t* group = options.group.empty() ? nullptr : options.group.data();
#pragma omp parallel num_threads(threads)
  {
    IndexBuffer& mine = found[static_cast<std::size_t>(omp_get_thread_num())];
    std::size_t used = 0;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (!list_wanted(options, i)) continue;
      const std::size_t first = used;
      const double xi = x[i], yi = y[i];
      const long cx = grid.cell_x(xi), cy = grid.cell_y(yi);
      const long r = grid.reach;
      const bool i_grouped = group != nullptr && group[i] == 1;
      for (long jy = std::max(0L, cy - r); jy <= std::min(grid.ny - 1, cy + r); ++jy) {
        const std::size_t row = static_cast<std::size_t>(jy * grid.nx);
        // The 2 reach + 1 cells of a row are contiguous in the sorted order: one run.
        const std::uint32_t begin = grid.cell_start[row + static_cast<std::size_t>(std::max(0L, cx - r))];
        const std::uint32_t end = grid.cell_start[row + static_cast<std::size_t>(std::min(grid.nx - 1, cx + r)) + 1];
        mine.ensure(used + (end - begin), used);
        std::uint32_t* out = mine.data.get();
        // Every candidate is written and the count advanced only for a neighbour: about half of them
        // are, so a branch here mispredicts at every other candidate (2.5x slower, measured).
        for (std::uint32_t k = begin; k < end; ++k) {
          const double dx = xi - grid.sorted_x[k], dy = yi - grid.sorted_y[k];
          const std::uint32_t j = grid.sorted[k];
          const bool skipped = i_grouped && group[j] == 1;
          out[used] = j;
          used += static_cast<std::size_t>((dx * dx + dy * dy < r2) & (j != i) & !skipped);
        }
      }
      // Sorted lists make the pair loops walk memory forwards. Already sorted when the storage is in
      // the cells' row order (cell_size): checking costs a fraction of sorting.
      std::uint32_t* list_begin = mine.data.get() + first;
      std::uint32_t* list_end = mine.data.get() + used;
      if (!std::is_sorted(list_begin, list_end)) std::sort(list_begin, list_end);
      lists.offsets[i + 1] = static_cast<std::uint32_t>(used - first);
    }
    found_size[static_cast<std::size_t>(omp_get_thread_num())] = used;
  }
  for (std::size_t i = 0; i < n; ++i) lists.offsets[i + 1] += lists.offsets[i];
  lists.indices.resize(lists.offsets[n]);
  std::size_t at = 0;
  for (std::size_t t = 0; t < found.size(); ++t) {
    std::copy_n(found[t].data.get(), found_size[t], lists.indices.begin() + static_cast<std::ptrdiff_t>(at));
    at += found_size[t];
  }
  return lists;
}

NeighbourLists find_neighbours_brute_force(const std::vector<double>& x, const std::vector<double>& y,
                                           const NeighbourSearchOptions& options) {
  const std::size_t n = x.size();
  const double r2 = options.radius * options.radius;
  NeighbourLists lists;
  lists.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (list_wanted(options, i)) {
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i || pair_skipped(options, i, j)) continue;
        const double dx = x[i] - x[j], dy = y[i] - y[j];
        if (dx * dx + dy * dy < r2) lists.indices.push_back(static_cast<std::uint32_t>(j));
      }
    }
    lists.offsets[i + 1] = static_cast<std::uint32_t>(lists.indices.size());
  }
  return lists;
}

}  // namespace lcmsph
