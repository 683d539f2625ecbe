#pragma once
#include "physics/flow_fields.hpp"
#include "physics/model_parameters.hpp"
#include "sph/particles.hpp"

namespace lcmsph {
// Gravity, eq. (10) fourth term divided by eps: + g.
void add_gravity(const Particles& particles, Vec2 gravity, FlowFields& fields);

// Forchheimer inertia, the last term of eq. (2) written for the interstitial velocity (docs/model.md):
// -(eps^3 F_iner / sqrt(K)) |v| v. Off when F_iner = 0, as in the paper (Re << 10).
void add_forchheimer_drag(const Particles& particles, const ModelParameters& model, FlowFields& fields);
// Zoned preforms: the forces per unit mass so far were per rho* (the solver's density, s rho); times s
// they are per the intrinsic density. Gravity is added after this.
void scale_to_intrinsic_density(const Particles& particles, FlowFields& fields);
}  // namespace lcmsph
