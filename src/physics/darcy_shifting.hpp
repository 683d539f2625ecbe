#pragma once
// Particle shifting for the Darcy-projection solver (Lind et al. 2012, Fickian form):
//   dr_i = -A h |v_i| dt grad C_i,   grad C_i = sum_j V_j grad_i W_ij,
// with C the concentration of resin, walls and gate buffers only. A Darcy flow stretches its particle
// lattice (a radial flow spreads the rows tangentially as r / r0) and the gaps it opens would read as
// air; the concentration without the ghosts sees them and the shift fills them. At the front (a
// fully empty node within the support) only the part of the shift across the flow is kept: the front
// is an isobar, normal to v, and a shift along v would move it ahead of the resin.
#include "physics/flow_fields.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

// Moves the resin; `empty_ghost_mass` is the mass of a ghost of a fully empty node. Returns the
// largest move, which `max_shift` caps.
double shift_darcy_particles(Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                             double coefficient, double h, double dt, double empty_ghost_mass, double max_shift,
                             std::vector<double>& scratch_x, std::vector<double>& scratch_y);

}  // namespace lcmsph
