#pragma once
// The preform side of the Darcy-projection solver's setup (darcy_solver_preform.cpp): what each gate
// sees of the preform, and the directional weights of the anisotropic Laplacian per region.
#include <vector>

#include "boundary/darcy_gates.hpp"
#include "geometry/mold.hpp"
#include "physics/particle_preform.hpp"
#include "sph/kernel.hpp"

namespace lcmsph {

// The preform at each gate, from the region just inside it: its porosity, and its mobility normal to a
// segment gate (n.k.n: the gate line is an isobar, so the flux through it is k_nn |grad p|) or, round a
// port, sqrt(det k) (the mean radial mobility of an anisotropic preform).
std::vector<DarcyGates::GatePreform> gate_preforms(const Mold& mold, const ParticlePreform& preform, double dx);

// Per region, B of physics/directional_mobility (empty when every region is isotropic); throws
// std::runtime_error for a tensor the lattice cannot represent.
std::vector<Tensor2> calibrated_directions(const ParticlePreform& preform, const Kernel& kernel, double dx);

}  // namespace lcmsph
