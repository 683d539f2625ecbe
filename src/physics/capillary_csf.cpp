#include "physics/capillary_csf.hpp"

#include <cmath>
#include <numbers>

namespace lcmsph {

double case_capillary_pressure(const Case& c) { return preform_capillary_pressure(c, c.preform); }

double preform_capillary_pressure(const Case& c, const PreformProperties& preform) {
  switch (c.capillary.mode) {
    case CapillaryMode::off: return 0.0;
    case CapillaryMode::fixed: return c.capillary.pressure;
    case CapillaryMode::automatic:
      return capillary_pressure_from_pores(c.resin.surface_tension, c.resin.contact_angle_deg,
                                           std::sqrt(preform.permeability * preform.permeability_2), preform.porosity);
  }
  return 0.0;
}

double capillary_pressure_from_pores(double surface_tension, double contact_angle_deg, double permeability,
                                     double porosity) {
  const double pore_radius = std::sqrt(8.0 * permeability / porosity);
  const double theta = contact_angle_deg * std::numbers::pi / 180.0;
  return -2.0 * surface_tension * std::cos(theta) / pore_radius;
}

Vec2 colour_gradient(Vec2 x, const AirLattice& air, const Kernel& kernel) {
  return air.volume_gradient(x, kernel, false);
}

void compute_colour_gradients(const Particles& P, const AirLattice& air, const Kernel& kernel, double correction,
                              FlowFields& F) {
  const std::size_t n = P.size();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const Vec2 normal = colour_gradient({P.x[i], P.y[i]}, air, kernel);
    F.normal_x[i] = correction * normal.x;
    F.normal_y[i] = correction * normal.y;
  }
}

void add_capillary_force(const Particles& P, double pc, FlowFields& F) {
  constexpr double share = 2.0;  // the resin side carries the whole surface delta (see the header)
  if (pc == 0.0) return;
  const std::size_t n = P.size();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const double scale = share * pc / P.rho[i];
    F.ax[i] += scale * F.normal_x[i];
    F.ay[i] += scale * F.normal_y[i];
  }
}

void add_zone_capillary_force(const Particles& P, const std::vector<std::uint16_t>& region,
                              const std::vector<double>& jump, FlowFields& F) {
  constexpr double share = 2.0;  // as add_capillary_force
  if (jump.empty()) return;
  const std::size_t n = P.size();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const double pc = jump[region[i]];
    if (pc == 0.0) continue;
    const double scale = share * pc / P.rho[i];
    F.ax[i] += scale * F.normal_x[i];
    F.ay[i] += scale * F.normal_y[i];
  }
}

}  // namespace lcmsph
