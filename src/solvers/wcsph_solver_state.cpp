// The weakly compressible solver's checkpoint state (FillSolver::serialise).
#include "common/state_stream.hpp"
#include "solvers/wcsph_solver.hpp"

namespace lcmsph {

void WcsphSolver::serialise(StateArchive& a) {
  a.section("wcsph");
  particles_.serialise(a);
  for (double* v : {&dt_, &time_, &drift_since_rebuild_}) a.value(*v);
  a.value(steps_);
  a.value(totals_);
  serialise_vents(a);
  a.value(lists_stale_);
  // The neighbour lists are kept between rebuilds: loading, they are rebuilt from the positions they
  // were built from, so that they hold the same pairs in the same order.
  if (!lists_stale_) {
    a.values(rebuild_x_, particles_.size(), "neighbour-list positions of another particle count");
    a.values(rebuild_y_, particles_.size(), "neighbour-list positions of another particle count");
    if (a.loading()) {
      const double drift = drift_since_rebuild_;
      build_lists();  // which sets the drift to 0
      drift_since_rebuild_ = drift;
    }
  }
  trapped_air_.serialise(a);
}

}  // namespace lcmsph
