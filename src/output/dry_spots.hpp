#pragma once
// Dry spots (air traps): the regions of the cavity the resin has not reached that no longer touch a
// vent. From the fill-time map's nodes after each of its updates: the unwetted nodes are grouped into
// 4-connected regions on the lattice; a region with a node next to a vent can still lose its air and
// is not a dry spot; one without is, from the update at which it is first seen so. A dry spot is
// followed from update to update by the nodes it shares with its last regions; it may shrink or split
// (its parts stay one dry spot), and it ends when its last node is wetted. Reported in summary.json
// ("dry_spots"): when each formed, where (the centroid of its nodes then), its area and its air's
// pressure over time and at the end. The air itself is the solver's (physics/trapped_air.hpp): the
// tracker reads its pressure on the spot's nodes; where the case lets trapped air escape, the resin
// fills a dry spot as if it were vented, and its area is where the air was trapped.
#include <filesystem>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "physics/trapped_air.hpp"
#include "common/state_stream.hpp"
#include "boundary/vent_outflow.hpp"
#include "geometry/mold.hpp"
#include "output/fill_time_map.hpp"
#include "common/vec2.hpp"

namespace lcmsph {

class DrySpotTracker {
 public:
  // A region smaller than `min_area` is a gap in the resin (the particles' disorder leaves single nodes
  // below half occupancy for a while), not trapped air: the kernel's support disc, pi (2h)^2, as the
  // Darcy solver's ghosts tell gaps from air (boundary/darcy_ghosts.hpp).
  DrySpotTracker(const Mold& mold, const FillTimeMap& map, double spacing, double min_area);

  // From `map` (the one it was made for: its nodes are read from it, not copied) after its update at
  // `time`, its times per node (NaN: not wetted); `air` the solver's
  // trapped air, whose pressure each spot takes (the mean over its nodes); `vents` which vents are still
  // open (a region next to a closed vent only is cut off).
  void update(const FillTimeMap& map, double time, const TrappedAir& air, const std::vector<VentRecord>& vents);
  std::size_t count() const { return spots_.size(); }
  // [{"formed_s", "centroid_m": [x, y], "area_m2" (now), "max_area_m2", "filled_s" (null while it
  //   lasts), "pressure_pa" (of its air now, relative to ambient), "area_history": [[t, A], ...],
  //   "pressure_history": [[t, p], ...]}, ...]
  nlohmann::json summary_json() const;

  // dry_spots.csv: "x_m,y_m,spot" for the nodes of each spot at the last update (its air's nodes where
  // the solver holds its air, its never-wetted nodes otherwise; spot = its index in summary_json()), so
  // that the figures can draw each spot's outline.
  void write_csv(const std::filesystem::path& file, const FillTimeMap& map) const;

  void serialise(StateArchive& a);

 private:
  struct Spot {
    double formed = 0.0, filled = -1.0;  // s; filled < 0 while it lasts
    Vec2 centroid;
    double area = 0.0, max_area = 0.0;   // m^2
    double pressure = 0.0;               // Pa, gauge
    std::vector<double> history;         // t0, A0, p0, t1, A1, p1, ...
  };
  struct Seen;
  std::vector<std::size_t> flood_unwetted(std::size_t seed, int number, const std::vector<double>& fill_times,
                                          std::vector<int>& region, const std::vector<VentRecord>& vents,
                                          bool& vented) const;
  int spot_continued_by(const std::vector<std::size_t>& members) const;
  int new_spot(const std::vector<std::size_t>& members, double time, const FillTimeMap& map);
  static void record_air(Spot& s, double time, double unwetted_area, const std::set<int>& bodies, const TrappedAir& air);
  void outline(const Seen& seen, const TrappedAir& air, const FillTimeMap& map);

  std::size_t node_count_ = 0;
  std::vector<int> neighbours_;   // 4 per node, -1 where there is none, -2 - v where vent v is
  double cell_ = 0.0, min_area_ = 0.0;
  std::vector<Spot> spots_;
  std::vector<int> spot_of_node_; // the dry spot each node belonged to at the last update, -1
  std::vector<int> outline_of_node_;  // the spot whose outline holds each node at the last update, -1
};

}  // namespace lcmsph
