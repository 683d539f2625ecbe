#pragma once
// The numbers every physics term reads, derived once from the case (see solvers/derived_parameters).
#include "case/case.hpp"
#include "common/vec2.hpp"

namespace lcmsph {

struct ModelParameters {
  double rest_density = 0.0;     // rho_0, kg/m^3
  double viscosity = 0.0;        // mu, Pa s
  double porosity = 0.0;         // eps
  double permeability = 0.0;     // K, m^2
  double forchheimer = 0.0;      // F_iner of eq. (2)
  double sound_speed = 0.0;      // c_s of eq. (13), m/s
  double spacing = 0.0;          // particle spacing dx, m
  double smoothing_length = 0.0; // h, m
  double capillary_pressure = 0.0;  // p_c of eqs. (3)-(4) or imposed, Pa (0: off)
  // The pressure at rest density, from which the solver's particle pressures are measured (docs/model.md:
  // "the pressure is measured from a background pressure"): p = pressure_datum + c_s^2 (rho - rho_0).
  // A free surface of the symmetric SPH sums sits at solver pressure 0, i.e. at the datum, so with the
  // datum at p_c the front needs no surface force and the resin carries no capillary tension.
  double pressure_datum = 0.0;
  Vec2 gravity{0.0, 0.0};
  DarcyForm darcy = DarcyForm::local;
  ViscosityForm viscous = ViscosityForm::strain_rate;
  // 1 / (gradient moment of the kernel on the particle lattice): the pressure gradient of SPH on a
  // lattice is off by this factor (docs/numerics.md: 1.068 at h = dx, 0.921 at 1.2 dx, 1.021 at 1.5 dx).
  double gradient_correction = 1.0;

  // eps mu / K: in the interstitial-velocity form (docs/model.md) the Darcy drag is -(eps mu / K) v / rho
  // and the steady pressure gradient is -(eps mu / K) v.
  double darcy_coefficient() const { return porosity * viscosity / permeability; }
  // The jump from the datum to p_c that the CSF force (eq. 18) has to carry at the front.
  double capillary_jump() const { return capillary_pressure - pressure_datum; }
};

}  // namespace lcmsph
