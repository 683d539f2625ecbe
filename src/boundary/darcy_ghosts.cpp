#include "boundary/darcy_ghosts.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>

#include <omp.h>

namespace lcmsph {

namespace {
constexpr double kAirThreshold = 0.25;  // air fraction of a node below which it is resin (bulk noise)
constexpr double kEmpty = 0.99;         // air fraction of an empty node

bool is_empty(const AirLattice& air, long i, long j) {
  return air.ambient_volume(i, j) >= kEmpty * air.spacing() * air.spacing();
}

// Empty nodes that are not air: an enclosed region of empty nodes (4-connected) with no node behind a
// vent, inside the resin, smaller than the kernel's support disc (which could not resolve it as air
// anyway: largest_gap nodes). Where the particles stream apart (beside a gate, along the wall next to
// it) a gap can open a few whole nodes; read as air it put the front pressure next to the gate (case 1
// at darcy.courant = 0.5: the gate pressure fell by a quarter for single steps, a strip of five empty
// nodes along the wall beside the gate).
std::vector<std::uint8_t> enclosed_gaps(const AirLattice& air, std::size_t largest_gap) {
  const long nx = air.nx(), ny = air.ny();
  const double cell = air.spacing() * air.spacing();
  std::vector<std::uint8_t> gap(static_cast<std::size_t>(nx * ny), 0), seen(gap.size(), 0);
  std::vector<long> component, stack;
  for (long start = 0; start < nx * ny; ++start) {
    if (seen[start] || !is_empty(air, start % nx, start / nx)) continue;
    component.clear();
    stack.assign(1, start);
    seen[start] = 1;
    bool is_air = false;
    while (!stack.empty()) {
      const long c = stack.back();
      stack.pop_back();
      component.push_back(c);
      const long i = c % nx, j = c / nx;
      if (air.ambient_volume(i, j) - air.air_volume(i, j) > 1e-3 * cell || i == 0 || j == 0 || i == nx - 1 || j == ny - 1)
        is_air = true;  // reaches the ambient region behind a vent or the lattice's edge
      const long next[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& q : next) {
        if (q[0] < 0 || q[1] < 0 || q[0] >= nx || q[1] >= ny) continue;
        const long d = q[1] * nx + q[0];
        if (seen[d] || !is_empty(air, q[0], q[1])) continue;
        seen[d] = 1;
        stack.push_back(d);
      }
      if (component.size() > largest_gap) is_air = true;
    }
    if (!is_air)
      for (const long c : component) gap[c] = 1;
  }
  return gap;
}

bool next_to_empty(const AirLattice& air, const std::vector<std::uint8_t>& gap, long i, long j) {
  for (long b = std::max(0L, j - 1); b <= std::min(air.ny() - 1, j + 1); ++b)
    for (long a = std::max(0L, i - 1); a <= std::min(air.nx() - 1, i + 1); ++a)
      if (is_empty(air, a, b) && !gap[b * air.nx() + a]) return true;
  return false;
}
}  // namespace

// The resin particles are scanned on all threads; a node becomes a ghost once, claimed by whichever
// particle reaches it first (an atomic exchange of its stamp), and its ghost depends on the node alone.
// The ghosts are appended in node order, so that the particles are the same whatever the threads did.
std::size_t append_surface_ghosts(Particles& P, const AirLattice& air, const Mold& mold, double radius,
                                  double rest_density, std::vector<std::uint8_t>& stamp) {
  const long nx = air.nx(), ny = air.ny();
  stamp.assign(static_cast<std::size_t>(nx * ny), 0);
  const double r2 = radius * radius, dx = air.spacing(), cell = dx * dx;
  const std::size_t n = P.size();
  const auto support_nodes = static_cast<std::size_t>(std::numbers::pi * r2 / cell);
  const std::vector<std::uint8_t> gap = enclosed_gaps(air, support_nodes);
  struct Ghost {
    long node;
    double mass;
    std::int32_t tag;
  };
  std::vector<std::vector<Ghost>> found;
#pragma omp parallel
  {
#pragma omp single
    found.resize(static_cast<std::size_t>(omp_get_num_threads()));
    std::vector<Ghost>& mine = found[static_cast<std::size_t>(omp_get_thread_num())];
    // One block per thread: the blocks share only the nodes along their border.
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (P.kind[i] != ParticleKind::resin) continue;
      const Vec2 x{P.x[i], P.y[i]};
      long i0, i1, j0, j1;
      air.node_range(x, radius, i0, i1, j0, j1);
      for (long j = j0; j <= j1; ++j) {
        for (long k = i0; k <= i1; ++k) {
          const long node_index = j * nx + k;
          std::atomic_ref<std::uint8_t> seen(stamp[static_cast<std::size_t>(node_index)]);
          if (seen.load(std::memory_order_relaxed) != 0) continue;
          const Vec2 node = air.node(k, j);
          const Vec2 d = node - x;
          if (d.x * d.x + d.y * d.y >= r2) continue;
          const double air_volume = air.air_volume(k, j);
          // The cloud-in-cell occupancy of resin in the bulk scatters by some per cent round 1 (the
          // particles are not on the nodes): only a node that is mostly air is air. Its ghost weight
          // tapers from half air to full air, so that a front passing a node does not switch it.
          const double weight = std::clamp((air_volume / cell - kAirThreshold) / (1.0 - kAirThreshold), 0.0, 1.0);
          const bool ambient = air.ambient_volume(k, j) - air_volume > 1e-3 * cell;
          if (weight == 0.0 && !ambient) {  // resin: no ghost; a plain store (no claim) marks it done
            seen.store(1, std::memory_order_relaxed);
            continue;
          }
          if (seen.exchange(1, std::memory_order_relaxed) != 0) continue;  // another thread's
          if (weight > 0.0) {
            // A thin spot with no empty node next to it is a gap in the resin that a stretched particle
            // lattice has opened, not air: it becomes a filler node (tag -2), an unknown of the pressure
            // solve like resin, so the preform there conducts and no sink at p_c sits inside the resin.
            // A filler completes the medium: it carries the node's whole air volume.
            const bool filler = gap[static_cast<std::size_t>(node_index)] ||
                                (air_volume < kEmpty * cell && !next_to_empty(air, gap, k, j));
            mine.push_back({node_index, rest_density * (filler ? air_volume : weight * cell), filler ? kFillerTag : kSurfaceGhostTag});
          } else {
            const int vent = mold.vent_region(node, 1e300);
            if (vent >= 0) mine.push_back({node_index, rest_density * cell, vent});
          }
        }
      }
    }
  }
  std::vector<Ghost> ghosts;
  for (const std::vector<Ghost>& part : found) ghosts.insert(ghosts.end(), part.begin(), part.end());
  std::sort(ghosts.begin(), ghosts.end(), [](const Ghost& a, const Ghost& b) { return a.node < b.node; });
  for (const Ghost& g : ghosts) {
    const Vec2 node = air.node(g.node % nx, g.node / nx);
    P.push_back(node.x, node.y, 0.0, 0.0, rest_density, g.mass, ParticleKind::air, g.tag);
  }
  return ghosts.size();
}

