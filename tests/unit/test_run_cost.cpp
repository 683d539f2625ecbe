// The cost estimate that `check` and `run` refuse absurd cases with (issue 5): its particle count
// against the particles the solver actually seeds and the cavity's lattice, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "case/case_loader.hpp"
#include "geometry/mold.hpp"
#include "geometry/seeding.hpp"
#include "solvers/darcy_cv_solver.hpp"
#include "solvers/darcy_solver.hpp"
#include "solvers/derived_parameters.hpp"
#include "solvers/run_cost.hpp"
#include "solvers/wcsph_solver.hpp"

namespace {

using namespace lcmsph;

// A 6 cm x 4 mm strip at 1 mm, gated along its left edge: small enough to seed in a test.
const char* kStrip = R"(
[simulation]
solver = "wcsph"
end_time = 0.5
output_interval = 0.01
[resin]
viscosity = 0.1
density = 1400.0
surface_tension = 0.035
contact_angle = 40.0
[preform]
porosity = 0.5
permeability = 1e-9
[capillary]
pressure = "off"
[sph]
spacing = 1e-3
[mold]
outline = [[0.0, 0.0], [0.06, 0.0], [0.06, 0.004], [0.0, 0.004]]
[[gate]]
name = "inlet"
from = [0.0, 0.0]
to = [0.0, 0.004]
velocity = 0.1
[[vent]]
name = "outlet"
from = [0.06, 0.0]
to = [0.06, 0.004]
)";

struct Estimated {
  Case c;
  DerivedParameters d;
  RunCost cost;
};

Estimated estimate(const std::vector<std::string>& overrides = {}) {
  Case c = load_case_from_string(kStrip, "strip.toml", overrides);
  const Mold mold(c.mold, c.gates, c.vents);
  DerivedParameters d = derive_parameters(c, mold);
  const RunCost cost = estimate_run_cost(c, d);
  return {std::move(c), d, cost};
}

TEST(RunCost, ParticleCountMatchesWhatTheSolverSeedsWithinAQuarter) {
  const Estimated e = estimate();
  const WcsphSolver solver(e.c);  // walls and gate buffer
  const Mold mold(e.c.mold, e.c.gates, e.c.vents);
  const double full = static_cast<double>(solver.particles().size() +
                                          seed_cavity_nodes(mold, make_lattice(mold, e.c.sph.spacing)).size());
  EXPECT_NEAR(e.cost.particles / full, 1.0, 0.25) << e.cost.particles << " estimated, " << full << " seeded";
  EXPECT_NEAR(e.cost.steps, std::ceil(0.5 / e.d.time_step), 1.0);
  EXPECT_GT(e.cost.memory_bytes, 0.0);
  EXPECT_GT(e.cost.output_bytes, 0.0);
}

TEST(RunCost, AnOrdinaryCaseIsNotRefused) {
  const Estimated e = estimate();
  EXPECT_TRUE(cost_refusals(e.c, e.d, e.cost, 24e9, 100e9).empty());
}

TEST(RunCost, RefusesMemoryWallTimeEndTimeAndOutputBeyondTheMachine) {
  const Estimated fine = estimate({"sph.spacing=1e-7"});
  auto refusals = cost_refusals(fine.c, fine.d, fine.cost, 24e9, -1.0);
  ASSERT_FALSE(refusals.empty());
  EXPECT_EQ(refusals.front().key, "sph.spacing");
  EXPECT_NE(refusals.front().message.find("memory"), std::string::npos);

  const Estimated tiny_step = estimate({"sph.time_step=1e-30"});
  refusals = cost_refusals(tiny_step.c, tiny_step.d, tiny_step.cost, 24e9, -1.0);
  ASSERT_EQ(refusals.size(), 1u);
  EXPECT_EQ(refusals.front().key, "sph.time_step");
  EXPECT_NE(refusals.front().message.find("years"), std::string::npos);

  const Estimated long_end = estimate({"simulation.end_time=1e30"});
  refusals = cost_refusals(long_end.c, long_end.d, long_end.cost, 24e9, -1.0);
  ASSERT_FALSE(refusals.empty());
  EXPECT_EQ(refusals.front().key, "simulation.end_time");

  const Estimated chatty = estimate({"simulation.output_interval=1e-6", "simulation.end_time=0.5"});
  refusals = cost_refusals(chatty.c, chatty.d, chatty.cost, 24e9, 1e6);  // a disk with 1 MB free
  ASSERT_FALSE(refusals.empty());
  EXPECT_EQ(refusals.back().key, "simulation.output_interval");
}

TEST(RunCost, HumanReadableSizesAndDurations) {
  EXPECT_EQ(human_bytes(999.0), "999 B");
  EXPECT_EQ(human_bytes(2.5e9), "2.5 GB");
  EXPECT_EQ(human_duration(30.0), "30 s");
  EXPECT_EQ(human_duration(3.0 * 86400.0), "3 days");
  EXPECT_EQ(human_duration(HUGE_VAL), "forever");
  EXPECT_GT(physical_memory_bytes(), 1e8);
  EXPECT_GT(free_disk_bytes("/tmp/surely/not/there"), 0.0);
}

}  // namespace

namespace {

// The Darcy solver's estimate against a run of case 1 at 1 mm to 99 %: the steps (the velocity gate's
// U / 2 bounds the step) and the particle-steps (the resin grows from nothing) within 40 %.
TEST(RunCost, DarcyCase1StepsAndParticleStepsFollowARun) {
  Case c = load_case(std::string(LCMSPH_EXAMPLES) + "/darcy/case1_single_gate.toml", {});
  const Mold mold(c.mold, c.gates, c.vents);
  const DerivedParameters d = derive_parameters(c, mold);
  const RunCost cost = estimate_run_cost(c, d);
  DarcySolver s(c);
  double particle_steps = 0.0;
  while (s.filled_fraction() < c.simulation.fill_threshold && s.time() < c.simulation.end_time) {
    s.step();
    particle_steps += static_cast<double>(s.particles().size());
  }
  const double steps = static_cast<double>(s.steps());
  std::printf("[ cost ] Darcy case 1: %.0f steps, %.3g particle-steps; estimated %.0f and %.3g\n", steps,
              particle_steps, cost.steps, cost.particle_steps);
  EXPECT_NEAR(cost.steps / steps, 1.0, 0.4);
  EXPECT_NEAR(cost.particle_steps / particle_steps, 1.0, 0.4);
}

TEST(RunCost, DarcyCvCase1StepsAndParticleStepsFollowARun) {
  Case c = load_case(std::string(LCMSPH_EXAMPLES) + "/darcy/case1_single_gate.toml", {"simulation.solver=\"darcy_cv\""});
  const Mold mold(c.mold, c.gates, c.vents);
  const DerivedParameters d = derive_parameters(c, mold);
  const RunCost cost = estimate_run_cost(c, d);
  DarcyCvSolver s(c);
  double particle_steps = 0.0;
  while (s.filled_fraction() < c.simulation.fill_threshold && s.time() < c.simulation.end_time) {
    s.step();
    particle_steps += static_cast<double>(s.particles().size());
  }
  const double steps = static_cast<double>(s.steps());
  std::printf("[ cost ] darcy_cv case 1: %.0f steps, %.3g particle-steps; estimated %.0f and %.3g\n", steps,
              particle_steps, cost.steps, cost.particle_steps);
  EXPECT_NEAR(cost.steps / steps, 1.0, 0.4);
  EXPECT_NEAR(cost.particle_steps / particle_steps, 1.0, 0.4);
}

}  // namespace
