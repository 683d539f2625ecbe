#pragma once
// The free surface and the vents of the Darcy-projection solver, as ghost nodes. The pressure solve
// needs p = p_c at the flow front and p = 0 (ambient) at a vent. Imposing it on the front particles
// themselves would put the isobar half a spacing behind the resin's edge and leave the rows behind
// them with a kernel support cut short, which biases the SPH Laplacian there; instead the unwetted
// cavity nodes of the air lattice and the ambient nodes behind the vents within a kernel support of
// the resin become ghost nodes (kind air) whose pressure continues the resin's field linearly beyond
// the surface, so that every resin particle sees a full support and a linear field is reproduced
// exactly. The continuation uses the nearest resin particle's gradient from the previous solve
// (grad p = rho g - (eps / k) v): the field is quasi-static, and the lag only enters through the
// ghost values, the resin's own pressures being solved implicitly.
#include <cstdint>
#include <vector>

#include "sph/air_lattice.hpp"
#include "physics/trapped_air.hpp"
#include "geometry/mold.hpp"
#include "physics/permeability_tensor.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

constexpr std::int32_t kSurfaceGhostTag = -1;  // tag of a ghost of the unwetted cavity (the front's air)
constexpr std::int32_t kFillerTag = -2;  // tag of a filler node: a gap inside the resin, an unknown

// Appends a ghost (kind air) at every lattice node within `radius` of a resin particle that holds
// unwetted cavity (kSurfaceGhostTag, or kFillerTag for a thin spot with no empty node next to it; volume = its
// air volume above a quarter, scaled to a full cell) or lies behind a vent (tag = vent index, volume dx^2). Returns how many. `stamp` is scratch (one byte per lattice node).
std::size_t append_surface_ghosts(Particles& particles, const AirLattice& air, const Mold& mold, double radius,
                                  double rest_density, std::vector<std::uint8_t>& stamp);

// Removes every ghost (they are rebuilt each step).
void remove_surface_ghosts(Particles& particles);

struct SurfacePressure {
  double capillary_pressure = 0.0;  // p_c at the front, Pa relative to ambient
  double spacing = 0.0;             // dx: the front lies dx/2 ahead of the centres of its particles
  double darcy_coefficient = 0.0;   // eps mu / K: grad p = rho g - (eps mu / K) v
  Vec2 rho_g{0.0, 0.0};             // rho0 g
  // Per particle eps mu K^-1 (zoned or anisotropic preforms), in place of darcy_coefficient; may be null.
  const std::vector<Tensor2>* resistance = nullptr;
  // The air trapped in dry spots: its gauge pressure is added to p_c round each body. May be null.
  const TrappedAir* trapped_air = nullptr;
  // Zones whose front has its own p_c: p_c per region and each particle's region; the front of a ghost
  // is at the p_c of its nearest resin particle's region. May be null (capillary_pressure everywhere).
  const std::vector<double>* region_capillary = nullptr;
  const std::vector<std::uint16_t>* region = nullptr;
};

// Sets every ghost's pressure from its nearest resin particle r (through the neighbour lists):
//   unwetted cavity: p = p_c + p_air + grad p_r . (x - x_r) + (dx / 2) |grad p_r|   (the front is the
//     isobar p = p_c + p_air, p_c that of r's region, p_air the trapped air's gauge pressure at the ghost
//     (0 where vented), and its normal is -grad p / |grad p|, half a spacing ahead of r);
//   behind a vent the resin has reached (r within a spacing of the vent line): p = -s grad p_r . n,
//     s the depth behind the vent line, n its inward normal (ambient pressure on the line);
//   behind a vent not reached yet: as unwetted cavity (it is air);
//   filler nodes (unknowns): p = p_r + grad p_r . (x - x_r), the first guess of the solve.
void set_surface_ghost_pressures(Particles& particles, const NeighbourLists& lists, const Mold& mold,
                                 const SurfacePressure& surface);

}  // namespace lcmsph
