#include "sph/neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <omp.h>

namespace lcmsph {

namespace {

bool pair_skipped(const NeighbourSearchOptions& o, std::size_t i, std::size_t j) {
  return !o.group.empty() && o.group[i] == 1 && o.group[j] == 1;
}

bool list_wanted(const NeighbourSearchOptions& o, std::size_t i) {
  return o.wants_list.empty() || o.wants_list[i] != 0;
}

// Cells of edge `radius` covering the bounding box; particles sorted by cell (a stable counting sort:
// ascending indices within a cell), with copies of their coordinates in that order, so that the scan
// of a cell reads contiguous memory.
struct CellGrid {
  double x0 = 0, y0 = 0, inv_cell = 0;
  long nx = 0, ny = 0;
  std::vector<std::uint32_t> cell_start;  // size nx*ny + 1
  std::vector<std::uint32_t> sorted;      // particle indices grouped by cell
  std::vector<double> sorted_x, sorted_y;

  long cell_x(double x) const { return std::clamp(static_cast<long>((x - x0) * inv_cell), 0L, nx - 1); }
  long cell_y(double y) const { return std::clamp(static_cast<long>((y - y0) * inv_cell), 0L, ny - 1); }
};

CellGrid build_grid(const std::vector<double>& x, const std::vector<double>& y, double radius) {
  CellGrid g;
  const std::size_t n = x.size();
  double xmin = std::numeric_limits<double>::max(), ymin = xmin;
  double xmax = std::numeric_limits<double>::lowest(), ymax = xmax;
  for (std::size_t i = 0; i < n; ++i) {
    xmin = std::min(xmin, x[i]); xmax = std::max(xmax, x[i]);
    ymin = std::min(ymin, y[i]); ymax = std::max(ymax, y[i]);
  }
  g.x0 = xmin;
  g.y0 = ymin;
  g.inv_cell = 1.0 / (radius * (1.0 + 1e-9));  // cells a hair wider than the radius: no pair two cells apart by rounding
  g.nx = std::max(1L, static_cast<long>((xmax - xmin) * g.inv_cell) + 1);
  g.ny = std::max(1L, static_cast<long>((ymax - ymin) * g.inv_cell) + 1);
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
  const CellGrid grid = build_grid(x, y, options.radius);
  const double r2 = options.radius * options.radius;

  // One sweep: each thread lists its contiguous block of particles into its own buffer (a static
  // schedule gives thread t the t-th block), then the buffers are copied into place in thread order.
  std::vector<std::vector<std::uint32_t>> found;
#pragma omp parallel
  {
#pragma omp single
    found.resize(static_cast<std::size_t>(omp_get_num_threads()));
    std::vector<std::uint32_t>& mine = found[static_cast<std::size_t>(omp_get_thread_num())];
    mine.reserve(n / found.size() * 40 + 64);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (!list_wanted(options, i)) continue;
      const std::size_t first = mine.size();
      const double xi = x[i], yi = y[i];
      const long cx = grid.cell_x(xi), cy = grid.cell_y(yi);
      for (long jy = std::max(0L, cy - 1); jy <= std::min(grid.ny - 1, cy + 1); ++jy) {
        const std::size_t row = static_cast<std::size_t>(jy * grid.nx);
        // The three cells of a row are contiguous in the sorted order: one run.
        const std::uint32_t begin = grid.cell_start[row + static_cast<std::size_t>(std::max(0L, cx - 1))];
        const std::uint32_t end = grid.cell_start[row + static_cast<std::size_t>(std::min(grid.nx - 1, cx + 1)) + 1];
        for (std::uint32_t k = begin; k < end; ++k) {
          const double dx = xi - grid.sorted_x[k], dy = yi - grid.sorted_y[k];
          if (dx * dx + dy * dy >= r2) continue;
          const std::uint32_t j = grid.sorted[k];
          if (j == i || pair_skipped(options, i, j)) continue;
          mine.push_back(j);
        }
      }
      // Sorted lists make the pair loops walk memory forwards.
      std::sort(mine.begin() + static_cast<std::ptrdiff_t>(first), mine.end());
      lists.offsets[i + 1] = static_cast<std::uint32_t>(mine.size() - first);
    }
  }
  for (std::size_t i = 0; i < n; ++i) lists.offsets[i + 1] += lists.offsets[i];
  lists.indices.resize(lists.offsets[n]);
  std::size_t at = 0;
  for (const std::vector<std::uint32_t>& block : found) {
    std::copy(block.begin(), block.end(), lists.indices.begin() + static_cast<std::ptrdiff_t>(at));
    at += block.size();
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
