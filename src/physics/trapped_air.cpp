#include "physics/trapped_air.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

namespace lcmsph {

namespace {
constexpr double kAirFraction = 0.5;  // a node at least half air belongs to a region of air
// Layers of partly filled nodes round a region that are its air too (the front's cloud-in-cell smear).
// One: a second took in the bulk's cloud-in-cell noise behind the front (air of nodes inside the
// resin), and the weakly compressible front then felt 90-93 % of the air's pressure instead of 97-100 %.
constexpr int kRingLayers = 1;
}  // namespace

struct TrappedAir::Region {
  std::vector<long> nodes;  // mostly air
  std::vector<long> ring;   // partly filled, next to them (8-neighbours), claimed by no other region
  bool vented = false;       // on a vent's line: its air leaves
  bool gap = false;          // neither enclosed nor a body's: no air
  bool was_air = false;      // some node was vented air at the last update
  double volume = 0.0, area = 0.0;
  double front_length = 0.0; // its nodes next to a cavity node outside it, times dx
  std::map<int, double> shares;  // body -> its nodes of the last update in this region
};

struct TrappedAir::Regions {
  std::vector<Region> list;
  std::vector<int> region_of;   // per node, -1
  std::vector<char> in_vented;  // per node: in a vented region of never-wetted air
};

TrappedAir::TrappedAir(const AirLattice& air, double ambient_pressure, double min_volume, std::vector<double> porosity)
    : dx_(air.spacing()), nx_(air.nx()), ny_(air.ny()), ambient_pressure_(ambient_pressure), min_volume_(min_volume),
      porosity_(std::move(porosity)) {
  if (porosity_.size() != static_cast<std::size_t>(nx_ * ny_)) throw std::invalid_argument("trapped air: porosity per node");
  origin_ = air.node(0, 0) - Vec2{0.5 * dx_, 0.5 * dx_};
  body_of_node_.assign(porosity_.size(), -1);
  vented_air_.assign(porosity_.size(), 0);
  wetted_.assign(porosity_.size(), 0);
  node_pressure_.assign(porosity_.size(), 0.0);
}

long TrappedAir::node_index(Vec2 x) const {
  const long i = static_cast<long>(std::floor((x.x - origin_.x) / dx_)), j = static_cast<long>(std::floor((x.y - origin_.y) / dx_));
  return i < 0 || j < 0 || i >= nx_ || j >= ny_ ? -1 : j * nx_ + i;
}

double TrappedAir::smallest_depth() const {
  double depth = std::numeric_limits<double>::infinity();
  for (const Body& b : bodies_)
    if (b.alive() && b.front_length > 0.0) depth = std::min(depth, b.area / b.front_length);
  return depth;
}

int TrappedAir::body_at(Vec2 x) const {
  const long c = node_index(x);
  return c < 0 ? -1 : body_of_node(c);
}

double TrappedAir::gauge_pressure_at(Vec2 x) const {
  const long c = node_index(x);
  return c < 0 || node_pressure_.empty() ? 0.0 : node_pressure_[static_cast<std::size_t>(c)];
}

namespace {
// Flood fill of the 4-connected nodes from `start` for which `member` holds, marking them in `label`.
template <class Member>
std::vector<long> flood(long start, long nx, long ny, int id, std::vector<int>& label, Member member) {
  std::vector<long> nodes, stack(1, start);
  label[static_cast<std::size_t>(start)] = id;
  while (!stack.empty()) {
    const long c = stack.back();
    stack.pop_back();
    nodes.push_back(c);
    const long i = c % nx, j = c / nx;
    const long next[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
    for (const auto& q : next) {
      if (q[0] < 0 || q[1] < 0 || q[0] >= nx || q[1] >= ny) continue;
      const long d = q[1] * nx + q[0];
      if (label[static_cast<std::size_t>(d)] >= 0 || !member(d)) continue;
      label[static_cast<std::size_t>(d)] = id;
      stack.push_back(d);
    }
  }
  return nodes;
}
}  // namespace

// Which air is enclosed is decided on the nodes the resin has never covered (at least half), as the
// fill-time map's wetting: a thin channel of air along a front, or a node next to a vent the resin
// drains through, flickers about half full from step to step, and an enclosed region would open to a
// vent and close again, losing its air each time. Where a body's air is, is decided on the air now:
// the front round it moves both ways (it recedes where the resin round it is at a lower pressure than
// the air), so a body is the air of the nodes connected to its enclosed core or to its nodes of the last
// update, outside the vented regions.
TrappedAir::Regions TrappedAir::find_regions(const AirLattice& air) {
  const long total = nx_ * ny_;
  const double cell = dx_ * dx_;
  auto air_at = [&](long c) { return air.air_volume(c % nx_, c / nx_); };
  auto is_ambient = [&](long c) { return air.ambient_volume(c % nx_, c / nx_) - air_at(c) > 1e-3 * cell; };
  auto at_edge = [&](long c) { return c % nx_ == 0 || c / nx_ == 0 || c % nx_ == nx_ - 1 || c / nx_ == ny_ - 1; };
  for (long c = 0; c < total; ++c)
    if (!is_ambient(c) && air_at(c) < kAirFraction * cell) wetted_[static_cast<std::size_t>(c)] = 1;
  Regions out;
  out.in_vented.assign(static_cast<std::size_t>(total), 0);
  // The never-wetted air: vented (it reaches the ambient region behind a vent or the lattice's edge) or
  // an enclosed core.
  std::vector<int> core_label(static_cast<std::size_t>(total), -1);
  std::vector<char> in_core(static_cast<std::size_t>(total), 0);
  auto never_wetted_air = [&](long c) {
    return is_ambient(c) || (!wetted_[static_cast<std::size_t>(c)] && air_at(c) >= kAirFraction * cell);
  };
  for (long start = 0, id = 0; start < total; ++start) {
    if (core_label[static_cast<std::size_t>(start)] >= 0 || !never_wetted_air(start)) continue;
    const std::vector<long> nodes = flood(start, nx_, ny_, static_cast<int>(id++), core_label, never_wetted_air);
    const bool vented = std::any_of(nodes.begin(), nodes.end(), [&](long c) { return is_ambient(c) || at_edge(c); });
    for (long c : nodes) (vented ? out.in_vented : in_core)[static_cast<std::size_t>(c)] = 1;
  }
  // The air now: mostly air, outside the vented regions; a body's if connected to a core or to a body.
  out.region_of.assign(static_cast<std::size_t>(total), -1);
  auto enclosed_air = [&](long c) {
    return !out.in_vented[static_cast<std::size_t>(c)] && !is_ambient(c) && air_at(c) >= kAirFraction * cell;
  };
  for (long start = 0; start < total; ++start) {
    if (out.region_of[static_cast<std::size_t>(start)] >= 0 || !enclosed_air(start)) continue;
    Region r;
    r.nodes = flood(start, nx_, ny_, static_cast<int>(out.list.size()), out.region_of, enclosed_air);
    bool core = false, known = false, at_vent = false;
    for (long c : r.nodes) {
      core = core || in_core[static_cast<std::size_t>(c)];
      known = known || body_of_node_[static_cast<std::size_t>(c)] >= 0;
      r.was_air = r.was_air || vented_air_[static_cast<std::size_t>(c)];
      for (const long d : {c - 1, c + 1, c - nx_, c + nx_}) at_vent = at_vent || at_edge(c) || is_ambient(d);
    }
    // Air on a vent's line leaves through it; air that is neither enclosed nor a body's is a gap in the
    // resin (or air that has been wetted all round).
    r.vented = at_vent;
    r.gap = !core && !known;
    out.list.push_back(std::move(r));
  }
  return out;
}

// Each region's ring, volume, area and front length.
void TrappedAir::measure(Regions& regions, const AirLattice& air) const {
  auto air_at = [&](long c) { return air.air_volume(c % nx_, c / nx_); };
  auto outside_air = [&](long d) {  // vented, ambient or no air
    return regions.in_vented[static_cast<std::size_t>(d)] ||
           air.ambient_volume(d % nx_, d / nx_) - air_at(d) > 1e-3 * dx_ * dx_ || air_at(d) <= 0.0;
  };
  std::vector<int> owner(regions.region_of.size(), -1);
  for (std::size_t id = 0; id < regions.list.size(); ++id) {
    Region& r = regions.list[id];
    if (r.vented || r.gap) continue;
    std::vector<long> layer = r.nodes, next;
    for (int ring = 0; ring < kRingLayers; ++ring, layer.swap(next)) {
      next.clear();
      for (long c : layer) {
        const long i = c % nx_, j = c / nx_;
        for (long b = std::max(0L, j - 1); b <= std::min(ny_ - 1, j + 1); ++b)
          for (long a = std::max(0L, i - 1); a <= std::min(nx_ - 1, i + 1); ++a) {
            const long d = b * nx_ + a;
            if (owner[static_cast<std::size_t>(d)] >= 0 || regions.region_of[static_cast<std::size_t>(d)] >= 0 || outside_air(d))
              continue;
            owner[static_cast<std::size_t>(d)] = static_cast<int>(id);
            r.ring.push_back(d);
            next.push_back(d);
          }
      }
    }
    for (const std::vector<long>* list : {&r.nodes, &r.ring})
      for (long c : *list) {
        r.area += air_at(c);
        r.volume += porosity_[static_cast<std::size_t>(c)] * air_at(c);
      }
    for (long c : r.nodes) {
      const long i = c % nx_, j = c / nx_;
      const long next4[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      bool at_front = false;
      for (const auto& q : next4)
        at_front = at_front || (air.is_cavity(q[0], q[1]) &&
                                regions.region_of[static_cast<std::size_t>(q[1] * nx_ + q[0])] != static_cast<int>(id));
      if (at_front) r.front_length += dx_;
    }
  }
}

// Each old body's air goes to the enclosed regions that overlap it, by their volumes: to those the
// kernel resolves (larger than its support disc) and to its largest part whatever its size; parts too
// small to resolve leave their share with those (dropping them lost 1 % of a strip's air to the
// corners' flicker). The vented regions take their share, and that air leaves. Returns each region's
// air and the body it continues (`heir`, -1 for none).
std::vector<double> TrappedAir::share_air(Regions& regions, const AirLattice& air, std::vector<int>& heir) const {
  std::vector<Region>& list = regions.list;
  std::vector<int> largest(bodies_.size(), -1);
  for (std::size_t id = 0; id < list.size(); ++id) {
    Region& r = list[id];
    if (r.vented || r.gap) continue;
    for (const std::vector<long>* nodes : {&r.nodes, &r.ring})
      for (long c : *nodes)
        if (const int b = body_of_node_[static_cast<std::size_t>(c)]; b >= 0) r.shares[b] += 1.0;
    for (const auto& [b, count] : r.shares) {
      int& l = largest[static_cast<std::size_t>(b)];
      if (l < 0 || r.volume > list[static_cast<std::size_t>(l)].volume) l = static_cast<int>(id);
    }
  }
  auto takes_share = [&](std::size_t id, int b) {
    return list[id].area >= min_volume_ || largest[static_cast<std::size_t>(b)] == static_cast<int>(id);
  };
  std::vector<double> shared_volume(bodies_.size(), 0.0);
  for (std::size_t id = 0; id < list.size(); ++id)
    for (const auto& [b, count] : list[id].shares)
      if (takes_share(id, b)) shared_volume[static_cast<std::size_t>(b)] += list[id].volume;
  for (std::size_t c = 0; c < regions.region_of.size(); ++c) {
    const int b = body_of_node_[c], r = regions.region_of[c];
    if (b >= 0 && (regions.in_vented[c] || (r >= 0 && list[static_cast<std::size_t>(r)].vented)))
      shared_volume[static_cast<std::size_t>(b)] += porosity_[c] * air.air_volume(static_cast<long>(c) % nx_, static_cast<long>(c) / nx_);
  }
  std::vector<double> content(list.size(), 0.0);
  heir.assign(list.size(), -1);
  for (std::size_t id = 0; id < list.size(); ++id) {
    double best = 0.0;
    for (const auto& [b, count] : list[id].shares) {
      if (!takes_share(id, b)) continue;
      content[id] += bodies_[static_cast<std::size_t>(b)].content * list[id].volume / shared_volume[static_cast<std::size_t>(b)];
      if (count > best) best = count, heir[id] = b;
    }
  }
  return content;
}

void TrappedAir::update(const AirLattice& air, double time) {
  if (!enabled()) return;
  Regions regions = find_regions(air);
  measure(regions, air);
  std::vector<int> heir;
  std::vector<double> content = share_air(regions, air, heir);
  const std::size_t total = regions.region_of.size();
  std::vector<char> continued(bodies_.size(), 0);
  std::vector<int> next_body_of_node(total, -1);
  node_pressure_.assign(total, 0.0);
  // Regions in order of size, so that the largest part of a split body keeps its number.
  std::vector<std::size_t> order;
  for (std::size_t id = 0; id < regions.list.size(); ++id)
    if (!regions.list[id].vented && !regions.list[id].gap) order.push_back(id);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return regions.list[a].volume > regions.list[b].volume; });
  for (std::size_t id : order) {
    const Region& r = regions.list[id];
    if (r.volume <= 0.25 * dx_ * dx_) continue;  // filled (what is left of it is the front's smear)
    int b = heir[id];
    if (b < 0 && !r.shares.empty()) continue;  // a part of a body too small to resolve
    if (b < 0 || continued[static_cast<std::size_t>(b)]) {
      const bool new_air = b < 0;
      // A gap in the resin, or new air too small for the kernel to resolve.
      if (new_air && ((started_ && !r.was_air) || r.area < min_volume_)) continue;
      Body body;
      body.formed = new_air ? time : bodies_[static_cast<std::size_t>(b)].formed;
      if (new_air) content[id] = ambient_pressure_ * r.volume;
      Vec2 sum{0.0, 0.0};
      for (long c : r.nodes) sum = sum + air.node(c % nx_, c / nx_);
      body.centroid = (1.0 / static_cast<double>(r.nodes.size())) * sum;
      b = static_cast<int>(bodies_.size());
      bodies_.push_back(body);
      continued.push_back(0);
    }
    Body& body = bodies_[static_cast<std::size_t>(b)];
    continued[static_cast<std::size_t>(b)] = 1;
    body.content = content[id];
    body.volume = r.volume;
    body.area = r.area;
    body.pressure = body.content / body.volume - ambient_pressure_;
    body.front_length = r.front_length;
    for (const std::vector<long>* list : {&r.nodes, &r.ring})
      for (long c : *list) {
        next_body_of_node[static_cast<std::size_t>(c)] = b;
        node_pressure_[static_cast<std::size_t>(c)] = body.pressure;
      }
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    if (!continued[b] && bodies_[b].alive()) {
      bodies_[b].ended = time;
      bodies_[b].area = bodies_[b].volume = 0.0;
    }
  live_ = static_cast<std::size_t>(std::count_if(bodies_.begin(), bodies_.end(), [](const Body& b) { return b.alive(); }));
  body_of_node_ = std::move(next_body_of_node);
  vented_air_ = std::move(regions.in_vented);
  started_ = true;
}

nlohmann::json TrappedAir::summary_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const Body& b : bodies_) {
    const double porosity = b.volume > 0.0 ? b.volume / b.area : 0.0;
    out.push_back({{"formed_s", b.formed},
                   {"ended_s", b.alive() ? nlohmann::json(nullptr) : nlohmann::json(b.ended)},
                   {"centroid_m", {b.centroid.x, b.centroid.y}},
                   {"area_m2", b.area},
                   {"pressure_pa", b.alive() ? b.pressure : 0.0},
                   {"trapped_area_m2", porosity > 0.0 ? b.content / ambient_pressure_ / porosity : 0.0}});
  }
  return out;
}

