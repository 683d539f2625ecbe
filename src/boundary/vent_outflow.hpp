#pragma once
// Vents: boundary segments where air, and then resin, leaves the mold. Resin that has crossed a vent
// line leaves the simulation and its volume is counted; beyond the vent there are no particles, so the
// resin at a vent sees the ambient pressure, as at a free front.
#include <cstddef>
#include <vector>

#include "geometry/mold.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

struct OutflowTotals {
  std::size_t vented_particles = 0;
  double vented_volume = 0.0;   // m^2 (per unit depth): sum of m/rho of the resin that left
  double vented_mass = 0.0;     // kg per unit depth
  std::size_t leaked_particles = 0;  // resin found outside the cavity away from any vent: must stay 0
  double leaked_mass = 0.0;          // kg per unit depth
  Vec2 last_leak{0.0, 0.0};          // where the last one was found, for the warning
};

// Removes resin beyond a vent line (within the vent's extent, widened by half a spacing at each end).
// Returns the number removed.
std::size_t remove_vented_resin(Particles& particles, const std::vector<Opening>& vents, double spacing,
                                OutflowTotals& totals);

// Removes (and counts) resin that is outside the cavity by more than `tolerance` and not at a vent or
// gate: resin that has gone through a wall. Costs a point-in-polygon test per resin particle, so the
// solver calls it when it rebuilds the neighbour lists, not every step.
std::size_t remove_leaked_resin(Particles& particles, const Mold& mold, double tolerance, OutflowTotals& totals);

}  // namespace lcmsph