void remove_surface_ghosts(Particles& P) {
  P.remove_if([&](std::size_t i) { return P.kind[i] == ParticleKind::air; });
}

void set_surface_ghost_pressures(Particles& P, const NeighbourLists& lists, const Mold& mold,
                                 const SurfacePressure& s) {
  const std::size_t n = P.size();
  // The nearest resin particle of each ghost (ghosts have no lists: found from the resin's), the first
  // in storage order among equally near ones. Each thread searches its block of resin into its own
  // arrays; blocks ascend with the thread number, so a later block wins only when strictly nearer.
  std::vector<std::vector<double>> best_of;
  std::vector<std::vector<std::uint32_t>> nearest_of;
#pragma omp parallel
  {
#pragma omp single
    {
      best_of.assign(static_cast<std::size_t>(omp_get_num_threads()), std::vector<double>());
      nearest_of.assign(best_of.size(), std::vector<std::uint32_t>());
    }
    std::vector<double>& best = best_of[static_cast<std::size_t>(omp_get_thread_num())];
    std::vector<std::uint32_t>& nearest = nearest_of[static_cast<std::size_t>(omp_get_thread_num())];
    best.assign(n, std::numeric_limits<double>::infinity());
    nearest.assign(n, 0);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (P.kind[i] != ParticleKind::resin) continue;
      for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
        const std::uint32_t j = lists.indices[k];
        if (P.kind[j] != ParticleKind::air) continue;
        const double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i];
        const double d2 = dx * dx + dy * dy;
        if (d2 < best[j]) {
          best[j] = d2;
          nearest[j] = static_cast<std::uint32_t>(i);
        }
      }
    }
  }
  std::vector<double>& best = best_of[0];
  std::vector<std::uint32_t>& nearest = nearest_of[0];
  for (std::size_t t = 1; t < best_of.size(); ++t)
    for (std::size_t a = 0; a < n; ++a)
      if (best_of[t][a] < best[a]) {
        best[a] = best_of[t][a];
        nearest[a] = nearest_of[t][a];
      }
  for (std::size_t a = 0; a < n; ++a) {
    if (P.kind[a] != ParticleKind::air) continue;
    if (!std::isfinite(best[a])) {  // no resin within reach: it takes no part in the solve
      P.p[a] = s.capillary_pressure;
      continue;
    }
    const std::size_t r = nearest[a];
    const Vec2 grad = s.resistance != nullptr
                          ? s.rho_g - (*s.resistance)[r] * Vec2{P.vx[r], P.vy[r]}
                          : Vec2{s.rho_g.x - s.darcy_coefficient * P.vx[r], s.rho_g.y - s.darcy_coefficient * P.vy[r]};
    const Vec2 offset{P.x[a] - P.x[r], P.y[a] - P.y[r]};
    if (P.tag[a] == kFillerTag) {  // an unknown: the resin's field continued is its first guess
      P.p[a] = P.p[r] + dot(grad, offset);
      continue;
    }
    if (P.tag[a] >= 0) {
      const Opening& vent = mold.vents()[static_cast<std::size_t>(P.tag[a])];
      const double resin_depth = -dot(Vec2{P.x[r], P.y[r]} - vent.from, vent.inward_normal);
      if (resin_depth > -s.spacing) {  // the resin is at the vent: ambient pressure on its line
        const double depth = -dot(Vec2{P.x[a], P.y[a]} - vent.from, vent.inward_normal);
        P.p[a] = -depth * dot(grad, vent.inward_normal);
        continue;
      }
    }
    const double air = s.trapped_air != nullptr ? s.trapped_air->gauge_pressure_at({P.x[a], P.y[a]}) : 0.0;
    const double capillary = s.region_capillary != nullptr ? (*s.region_capillary)[(*s.region)[r]] : s.capillary_pressure;
    P.p[a] = capillary + air + dot(grad, offset) + 0.5 * s.spacing * norm(grad);
  }
}

}  // namespace lcmsph
