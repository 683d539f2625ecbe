#pragma once
// Generalised no-slip walls (Adami, Hu and Adams 2012): several layers of fixed particles whose pressure
// is extrapolated from the resin (with the gravity term) and whose velocity, in the viscous term, is the
// mirror 2 v_wall - v~ of the resin's, so that the velocity vanishes on the wall. Their density follows
// from the pressure by eq. (13), which lets the pressure term push resin back before it can cross.
#include "physics/flow_fields.hpp"
#include "physics/model_parameters.hpp"
#include "sph/pair_kernels.hpp"

namespace lcmsph {

// `normals[w]` is the wall normal of wall particle w (walls are the first particles and never move).
// Each wall particle's factors of the pair sums are set with its state (set_pair_factors).
void update_wall_particles(Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                           const ModelParameters& model, double particle_volume, const std::vector<Vec2>& normals,
                           FlowFields& fields);

}  // namespace lcmsph
