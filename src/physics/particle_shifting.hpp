#pragma once
// Particle shifting (Lind et al. 2012, Fickian form): after each step every resin particle moves by
//   dr_i = -A h |v_i| dt grad C_i,  grad C_i = sum_j V_j grad_i W_ij,
// with only the part along the surface kept where the virtual air or the ambient region behind a vent
// lies in the support (Lind et al. 2012), so the front is not dragged ahead of the resin. Without it the particles of a Darcy flow
// drift from the square lattice into zig-zag rows, their geometric volume parts from m/rho, and the
// pressure gradient needed to push them through the preform is misjudged by several per cent (measured
// on the 1D strip: +4.7 % inlet pressure at 0.019 m). The shift is a rearrangement along the flow's own
// time scale (A = 2: a particle spacing of correction per few spacings of travel), not a transport.
#include "sph/air_lattice.hpp"
#include "physics/flow_fields.hpp"
#include "sph/kernel.hpp"
#include "sph/pair_kernels.hpp"

namespace lcmsph {

void compute_shifting_gradient(const Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                               const AirLattice& air, const Kernel& kernel, FlowFields& fields);

// Moves each resin particle by -A h |v_i| dt grad C_i (grad C in grad_x, grad_y); `max_shift` caps one
// step's move. Returns the largest move made. Shared by both solvers' shiftings.
double move_by_shift(Particles& particles, const std::vector<double>& grad_x, const std::vector<double>& grad_y,
                     double coefficient, double h, double dt, double max_shift);

// Moves the resin by the shift; `max_shift` caps one step's move (a safety bound, not a tuning knob).
// Returns the largest move made.
double apply_particle_shifting(Particles& particles, const FlowFields& fields, double coefficient, double h,
                             double dt, double max_shift);

}  // namespace lcmsph
