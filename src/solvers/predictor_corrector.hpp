#pragma once
// The paper's predictor-corrector time integration, eqs. (15)-(17), for a second-order system
// x' = v, v' = a(x, v), on a flat state vector (one entry per particle coordinate or scalar).
//
//   (15) predictor, with the rate at t:      v_half = v(t) + a(t) dt/2,   x_half = x(t) + v(t) dt/2
//        the rate at the half step:          a_half = a(x_half, v_half)
//   (16) corrector:                          v_c = v(t) + a_half dt/2,    x_c = x(t) + v_c dt/2
//   (17) final step:                         v(t+dt) = 2 v_c - v(t),      x(t+dt) = 2 x_c - x(t)
//
// which is v(t+dt) = v(t) + a_half dt and x(t+dt) = x(t) + v_c dt: a two-stage second-order scheme
// (the explicit midpoint rule in v). For the linear drag v' = -v/tau one step multiplies v by
// 1 - z + z^2/2 with z = dt/tau: stable for dt <= 2 tau, the drag limit of the time step (docs/model.md).
// WcsphSolver::step applies the same scheme to the particle arrays (density advanced like v).
#include <cstddef>
#include <vector>

namespace lcmsph {

// One degree of freedom of eqs. (15)-(17); the solver applies these to every particle component and
// predictor_corrector_step() below to a whole ODE system, so the tests of the latter test the former.
// Eq. (15): from the state at t (x, v) and the rate a(t), the predicted half-step state.
inline void predict_half_step(double& x, double& v, double a, double dt) {
  x += 0.5 * dt * v;
  v += 0.5 * dt * a;
}
// Eqs. (16)-(17): from the state at t (x0, v0) and the half-step rate, the state at t + dt.
// Returns the corrected half-step velocity u_c (what x moved with).
inline double correct_full_step(double x0, double v0, double a_half, double dt, double& x, double& v) {
  const double v_c = v0 + 0.5 * dt * a_half;
  const double x_c = x0 + 0.5 * dt * v_c;
  v = 2.0 * v_c - v0;
  x = 2.0 * x_c - x0;
  return v_c;
}
// A quantity with a rate only (the density of eq. 11): the same scheme without a second derivative.
inline void predict_half_step(double& q, double rate, double dt) { q += 0.5 * dt * rate; }
inline void correct_full_step(double q0, double rate_half, double dt, double& q) {
  q = 2.0 * (q0 + 0.5 * dt * rate_half) - q0;
}

struct PredictorCorrectorState {
  std::vector<double> x;  // positions (or any quantity whose rate is v)
  std::vector<double> v;  // velocities, same size as x
};

// `rate(x, v, a)` writes the acceleration a (resized to x.size() beforehand) for the state (x, v).
// It is called twice per step: at t and at the half step.
template <class Rate>
void predictor_corrector_step(PredictorCorrectorState& s, double dt, Rate rate) {
  const std::size_t n = s.x.size();
  std::vector<double> a(n, 0.0);
  rate(static_cast<const std::vector<double>&>(s.x), static_cast<const std::vector<double>&>(s.v), a);

  // Eq. (15): predictor to the half step.
  std::vector<double> x_half(s.x), v_half(s.v);
  for (std::size_t i = 0; i < n; ++i) predict_half_step(x_half[i], v_half[i], a[i], dt);
  rate(static_cast<const std::vector<double>&>(x_half), static_cast<const std::vector<double>&>(v_half), a);

  // Eqs. (16)-(17): corrected half-step state, then extrapolation to t + dt.
  for (std::size_t i = 0; i < n; ++i) correct_full_step(s.x[i], s.v[i], a[i], dt, s.x[i], s.v[i]);
}

}  // namespace lcmsph