void TrappedAir::serialise(StateArchive& a) {
  a.section("trapped_air");
  a.values(bodies_);
  live_ = static_cast<std::size_t>(std::count_if(bodies_.begin(), bodies_.end(), [](const Body& b) { return b.alive(); }));
  a.value(started_);
  const std::size_t nodes = porosity_.size();
  a.values(body_of_node_, nodes, "trapped air on another lattice");
  a.values(vented_air_, nodes, "trapped air on another lattice");
  a.values(wetted_, nodes, "trapped air on another lattice");
  a.values(node_pressure_, nodes, "trapped air on another lattice");
}

TrappedAir make_trapped_air(const AirSettings& settings, const AirLattice& air, const ParticlePreform& preform,
                            double support) {
  if (!settings.models_trapped_air() || air.empty()) return {};
  std::vector<double> porosity(static_cast<std::size_t>(air.nx() * air.ny()));
  for (long j = 0; j < air.ny(); ++j)
    for (long i = 0; i < air.nx(); ++i)
      porosity[static_cast<std::size_t>(j * air.nx() + i)] = preform.regions()[preform.region_at(air.node(i, j))].porosity;
  return TrappedAir(air, settings.ambient_pressure, std::numbers::pi * support * support, std::move(porosity));
}

}  // namespace lcmsph
