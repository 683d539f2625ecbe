#pragma once
// Pressure of a particle that is not resin (wall or gate buffer), extrapolated from the resin around it:
//   p_t = sum_f W_tf [p_f + (rho_f g - D v_f) . (x_t - x_f)] / sum_f W_tf,
// the first-order Taylor continuation of the resin pressure with the momentum balance's gradient
// grad p = rho g - D v (D = eps mu / K). For a wall particle only the part of v along the wall counts
// (`wall_normal` given): no resin flows into a wall, so there is no Darcy gradient normal to it, as in
// Adami et al. (2012) where only the body force enters; along the wall the continuation keeps the
// pressure gradient of the resin, which a plain Shepard average would flatten next to the front. The
// gate buffer takes all of v, so that the first resin layer feels the Darcy gradient it needs
// (docs/numerics.md, "Inflow that worked"). Weights are W clipped at zero.
#include "physics/flow_fields.hpp"
#include "physics/model_parameters.hpp"
#include "sph/pair_kernels.hpp"

namespace lcmsph {

struct ExtrapolatedState {
  double pressure = 0.0;
  double vx = 0.0, vy = 0.0;  // Shepard average of the fluid velocity
  double weight = 0.0;        // sum of weights; 0 when no fluid is near
};

// `include_inlet`: take gate buffer particles as fluid too (walls next to a gate see them). Vent buffer
// particles are never taken: their pressure is the boundary value, not the resin's.
// `porous`: fields with the per-particle porosity scale and resistance of a zoned preform (then
// rho_f / s_f g - R_f v is the gradient), or nullptr (rho_f g - D v).
ExtrapolatedState extrapolate_from_fluid(const Particles& particles, const NeighbourLists& lists,
                                         const PairKernels& kernels, std::size_t target, Vec2 gravity,
                                         double darcy_coefficient, bool include_inlet,
                                         const Vec2* wall_normal = nullptr, const FlowFields* porous = nullptr);

}  // namespace lcmsph
