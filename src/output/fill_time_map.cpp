#include "output/fill_time_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "common/atomic_file.hpp"

namespace lcmsph {

namespace {
constexpr double kWettedOccupancy = 0.5;
}

FillTimeMap::FillTimeMap(const Mold& mold, const Lattice& lattice) : lattice_(lattice) {
  const std::vector<Vec2> nodes = seed_cavity_nodes(mold, lattice);
  const double dx = lattice.spacing;
  // The grid spans the nodes with one spare node on each side, so that deposits next to the cavity's
  // edge are kept and the grid never needs clamping.
  long imin = 0, imax = 0, jmin = 0, jmax = 0;
  std::vector<std::pair<long, long>> ij;
  ij.reserve(nodes.size());
  for (const Vec2& p : nodes) {
    const long i = std::lround((p.x - lattice.origin.x) / dx - 0.5), j = std::lround((p.y - lattice.origin.y) / dx - 0.5);
    if (ij.empty()) imin = imax = i, jmin = jmax = j;
    imin = std::min(imin, i), imax = std::max(imax, i), jmin = std::min(jmin, j), jmax = std::max(jmax, j);
    ij.emplace_back(i, j);
  }
  grid_.spacing = dx;
  grid_.origin = lattice.origin + dx * Vec2{static_cast<double>(imin - 1), static_cast<double>(jmin - 1)};
  grid_.nx = imax - imin + 3;
  grid_.ny = jmax - jmin + 3;
  grid_imin_ = imin - 1;
  grid_jmin_ = jmin - 1;
  if (static_cast<double>(grid_.nx) * static_cast<double>(grid_.ny) > 4.0e9)
    throw std::invalid_argument("fill-time map: more than 4e9 lattice nodes over the cavity's extent");
  grid_index_.reserve(nodes.size());
  for (const auto& [i, j] : ij) grid_index_.push_back(static_cast<std::uint32_t>(grid_.index(i - imin + 1, j - jmin + 1)));
  fill_times_.assign(nodes.size(), std::numeric_limits<double>::quiet_NaN());
  last_occupancy_.assign(nodes.size(), 0.0);
}

void FillTimeMap::update(const Particles& particles, double time) {
  const std::vector<double> occupancy = resin_occupancy(particles, grid_);
  for (std::size_t k = 0; k < size(); ++k) {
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

// Written in pieces of about 1 MB: the whole text was the peak memory of a large run, made at its end
// with everything else still held (on the panel at 2 mm 10 MB, 80 bytes a node).
void FillTimeMap::write_csv(const std::filesystem::path& file) const {
  constexpr std::size_t kPiece = 1 << 20;
  AtomicFileWriter out(file);
  std::string text = "x_m,y_m,fill_time_s\n";
  for (std::size_t k = 0; k < size(); ++k) {
    const Vec2 x = node(k);
    if (std::isnan(fill_times_[k])) fmt::format_to(std::back_inserter(text), "{},{},nan\n", x.x, x.y);
    else fmt::format_to(std::back_inserter(text), "{},{},{}\n", x.x, x.y, fill_times_[k]);
    if (text.size() >= kPiece) {
      out.write(text);
      text.clear();
    }
  }
  out.write(text);
  out.commit();
}

void FillTimeMap::serialise(StateArchive& a) {
  a.section("fill_time_map");
  a.values(fill_times_, size(), "a fill-time map of another node count");
  a.values(last_occupancy_, size(), "a fill-time map of another node count");
  a.value(last_time_);
}

}  // namespace lcmsph
