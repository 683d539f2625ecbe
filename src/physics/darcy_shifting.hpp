#pragma once
// Particle shifting for the Darcy-projection solver (Lind et al. 2012, Fickian form):
//   dr_i = -A h |v_i| dt grad C_i,   grad C_i = sum_j V_j grad_i W_ij,
// with C the concentration of resin, walls and gate buffers only. A Darcy flow stretches its particle
// lattice (a radial flow spreads the rows tangentially as r / r0) and the gaps it opens would read as
// air; the concentration without the ghosts sees them and the shift fills them. At the front (a
// fully empty node within the support) only the part of the shift across the flow is kept: the front
// is an isobar, normal to v, and a shift along v would move it ahead of the resin.
#include "physics/flow_fields.hpp"
#include "physics/permeability_tensor.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

// Moves the resin; `empty_ghost_mass` is the mass of a ghost of a fully empty node. Returns the
// largest move, which `max_shift` caps.
// `anisotropy` (empty: isotropic): per particle k / sqrt(det k), by which grad C is multiplied. The
// shift is a diffusion of the particles, and so carries resin by itself: isotropic, it rounds the
// elliptical front of an orthotropic preform (radial injection at K1/K2 = 2: the front's axis ratio
// 1.9 % below the finite-volume oracle's at rf = 4.5 r0); with the medium's anisotropy it is isotropic
// in the coordinates in which the flow is. Not within a support of a wall: there the tensor turns the
// front's shift along the wall partly into it (a 1D strip with K1 at 30 degrees lost 1.5 % of its
// resin through the walls by 0.8 of its length; none with the isotropic shift there).
double shift_darcy_particles(Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                             double coefficient, double h, double dt, double empty_ghost_mass, double max_shift,
                             const std::vector<Tensor2>& anisotropy, double first_row_wall_pull,
                             std::vector<double>& scratch_x, std::vector<double>& scratch_y);

// |sum_j V_j grad_i W_ij| over the walls for a particle of the lattice's first row next to a straight
// wall of `layers` rows (0.5 dx from the wall's surface). A particle nearer to a wall than that is not
// shifted further into it: the shift at a front that meets a wall at an angle (the trailing edge of a
// front that a race-tracking channel leads) sank the particle next to the wall into it, shift by
// shift, until the leak check removed it (20 particles on a 10 x 2.5 cm plate with a 10 K channel).
// Guarding every particle next to a wall instead holds the front off the walls (case 1's fill-time
// map: mean |dt| against the oracle 0.038 -> 0.056 s).
double first_row_wall_pull(const Kernel& kernel, double spacing, int layers);

}  // namespace lcmsph
