#include "boundary/darcy_ghosts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lcmsph {

namespace {
constexpr double kAirThreshold = 0.25;  // air fraction of a node below which it is resin (bulk noise)
constexpr double kEmpty = 0.99;         // air fraction of an empty node

bool next_to_empty(const AirLattice& air, long i, long j) {
  const double cell = air.spacing() * air.spacing();
  for (long b = std::max(0L, j - 1); b <= std::min(air.ny() - 1, j + 1); ++b)
    for (long a = std::max(0L, i - 1); a <= std::min(air.nx() - 1, i + 1); ++a)
      if (air.ambient_volume(a, b) >= kEmpty * cell) return true;
  return false;
}
}  // namespace

std::size_t append_surface_ghosts(Particles& P, const AirLattice& air, const Mold& mold, double radius,
                                  double rest_density, std::vector<std::uint8_t>& stamp) {
  const long nx = air.nx(), ny = air.ny();
  stamp.assign(static_cast<std::size_t>(nx * ny), 0);
  const double r2 = radius * radius, dx = air.spacing(), cell = dx * dx;
  const std::size_t n = P.size();
  std::size_t added = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const Vec2 x{P.x[i], P.y[i]};
    long i0, i1, j0, j1;
    air.node_range(x, radius, i0, i1, j0, j1);
    for (long j = j0; j <= j1; ++j) {
      for (long k = i0; k <= i1; ++k) {
        std::uint8_t& seen = stamp[static_cast<std::size_t>(j * nx + k)];
        if (seen) continue;
        const Vec2 node = air.node(k, j);
        const Vec2 d = node - x;
        if (d.x * d.x + d.y * d.y >= r2) continue;
        seen = 1;
        const double air_volume = air.air_volume(k, j);
        const double behind_vent = air.ambient_volume(k, j) - air_volume;
        // The cloud-in-cell occupancy of resin in the bulk scatters by some per cent round 1 (the
        // particles are not on the nodes): only a node that is mostly air is air. Its ghost weight
        // tapers from half air to full air, so that a front passing a node does not switch it.
        const double weight = std::clamp((air_volume / cell - kAirThreshold) / (1.0 - kAirThreshold), 0.0, 1.0);
        if (weight > 0.0) {
          // A thin spot with no empty node next to it is a gap in the resin that a stretched particle
          // lattice has opened, not air: it becomes a filler node (tag -2), an unknown of the pressure
          // solve like resin, so the preform there conducts and no sink at p_c sits inside the resin.
          const bool filler = air_volume < kEmpty * cell && !next_to_empty(air, k, j);
          // A filler completes the medium: it carries the node's whole air volume.
          P.push_back(node.x, node.y, 0.0, 0.0, rest_density, rest_density * (filler ? air_volume : weight * cell),
                      ParticleKind::air, filler ? kFillerTag : -1);
          ++added;
        } else if (behind_vent > 1e-3 * cell) {
          const int vent = mold.vent_region(node, 1e300);
          if (vent < 0) continue;
          P.push_back(node.x, node.y, 0.0, 0.0, rest_density, rest_density * cell, ParticleKind::air, vent);
          ++added;
        }
      }
    }
  }
  return added;
}

void remove_surface_ghosts(Particles& P) {
  P.remove_if([&](std::size_t i) { return P.kind[i] == ParticleKind::air; });
}

void set_surface_ghost_pressures(Particles& P, const NeighbourLists& lists, const Mold& mold,
                                 const SurfacePressure& s) {
  const std::size_t n = P.size();
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> nearest(n, 0);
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
  for (std::size_t a = 0; a < n; ++a) {
    if (P.kind[a] != ParticleKind::air || P.tag[a] == kFillerTag) continue;
    if (!std::isfinite(best[a])) {  // no resin within reach: it takes no part in the solve
      P.p[a] = s.capillary_pressure;
      continue;
    }
    const std::size_t r = nearest[a];
    const Vec2 grad{s.rho_g.x - s.darcy_coefficient * P.vx[r], s.rho_g.y - s.darcy_coefficient * P.vy[r]};
    const Vec2 offset{P.x[a] - P.x[r], P.y[a] - P.y[r]};
    if (P.tag[a] >= 0) {
      const Opening& vent = mold.vents()[static_cast<std::size_t>(P.tag[a])];
      const double resin_depth = -dot(Vec2{P.x[r], P.y[r]} - vent.from, vent.inward_normal);
      if (resin_depth > -s.spacing) {  // the resin is at the vent: ambient pressure on its line
        const double depth = -dot(Vec2{P.x[a], P.y[a]} - vent.from, vent.inward_normal);
        P.p[a] = -depth * dot(grad, vent.inward_normal);
        continue;
      }
    }
    P.p[a] = s.capillary_pressure + dot(grad, offset) + 0.5 * s.spacing * norm(grad);
  }
}

}  // namespace lcmsph
