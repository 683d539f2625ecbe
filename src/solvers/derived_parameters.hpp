#pragma once
// The numbers a case implies before anything runs: resolution, sound speed (eq. 14), time step, the
// analytic fill-time bound and the dimensionless groups. `lcmsph check` prints them; the solver uses them.
#include <string>

#include "case/case.hpp"
#include "geometry/mold.hpp"
#include "physics/model_parameters.hpp"

namespace lcmsph {

struct DerivedParameters {
  ModelParameters model;
  double support = 0.0;               // 2h
  int wall_layers = 0;                // rows of wall particles (cover the support)
  int inlet_layers = 0;               // rows of gate buffer (at least one support deep)
  double gradient_moment = 1.0;       // lattice moment sum_j V_j (x_j - x_i)_x dW/dx_i, ideally 1
  // The velocity scale U, m/s: the largest gate velocity; a pressure gate P counts with the speed of
  // the 1D Darcy front at the flow length, K (P - p_c) / (eps mu L) (faster before: an estimate).
  double max_gate_velocity = 0.0;
  double flow_length = 0.0;           // L of eq. (14): farthest point of the mold from a gate, m
  double cavity_area = 0.0;           // m^2
  // Sum over the gates of their rates, m^2/s: U w for a velocity gate (w = 2 pi r round a hole),
  // A 2 K (P - p_c) / (eps mu L^2) for a pressure gate (the mean rate of the 1D fill over L).
  double fill_rate = 0.0;
  // A / fill_rate, s. With velocity gates only it is eq. (20), a lower bound (venting only makes it
  // longer). With a pressure gate it is an estimate, not a bound: one pressure gate alone gives the 1D
  // fill time eps mu L^2 / (2 K (P - p_c)).
  double fill_time_lower_bound = 0.0;
  bool has_pressure_gates = false;    // then fill_time_lower_bound is an estimate
  // eps mu / K over the bulk preform and the zones: the largest (K the smaller principal value; the
  // stiffest drag, for c_s and dt) and the smallest (K the larger; the fastest flow, for the velocity
  // scale of pressure gates). Both are the bulk's eps mu / K for a uniform isotropic preform.
  double max_darcy_coefficient = 0.0, min_darcy_coefficient = 0.0;
  double darcy_pressure_scale = 0.0;  // eps mu U L / K, Pa (eq. 21 over L; P - p_c for a pressure gate)
  std::string sound_speed_source;     // which term of eq. (14) set c_s, or "case"
  double time_step = 0.0;             // s, the weakly compressible solver's
  std::string time_step_limit;        // "CFL", "viscous", "force", "drag" or "case"
  // The Darcy solver's step estimated from the velocity scale: darcy.courant h / (U / 2) with velocity
  // gates, darcy.courant h / U with a pressure gate, at most darcy.max_time_step, s. The solver itself
  // follows the actual speeds.
  double darcy_time_step = 0.0;
  double darcy_relaxation_time = 0.0; // rho K / (eps mu), s
  double pore_radius = 0.0;           // r_c of eq. (4), m
  double reynolds_number = 0.0;       // rho eps U sqrt(K) / mu, U = max_gate_velocity
  double capillary_number = 0.0;      // mu U / gamma (eq. 5); 0 when gamma = 0
  double bond_number = 0.0;           // rho g r_c^2 / gamma (eq. 5 with L = r_c); 0 when gamma = 0
  long long steps_to_end = 0;
};

DerivedParameters derive_parameters(const Case& c, const Mold& mold);

// sum over a lattice of spacing dx of dx^2 (x_j - x_i)_x dW/dx_i (the xx gradient moment; 1 is exact).
double lattice_gradient_moment(KernelType type, double smoothing_ratio);

// The lattice layers that cover the kernel's support, 2 h: ceil(2 smoothing_ratio).
int support_layers(const SphSettings& sph);
// sph.wall_layers, or support_layers() where it is 0 (its default).
int wall_layers(const SphSettings& sph);

}  // namespace lcmsph
