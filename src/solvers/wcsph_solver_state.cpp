// The weakly compressible solver's checkpoint state (FillSolver::save_state / load_state).
#include "checkpoint/particles_state.hpp"
#include "common/state_stream.hpp"
#include "solvers/wcsph_solver.hpp"

namespace lcmsph {

void WcsphSolver::save_state(StateWriter& out) const {
  out.section("wcsph");
  save_particles(out, particles_);
  for (double v : {dt_, time_, drift_since_rebuild_, injected_volume_, injected_mass_, initial_resin_mass_}) out.value(v);
  out.value(steps_);
  out.value(outflow_);
  out.value(lists_stale_);
  // The neighbour lists are kept between rebuilds: they are rebuilt from the same positions on load.
  if (!lists_stale_) {
    out.values(rebuild_x_);
    out.values(rebuild_y_);
  }
  trapped_air_.save_state(out);
}

void WcsphSolver::load_state(StateReader& in) {
  in.section("wcsph");
  load_particles(in, particles_);
  for (double* v : {&dt_, &time_, &drift_since_rebuild_, &injected_volume_, &injected_mass_, &initial_resin_mass_})
    in.value(*v);
  in.value(steps_);
  in.value(outflow_);
  in.value(lists_stale_);
  if (!lists_stale_) {
    in.values(rebuild_x_);
    in.values(rebuild_y_);
    if (rebuild_x_.size() != particles_.size() || rebuild_y_.size() != particles_.size())
      throw CheckpointError("checkpoint layout: neighbour-list positions of another particle count");
    const double drift = drift_since_rebuild_;
    build_lists();  // which sets the drift to 0
    drift_since_rebuild_ = drift;
  }
  trapped_air_.load_state(in);
}

}  // namespace lcmsph
