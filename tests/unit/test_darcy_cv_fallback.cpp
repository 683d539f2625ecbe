// The fixed-particle Darcy solver's fallback state (the run loop's last sound state, kept every few
// steps): the particles' pressures with the rest of the solver's state, not where the nodes sit and
// what they are. Read back, the solver is where it was when the state was kept; a state kept before a
// vent re-laid the nodes is refused.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "case/case_loader.hpp"
#include "common/state_stream.hpp"
#include "solvers/fill_solver.hpp"
#include "solvers/solver_registry.hpp"

namespace {

using namespace lcmsph;

// The 1D validation strip (15 cm, a velocity gate at one end, a vent at the other) on fixed particles,
// its vent closing at 0.2 s.
Case strip_with_a_closing_vent() {
  return load_case(std::string(LCMSPH_EXAMPLES) + "/validation/strip_1d_u01.toml",
                   {"simulation.solver=\"darcy_cv\"", "vent.outlet.close_at=0.2"});
}

std::string state_of(FillSolver& solver, StateArchive::Use use) {
  StateArchive out(use);
  solver.serialise(out);
  return out.release();
}

TEST(DarcyCvFallback, HoldsThePressuresAndRestoresTheStateItWasKeptIn) {
  const Case c = strip_with_a_closing_vent();
  std::unique_ptr<FillSolver> solver = solver_entry(SolverKind::darcy_cv).make(c);
  for (int s = 0; s < 30; ++s) solver->step();
  const std::string fallback = state_of(*solver, StateArchive::Use::fallback);
  const std::string checkpoint = state_of(*solver, StateArchive::Use::checkpoint);
  const Particles kept = solver->particles();
  ASSERT_GT(kept.size(), 100u);
  const double time = solver->time(), fraction = solver->filled_fraction();
  ASSERT_GT(fraction, 0.05);
  // A node's 8 bytes of pressure instead of its 61 of particle (its fill and the rest in both).
  EXPECT_GE(checkpoint.size(), fallback.size() + 53 * kept.size()) << fallback.size() << " against " << checkpoint.size();

  for (int s = 0; s < 30; ++s) solver->step();
  ASSERT_GT(solver->filled_fraction(), fraction);
  StateArchive in(fallback);
  solver->serialise(in);
  EXPECT_TRUE(in.at_end());
  EXPECT_EQ(solver->time(), time);
  EXPECT_EQ(solver->filled_fraction(), fraction);
  const Particles& back = solver->particles();
  EXPECT_EQ(back.p, kept.p);
  EXPECT_EQ(back.x, kept.x);
  EXPECT_EQ(back.y, kept.y);
  EXPECT_EQ(back.kind, kept.kind);
  EXPECT_EQ(back.tag, kept.tag);
  EXPECT_EQ(back.m, kept.m);
  EXPECT_EQ(back.vx, kept.vx);
  EXPECT_EQ(back.vy, kept.vy);

  // The vent closed: its ambient nodes are gone, and a fallback of the nodes before cannot be read.
  solver->close_vent(0);
  ASSERT_NE(solver->particles().size(), kept.size());
  StateArchive before(fallback);
  EXPECT_THROW(solver->serialise(before), CheckpointError);
}

}  // namespace
