#pragma once
// Vents: boundary segments where air, and then resin, leaves the mold. Resin that has crossed a vent
// line has left the mold: its volume is counted as vented.
//
// The Darcy solver removes it at once: its vent ghosts hold p = 0 at the line. The weakly compressible
// solver keeps it for a kernel support beyond the line as a vent buffer (ParticleKind::outlet), which
// moves on with the resin's velocity and carries the pressure continued to p = 0 at the vent line,
// p_b = (rho g - D v) . (x_b - x_line). Without the buffer the resin next to a vent saw a one-sided
// support: the symmetric pressure gradient then pinned p = 0 on the last resin layer instead of the
// line, which left that layer in tension (about -900 Pa on case 1 at 2 mm) and held the outflow back
// (docs/numerics.md, "Outflow through a vent").
#include <cstddef>
#include <limits>
#include <vector>

#include "geometry/mold.hpp"
#include "physics/flow_fields.hpp"
#include "physics/model_parameters.hpp"
#include "sph/pair_kernels.hpp"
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

// Per vent, in the case's order: the resin that has left through it, when resin first did, and when it
// was clamped shut (NaN: not yet).
struct VentRecord {
  double vented_volume = 0.0;  // m^2 per unit depth
  double arrival = std::numeric_limits<double>::quiet_NaN();    // s, the end of the step resin first crossed
  double closed_at = std::numeric_limits<double>::quiet_NaN();  // s
  bool open() const { return closed_at != closed_at; }
};

// Removes resin beyond a vent line (within the vent's extent, widened by half a spacing at each end).
// Returns the number removed.
std::size_t remove_vented_resin(Particles& particles, const std::vector<Opening>& vents, double spacing,
                                OutflowTotals& totals, std::vector<VentRecord>& records);

// The vent buffer: resin beyond a vent line (as remove_vented_resin finds it) becomes an outlet
// particle tagged with its vent, and is counted as vented. Returns the number converted.
std::size_t convert_vented_resin(Particles& particles, const std::vector<Opening>& vents, double spacing,
                                 OutflowTotals& totals, std::vector<VentRecord>& records);
// Marks the arrival at each vent that resin has now left through for the first time.
void record_vent_arrivals(std::vector<VentRecord>& records, double time);
// Removes the outlet particles more than `depth` (a kernel support) beyond their vent line, where no
// resin sees them. Returns the number removed.
std::size_t remove_spent_outlets(Particles& particles, const std::vector<Opening>& vents, double depth);
// Velocity (the Shepard average of the resin near it; kept where none is), pressure continued from p = 0
// at the vent line, and density by the equation of state, of every outlet particle, and its factors of
// the pair sums (set_pair_factors). Within the solver's parallel region.
// The resin volume that straddles the vent lines, for a filled fraction and a vented volume that are
// continuous in time: a particle is a parcel a spacing wide, so one centred s beyond a line (s < 0
// inside) has clamp(1/2 + s / dx, 0, 1) of its volume out. Without it a row of resin leaving through a
// vent at once made both jump (by up to 3 % of case 1's cavity at 2 mm).
struct VentStraddle {
  double resin_outside = 0.0;  // m^2: the part of the resin particles' volume already beyond a line
  double outlet_inside = 0.0;  // m^2: the part of the outlet particles' volume still inside
};
VentStraddle vent_straddle(const Particles& particles, const std::vector<Opening>& vents, double spacing);

void update_vent_buffer(Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                        const ModelParameters& model, const std::vector<Opening>& vents, FlowFields& fields);

// Removes (and counts) resin that is outside the cavity by more than `tolerance` and not at a vent or
// gate: resin that has gone through a wall. Costs a point-in-polygon test per resin particle, so the
// solver calls it when it rebuilds the neighbour lists, not every step.
std::size_t remove_leaked_resin(Particles& particles, const Mold& mold, double tolerance, OutflowTotals& totals);

}  // namespace lcmsph
