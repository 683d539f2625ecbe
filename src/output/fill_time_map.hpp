#pragma once
// The fill-time map: for every lattice node of the cavity, the simulated time at which the resin first
// wetted it (the picture LCM engineers read first: contour lines are front positions, a node never
// wetted is a dry spot). A node counts as wetted once the resin occupies half of its cell (cloud-in-cell
// deposit); the crossing time is interpolated linearly between two updates, so updating every few
// steps resolves it well below a step of the front.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "common/state_stream.hpp"
#include "geometry/mold.hpp"
#include "geometry/seeding.hpp"
#include "sph/cloud_in_cell.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

class FillTimeMap {
 public:
  FillTimeMap(const Mold& mold, const Lattice& lattice);

  // Deposit the resin at `time` and record the nodes that crossed half occupancy since the last update.
  void update(const Particles& particles, double time);

  std::size_t size() const { return grid_index_.size(); }
  // Node k, where the seeding put it (kept as its place on the grid: 4 bytes instead of 16).
  Vec2 node(std::size_t k) const {
    const auto g = static_cast<long>(grid_index_[k]);
    return lattice_.node(static_cast<int>(g % grid_.nx + grid_imin_), static_cast<int>(g / grid_.nx + grid_jmin_));
  }
  // Time of first wetting per node, NaN while not wetted.
  const std::vector<double>& fill_times() const { return fill_times_; }
  std::size_t wetted_nodes() const;

  // CSV "x_m,y_m,fill_time_s", one row per cavity node, "nan" for nodes never wetted; written atomically.
  void write_csv(const std::filesystem::path& file) const;

  // Checkpoints: the times found so far and the occupancy of the last update.
  void serialise(StateArchive& a);  // throws CheckpointError, reading, for another cavity's node count

 private:
  Lattice lattice_;
  NodeGrid grid_;
  long grid_imin_ = 0, grid_jmin_ = 0;  // the lattice's i and j of the grid's first node
  std::vector<std::uint32_t> grid_index_;  // of each node
  std::vector<double> fill_times_;
  std::vector<double> last_occupancy_;
  double last_time_ = 0.0;
};

}  // namespace lcmsph
