#pragma once
#include <cstdint>
#include <vector>

#include "sph/air_lattice.hpp"
#include "physics/flow_fields.hpp"
#include "case/case.hpp"
#include "sph/kernel.hpp"

namespace lcmsph {

// Eqs. (3)-(4): p_c = -2 gamma cos(theta) / r_c with r_c = sqrt(8 K / eps). Negative for a wetting resin.
double capillary_pressure_from_pores(double surface_tension, double contact_angle_deg, double permeability,
                                     double porosity);

// The case's p_c relative to ambient, the pressure at the front: 0 when off, the imposed value, or
// eqs. (3)-(4) for "auto" (whatever capillary.method carries it), from the bulk [preform].
double case_capillary_pressure(const Case& c);

// p_c at a front in the preform `preform` (a [[zone]]'s or the bulk's): eqs. (3)-(4) from its own K and
// eps for "auto" (K = sqrt(K1 K2) where anisotropic: the pore radius of the isotropic equivalent), else
// as case_capillary_pressure.
double preform_capillary_pressure(const Case& c, const PreformProperties& preform);

// Eq. (19) colour gradient at particle i: n_i = sum_j V_j (c_j - c_i) grad_i W_ij, with c = 1 for resin,
// walls and gate buffer and c = 0 for the virtual (air) particles, so only the air contributes:
// n_i = -sum_air V_a grad_i W_ia. It points into the resin.
Vec2 colour_gradient(Vec2 position, const AirLattice& air, const Kernel& kernel);

// Eq. (19) colour gradients of all resin particles into fields.normal.
// `correction` = 1 / lattice gradient moment, as for the pressure gradient: the raw sum integrates to the
// moment G (not 1) across a flat front on the lattice, which would make the capillary jump G p_c.
void compute_colour_gradients(const Particles& particles, const AirLattice& air, const Kernel& kernel,
                              double correction, FlowFields& fields);

// Eq. (18), f_s = p_c delta_s n_hat = p_c n, added as 2 p_c n / rho_i with the normals in fields.normal.
// The symmetric (momentum-conserving) pressure form needs the resin to carry the whole surface force, but
// half of the surface delta lies on the air side of the front, where no particle carries momentum: the
// factor 2 makes the resin pressure at the front p_c (eq. 6) and not p_c / 2.
void add_capillary_force(const Particles& particles, double capillary_pressure, FlowFields& fields);

// Zones whose front has another p_c than the bulk's (capillary "auto" in a zone of other K or eps):
// eq. (18) with the jump jump[region[i]], the zone's p_c less the bulk's (which the background pressure
// or add_capillary_force carries), added as 2 jump n / rho_i. No-op when `jump` is empty.
void add_zone_capillary_force(const Particles& particles, const std::vector<std::uint16_t>& region,
                              const std::vector<double>& jump, FlowFields& fields);

}  // namespace lcmsph
