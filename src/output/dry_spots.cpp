#include "output/dry_spots.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "common/atomic_file.hpp"

namespace lcmsph {

namespace {
constexpr std::size_t kMaxHistory = 400;  // area samples kept per dry spot (thinned by halves beyond)
}

DrySpotTracker::DrySpotTracker(const Mold& mold, const FillTimeMap& map, double dx, double min_area)
    : node_count_(map.size()), neighbours_(4 * map.size(), -1), cell_(dx * dx), min_area_(min_area),
      spot_of_node_(map.size(), -1) {
  std::map<std::pair<long, long>, int> index;
  auto key = [dx](Vec2 p) { return std::pair<long, long>{std::lround(p.x / dx - 0.5), std::lround(p.y / dx - 0.5)}; };
  for (std::size_t k = 0; k < node_count_; ++k) index[key(map.node(k))] = static_cast<int>(k);
  const Vec2 step[4] = {{dx, 0.0}, {-dx, 0.0}, {0.0, dx}, {0.0, -dx}};
  for (std::size_t k = 0; k < node_count_; ++k) {
    for (int d = 0; d < 4; ++d) {
      const Vec2 q = map.node(k) + step[d];
      const auto found = index.find(key(q));
      int& neighbour = neighbours_[4 * k + static_cast<std::size_t>(d)];
      if (found != index.end()) neighbour = found->second;
      else if (const int vent = mold.vent_region(q, dx); vent >= 0) neighbour = -2 - vent;
    }
  }
}

// What one update finds of the spots: their nodes now, which of them are still there, their area in
// never-wetted nodes and the bodies of trapped air in them.
struct DrySpotTracker::Seen {
  std::vector<int> spot_of_node;        // -1 where no spot is
  std::vector<char> present;            // per spot
  std::vector<double> area;             // per spot, m^2
  std::vector<std::set<int>> bodies;    // per spot: the trapped air's bodies in it
  void add_spot() {
    present.push_back(0);
    area.push_back(0.0);
    bodies.emplace_back();
  }
};

void DrySpotTracker::update(const FillTimeMap& map, double time, const TrappedAir& air,
                            const std::vector<VentRecord>& vents) {
  if (map.size() != node_count_) throw std::invalid_argument("DrySpotTracker::update: not the fill map it was made for");
  const std::vector<double>& fill_times = map.fill_times();
  const std::size_t n = node_count_;
  Seen seen{std::vector<int>(n, -1), std::vector<char>(spots_.size(), 0), std::vector<double>(spots_.size(), 0.0),
            std::vector<std::set<int>>(spots_.size())};
  std::vector<int> region(n, -1);
  int regions = 0;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (!std::isnan(fill_times[seed]) || region[seed] >= 0) continue;
    bool vented = false;
    const std::vector<std::size_t> members = flood_unwetted(seed, regions++, fill_times, region, vents, vented);
    if (vented) continue;
    int id = spot_continued_by(members);
    if (id < 0 && static_cast<double>(members.size()) * cell_ < min_area_) continue;  // a gap in the resin
    if (id < 0) {
      id = new_spot(members, time, map);
      seen.add_spot();
    }
    const auto spot = static_cast<std::size_t>(id);
    seen.present[spot] = 1;
    seen.area[spot] += static_cast<double>(members.size()) * cell_;
    for (std::size_t k : members) {
      seen.spot_of_node[k] = id;
      if (const int b = air.body_at(map.node(k)); b >= 0) seen.bodies[spot].insert(b);
    }
  }
  for (std::size_t id = 0; id < spots_.size(); ++id)
    if (seen.present[id]) record_air(spots_[id], time, seen.area[id], seen.bodies[id], air);
  outline(seen, air, map);
  // Spots with no region left are filled.
  for (std::size_t id = 0; id < spots_.size(); ++id) {
    Spot& s = spots_[id];
    if (seen.present[id] || s.filled >= 0.0) continue;
    s.filled = time;
    s.area = s.pressure = 0.0;
    s.history.insert(s.history.end(), {time, 0.0, 0.0});
  }
  spot_of_node_ = std::move(seen.spot_of_node);
}

// The 4-connected region of never-wetted nodes round `seed`, numbered `number` in `region`; `vented`
// when one of its nodes is next to a vent that is open.
std::vector<std::size_t> DrySpotTracker::flood_unwetted(std::size_t seed, int number, const std::vector<double>& fill_times,
                                                        std::vector<int>& region, const std::vector<VentRecord>& vents,
                                                        bool& vented) const {
  std::vector<std::size_t> members;
  std::vector<std::size_t> stack{seed};
  region[seed] = number;
  while (!stack.empty()) {
    const std::size_t k = stack.back();
    stack.pop_back();
    members.push_back(k);
    for (int d = 0; d < 4; ++d) {
      const int m = neighbours_[4 * k + static_cast<std::size_t>(d)];
      if (m <= -2) vented = vented || vents[static_cast<std::size_t>(-2 - m)].open();
      if (m < 0 || region[static_cast<std::size_t>(m)] >= 0 || !std::isnan(fill_times[static_cast<std::size_t>(m)])) continue;
      region[static_cast<std::size_t>(m)] = number;
      stack.push_back(static_cast<std::size_t>(m));
    }
  }
  return members;
}

