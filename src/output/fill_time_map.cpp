#include "output/fill_time_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/atomic_file.hpp"

namespace lcmsph {

namespace {
constexpr double kWettedOccupancy = 0.5;
}

FillTimeMap::FillTimeMap(const Mold& mold, const Lattice& lattice) : nodes_(seed_cavity_nodes(mold, lattice)) {
  const double dx = lattice.spacing;
  // The grid spans the nodes with one spare node on each side, so that deposits next to the cavity's
  // edge are kept and the grid never needs clamping.
  long imin = 0, imax = 0, jmin = 0, jmax = 0;
  std::vector<std::pair<long, long>> ij;
  ij.reserve(nodes_.size());
  for (const Vec2& p : nodes_) {
    const long i = std::lround((p.x - lattice.origin.x) / dx - 0.5), j = std::lround((p.y - lattice.origin.y) / dx - 0.5);
    if (ij.empty()) imin = imax = i, jmin = jmax = j;
    imin = std::min(imin, i), imax = std::max(imax, i), jmin = std::min(jmin, j), jmax = std::max(jmax, j);
    ij.emplace_back(i, j);
  }
  grid_.spacing = dx;
  grid_.origin = lattice.origin + dx * Vec2{static_cast<double>(imin - 1), static_cast<double>(jmin - 1)};
  grid_.nx = imax - imin + 3;
  grid_.ny = jmax - jmin + 3;
  for (const auto& [i, j] : ij) grid_index_.push_back(grid_.index(i - imin + 1, j - jmin + 1));
  fill_times_.assign(nodes_.size(), std::numeric_limits<double>::quiet_NaN());
  last_occupancy_.assign(nodes_.size(), 0.0);
}

void FillTimeMap::update(const Particles& particles, double time) {
  const std::vector<double> occupancy = resin_occupancy(particles, grid_);
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const double now = occupancy[grid_index_[k]];
    if (std::isnan(fill_times_[k]) && now >= kWettedOccupancy) {
      const double before = last_occupancy_[k];
      const double tau = before < kWettedOccupancy && now > before ? (kWettedOccupancy - before) / (now - before) : 1.0;
      fill_times_[k] = last_time_ + std::clamp(tau, 0.0, 1.0) * (time - last_time_);
    }
    last_occupancy_[k] = now;
  }
  last_time_ = time;
}

std::size_t FillTimeMap::wetted_nodes() const {
  return static_cast<std::size_t>(
      std::count_if(fill_times_.begin(), fill_times_.end(), [](double t) { return !std::isnan(t); }));
}

void FillTimeMap::write_csv(const std::filesystem::path& file) const {
  std::string text = "x_m,y_m,fill_time_s\n";
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    text += fmt::format("{},{},{}\n", nodes_[k].x, nodes_[k].y,
                        std::isnan(fill_times_[k]) ? std::string("nan") : fmt::format("{}", fill_times_[k]));
  }
  write_file_atomically(file, text);
}

void FillTimeMap::serialise(StateArchive& a) {
  a.section("fill_time_map");
  a.values(fill_times_, nodes_.size(), "a fill-time map of another node count");
  a.values(last_occupancy_, nodes_.size(), "a fill-time map of another node count");
  a.value(last_time_);
}

}  // namespace lcmsph
