#pragma once
// The trapped air's pressure on the front in the weakly compressible solver (issue 6): a jump in the
// surface pressure, applied as the capillary one is (capillary_csf.hpp, eq. 18): the resin's pressure at
// the front round a body of trapped air at gauge pressure p_air is p_c + p_air, so the force is
//   f_i = 2 n_i / rho_i,   n_i = -G^-1 sum_a V_a p_air,a grad_i W_ia
// over the air nodes a of the lattice (p_air = 0 where the air is vented), G^-1 the lattice gradient
// correction: eq. (19)'s colour gradient with each node's air weighted by its pressure. It points into
// the resin: the air pushes the front back.
#include "sph/air_lattice.hpp"
#include "physics/trapped_air.hpp"
#include "physics/flow_fields.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

// Adds the force to fields.ax/ay of every resin particle (inside an OpenMP parallel region).
void add_trapped_air_force(const Particles& particles, const AirLattice& air, const TrappedAir& trapped,
                           const Kernel& kernel, double correction, FlowFields& fields);

}  // namespace lcmsph
