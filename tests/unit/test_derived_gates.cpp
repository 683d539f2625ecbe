// Derived parameters with the Darcy solver's gates: pressure-driven gates (the 1D Darcy estimates over
// the flow length) and gates round a circle hole (width 2 pi r). Velocity gates on the outline keep
// the weakly compressible numbers (test_physics_terms.cpp checks those exactly).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "case/case_loader.hpp"
#include "solvers/derived_parameters.hpp"

namespace lcmsph {
namespace {

// A 10 x 0.4 cm strip, the gate over the left end. eps mu / K = 0.5 * 0.1 / 1e-9 = 5e7 Pa s/m^2.
constexpr double kEps = 0.5, kMu = 0.1, kK = 1e-9, kRho = 1100, kL = 0.1, kW = 0.004;
const std::string kStrip = R"([simulation]
solver = "darcy"
end_time = 10
output_interval = 0.5
[resin]
viscosity = 0.1
density = 1100
[preform]
porosity = 0.5
permeability = 1e-9
[sph]
spacing = 0.001
[darcy]
courant = 0.2
[mold]
outline = [[0.0, 0.0], [0.1, 0.0], [0.1, 0.004], [0.0, 0.004]]
[[gate]]
name = "inlet"
from = [0.0, 0.0]
to = [0.0, 0.004]
pressure = 1e5
)";

DerivedParameters derived(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const Case c = load_case_from_string(text, "case.toml", overrides);
  return derive_parameters(c, Mold(c.mold, c.gates, c.vents));
}

void expect_all_finite(const DerivedParameters& d) {
  for (double x : {d.max_gate_velocity, d.fill_rate, d.fill_time_lower_bound, d.darcy_pressure_scale,
                   d.reynolds_number, d.model.sound_speed, d.time_step, d.darcy_time_step}) {
    EXPECT_TRUE(std::isfinite(x) && x > 0.0) << x;
  }
}

TEST(DerivedGates, PressureGateUsesTheOneDimensionalDarcyFill) {
  const DerivedParameters d = derived(kStrip);
  const double P = 1e5;
  EXPECT_TRUE(d.has_pressure_gates);
  EXPECT_NEAR(d.flow_length, kL, 1e-15);
  // t = eps mu L^2 / (2 K P) = 2.5 s; the front speed at L is K P / (eps mu L) = 0.02 m/s.
  EXPECT_NEAR(d.fill_time_lower_bound, kEps * kMu * kL * kL / (2 * kK * P), 1e-12);
  EXPECT_NEAR(d.fill_time_lower_bound, 2.5, 1e-12);
  EXPECT_NEAR(d.max_gate_velocity, kK * P / (kEps * kMu * kL), 1e-15);
  EXPECT_NEAR(d.fill_rate, kL * kW / 2.5, 1e-15);
  EXPECT_NEAR(d.darcy_pressure_scale, P, 1e-6);  // eps mu U L / K with that speed: P itself
  EXPECT_NEAR(d.reynolds_number, kRho * kEps * 0.02 * std::sqrt(kK) / kMu, 1e-15);
  // The Darcy step from the velocity scale: courant h / U, h = 1.5 dx.
  EXPECT_NEAR(d.darcy_time_step, 0.2 * 1.5e-3 / 0.02, 1e-15);
  expect_all_finite(d);
}

TEST(DerivedGates, CapillaryPressureAddsToTheDrive) {
  // The front sits at p_c: a wetting resin at -2e4 Pa is pulled in by P - p_c = 1.2e5 Pa.
  const DerivedParameters d = derived(kStrip, {"capillary.pressure=-2e4"});
  EXPECT_NEAR(d.fill_time_lower_bound, kEps * kMu * kL * kL / (2 * kK * 1.2e5), 1e-12);
  EXPECT_NEAR(d.max_gate_velocity, kK * 1.2e5 / (kEps * kMu * kL), 1e-15);
  // Non-wetting, p_c = 4e4 Pa: P - p_c = 6e4 Pa.
  EXPECT_NEAR(derived(kStrip, {"capillary.pressure=4e4"}).max_gate_velocity, kK * 6e4 / (kEps * kMu * kL), 1e-15);
}

TEST(DerivedGates, VelocityAndPressureGateRatesAdd) {
  // A second gate at 0.01 m/s over the 4 mm of the right end: its U w adds to the pressure gate's rate.
  const std::string text = kStrip + R"(
[[gate]]
name = "right"
from = [0.1, 0.0]
to = [0.1, 0.004]
velocity = 0.01
)";
  const DerivedParameters d = derived(text);
  const double pressure_rate = kL * kW / 2.5;  // the flow length is still 0.1 m
  EXPECT_NEAR(d.flow_length, kL, 1e-15);
  EXPECT_NEAR(d.fill_rate, pressure_rate + 0.01 * kW, 1e-15);
  EXPECT_NEAR(d.fill_time_lower_bound, kL * kW / d.fill_rate, 1e-12);
  EXPECT_NEAR(d.max_gate_velocity, 0.02, 1e-15);  // the larger of 0.02 and 0.01
  expect_all_finite(d);
}

TEST(DerivedGates, HoleGateWidthIsTheCircumference) {
  // A 6 x 6 cm square with a port of radius 5 mm in the middle, fed at 0.01 m/s.
  const std::string text = R"([simulation]
solver = "darcy"
end_time = 10
output_interval = 0.5
[resin]
viscosity = 0.1
density = 1100
[preform]
porosity = 0.5
permeability = 1e-9
[sph]
spacing = 0.001
[darcy]
max_time_step = 1e-3
[mold]
outline = [[0.0, 0.0], [0.06, 0.0], [0.06, 0.06], [0.0, 0.06]]
[[mold.hole]]
name = "port"
centre = [0.03, 0.03]
radius = 0.005
[[gate]]
name = "inject"
hole = "port"
velocity = 0.01
)";
  const DerivedParameters d = derived(text);
  const double r = 0.005, area = 0.06 * 0.06 - std::numbers::pi * r * r;
  EXPECT_FALSE(d.has_pressure_gates);
  EXPECT_NEAR(d.flow_length, std::hypot(0.03, 0.03) - r, 1e-15);
  EXPECT_NEAR(d.cavity_area, area, 1e-15);
  EXPECT_NEAR(d.fill_rate, 0.01 * 2 * std::numbers::pi * r, 1e-15);
  EXPECT_NEAR(d.fill_time_lower_bound, area / (0.01 * 2 * std::numbers::pi * r), 1e-9);
  EXPECT_EQ(d.max_gate_velocity, 0.01);
  EXPECT_NEAR(d.darcy_pressure_scale, kEps * kMu * 0.01 * d.flow_length / kK, 1e-6);
  EXPECT_EQ(d.darcy_time_step, 1e-3);  // courant h / (U / 2) = 0.075 s, capped by darcy.max_time_step
  expect_all_finite(d);
  // The same port driven at 2e5 Pa: the 1D estimates over the flow length, whatever the width.
  std::string pressure_text = text;
  pressure_text.replace(pressure_text.find("velocity = 0.01"), std::string("velocity = 0.01").size(),
                        "pressure = 2e5");
  const DerivedParameters p = derived(pressure_text);
  const double L = d.flow_length;
  EXPECT_TRUE(p.has_pressure_gates);
  EXPECT_NEAR(p.fill_time_lower_bound, kEps * kMu * L * L / (2 * kK * 2e5), 1e-12);
  EXPECT_NEAR(p.max_gate_velocity, kK * 2e5 / (kEps * kMu * L), 1e-15);
  expect_all_finite(p);
}

}  // namespace
}  // namespace lcmsph