// The spot a region continues: the one most of its nodes belonged to at the last update (a spot that
// splits keeps all its parts: its area is theirs together); -1 for none.
int DrySpotTracker::spot_continued_by(const std::vector<std::size_t>& members) const {
  std::map<int, std::size_t> overlap;
  for (std::size_t k : members)
    if (spot_of_node_[k] >= 0) ++overlap[spot_of_node_[k]];
  int id = -1;
  std::size_t best = 0;
  for (const auto& [spot, count] : overlap)
    if (count > best) id = spot, best = count;
  return id;
}

int DrySpotTracker::new_spot(const std::vector<std::size_t>& members, double time, const FillTimeMap& map) {
  Spot& s = spots_.emplace_back();
  s.formed = time;
  Vec2 sum{0.0, 0.0};
  for (std::size_t k : members) sum = sum + map.node(k);
  s.centroid = (1.0 / static_cast<double>(members.size())) * sum;  // where it was trapped
  return static_cast<int>(spots_.size() - 1);
}

// With trapped air, the spot is its air: the bodies' area (the air lattice's, which follows the front
// both ways) and their pressure; the never-wetted nodes' area otherwise. A change goes into the
// spot's history, thinned by halves beyond kMaxHistory samples.
void DrySpotTracker::record_air(Spot& s, double time, double unwetted_area, const std::set<int>& bodies,
                                const TrappedAir& air) {
  double area = unwetted_area, pressure = 0.0;
  double body_area = 0.0, weighted = 0.0;
  for (int b : bodies) {
    const TrappedAir::Body& body = air.bodies()[static_cast<std::size_t>(b)];
    body_area += body.area;
    weighted += body.area * body.pressure;
  }
  if (body_area > 0.0) area = body_area, pressure = weighted / body_area;
  if (s.history.empty() || area != s.area || pressure != s.pressure) {
    s.history.insert(s.history.end(), {time, area, pressure});
    if (s.history.size() > 3 * kMaxHistory) {  // keep every other sample and the last
      std::vector<double> thinned;
      for (std::size_t e = 0; e + 2 < s.history.size(); e += 6)
        thinned.insert(thinned.end(), {s.history[e], s.history[e + 1], s.history[e + 2]});
      thinned.insert(thinned.end(), {time, area, pressure});
      s.history = std::move(thinned);
    }
  }
  s.area = area;
  s.pressure = pressure;
  s.max_area = std::max(s.max_area, area);
}

// The outlines: the spot's air where the solver holds it, its never-wetted nodes otherwise.
void DrySpotTracker::outline(const Seen& seen, const TrappedAir& air, const FillTimeMap& map) {
  std::map<int, int> spot_of_body;
  for (std::size_t id = 0; id < spots_.size(); ++id)
    for (int b : seen.bodies[id]) spot_of_body[b] = static_cast<int>(id);
  outline_of_node_.assign(node_count_, -1);
  for (std::size_t k = 0; k < node_count_; ++k) {
    const int b = air.body_at(map.node(k));
    if (const auto found = spot_of_body.find(b); b >= 0 && found != spot_of_body.end()) outline_of_node_[k] = found->second;
    else if (const int id = seen.spot_of_node[k]; id >= 0 && seen.bodies[static_cast<std::size_t>(id)].empty())
      outline_of_node_[k] = id;
  }
}

nlohmann::json DrySpotTracker::summary_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const Spot& s : spots_) {
    nlohmann::json history = nlohmann::json::array(), pressures = nlohmann::json::array();
    for (std::size_t e = 0; e + 2 < s.history.size(); e += 3) {
      history.push_back({s.history[e], s.history[e + 1]});
      pressures.push_back({s.history[e], s.history[e + 2]});
    }
    out.push_back({{"formed_s", s.formed},
                   {"centroid_m", {s.centroid.x, s.centroid.y}},
                   {"area_m2", s.area},
                   {"max_area_m2", s.max_area},
                   {"filled_s", s.filled >= 0.0 ? nlohmann::json(s.filled) : nlohmann::json(nullptr)},
                   {"pressure_pa", s.pressure},
                   {"area_history", history},
                   {"pressure_history", pressures}});
  }
  return out;
}

void DrySpotTracker::write_csv(const std::filesystem::path& file, const FillTimeMap& map) const {
  std::string text = "x_m,y_m,spot\n";
  for (std::size_t k = 0; k < outline_of_node_.size(); ++k) {
    if (outline_of_node_[k] < 0) continue;
    const Vec2 x = map.node(k);
    text += fmt::format("{},{},{}\n", x.x, x.y, outline_of_node_[k]);
  }
  write_file_atomically(file, text);
}

void DrySpotTracker::serialise(StateArchive& a) {
  a.section("dry_spots");
  a.each(spots_, [](StateArchive& archive, Spot& s) {
    for (double* v : {&s.formed, &s.filled, &s.centroid.x, &s.centroid.y, &s.area, &s.max_area, &s.pressure})
      archive.value(*v);
    archive.values(s.history);
  });
  a.values(spot_of_node_, node_count_, "another cavity's node count");
}

}  // namespace lcmsph
