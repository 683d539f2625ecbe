#pragma once
// The numbers a solver reports of its state at an output row: the filled fraction, the front's extent,
// the gates, the mass balance. Written by the time series and the summary.
#include <cstddef>
#include <vector>

#include "common/vec2.hpp"

namespace lcmsph {

struct FlowDiagnostics {
  double time = 0.0;
  double filled_fraction = 0.0;      // wetted preform area (sum of particle volumes) / cavity area
  double resin_volume = 0.0;         // m^2 per unit depth
  double front_xmin = 0.0, front_xmax = 0.0, front_ymin = 0.0, front_ymax = 0.0;  // extent incl. dx/2
  double max_density_variation = 0.0;  // max |rho - rho0| / rho0 over the resin (0: incompressible)
  double max_speed = 0.0;
  std::vector<double> gate_pressures;  // Pa relative to ambient, one per gate
  std::vector<double> gate_flow_rates; // m^2/s: resin volume per unit depth and time through each gate
  double injected_volume = 0.0;        // m^2: sum of m/rho of the particles that crossed a gate line
  double vented_volume = 0.0;
  std::size_t resin_particles = 0, total_particles = 0, leaked_particles = 0;
  Vec2 last_leak{0.0, 0.0};          // where the last leaked particle was found
  // Mass balance, kg per unit depth: initial + injected = resin + vented + leaked, exactly (particles
  // carry their mass; only the gates add resin and only the vents and the leak check remove it).
  double initial_resin_mass = 0.0, injected_mass = 0.0, resin_mass = 0.0, vented_mass = 0.0, leaked_mass = 0.0;
  // (initial + injected - resin - vented - leaked) / (initial + injected); 0 before any resin.
  double mass_balance_error() const {
    const double in = initial_resin_mass + injected_mass;
    return in > 0.0 ? (in - resin_mass - vented_mass - leaked_mass) / in : 0.0;
  }
};

}  // namespace lcmsph
