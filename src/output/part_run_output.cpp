#include "output/part_run_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <iterator>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "output/part_vtp.hpp"

namespace lcmsph {

std::vector<std::string> part_timeseries_columns(const Case& c) {
  std::vector<std::string> columns = {"time_s",       "filled_fraction", "front_xmin_m", "front_xmax_m", "front_ymin_m",
                                      "front_ymax_m", "front_zmin_m",    "front_zmax_m"};
  for (const GateSpec& g : c.gates) {
    columns.push_back("p_" + g.name + "_Pa");
    columns.push_back("q_" + g.name + "_m3_s");
  }
  for (const char* extra : {"injected_volume_m3", "vented_volume_m3", "resin_volume_m3", "resin_particles",
                            "total_particles", "max_speed_m_s", "steps", "injected_mass_kg", "resin_mass_kg",
                            "vented_mass_kg", "mass_balance_error"})
    columns.emplace_back(extra);
  // A vent that can close: 1 while it is open, 0 from its closing on (as in 2D).
  for (const VentSpec& v : c.vents)
    if (v.closes()) columns.push_back("vent_" + v.name + "_open");
  return columns;
}

std::vector<double> part_timeseries_row(const PartDiagnostics& d) {
  std::vector<double> row = {d.time,        d.filled_fraction, d.front_min.x, d.front_max.x,
                             d.front_min.y, d.front_max.y,     d.front_min.z, d.front_max.z};
  for (std::size_t g = 0; g < d.gate_pressures.size(); ++g) {
    row.push_back(d.gate_pressures[g]);
    row.push_back(d.gate_flow_rates[g]);
  }
  // The balance: what came in is what is there and what left, as a share of what came in.
  const double balance = d.injected_volume > 0.0
                             ? (d.injected_volume - d.resin_volume - d.vented_volume) / d.injected_volume
                             : 0.0;
  for (double v : {d.injected_volume, d.vented_volume, d.resin_volume, static_cast<double>(d.resin_particles),
                   static_cast<double>(d.total_particles), d.max_speed, static_cast<double>(d.steps),
                   d.rest_density * d.injected_volume, d.rest_density * d.resin_volume,
                   d.rest_density * d.vented_volume, balance})
    row.push_back(v);
  return row;
}

PartFillTimes::PartFillTimes(const Particles& P, std::int32_t cavity_tag, double spacing)
    : cell_(spacing * spacing * spacing) {
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.tag[i] == cavity_tag) {
      node_.push_back(static_cast<std::uint32_t>(i));
      position_.push_back({P.x[i], P.y[i], P.z[i]});
    }
  fill_time_.assign(node_.size(), std::nan(""));
  last_fill_.assign(node_.size(), 0.0);
}

void PartFillTimes::update(const Particles& P, double time) {
  for (std::size_t k = 0; k < node_.size(); ++k) {
    const std::uint32_t i = node_[k];
    const double fill = P.m[i] / (P.rho[i] * cell_);
    if (std::isnan(fill_time_[k]) && fill >= 0.5) {
      const double tau = (0.5 - last_fill_[k]) / std::max(fill - last_fill_[k], 1e-300);
      fill_time_[k] = last_time_ + (time - last_time_) * std::clamp(tau, 0.0, 1.0);
    }
    last_fill_[k] = fill;
  }
  last_time_ = time;
}

double PartFillTimes::fill_time_of(std::uint32_t particle) const {
  const auto found = std::lower_bound(node_.begin(), node_.end(), particle);
  return found != node_.end() && *found == particle ? fill_time_[static_cast<std::size_t>(found - node_.begin())]
                                                    : std::nan("");
}

void PartFillTimes::write(const std::filesystem::path& dir) const {
  constexpr std::size_t kPiece = 1 << 20;
  AtomicFileWriter out(dir / "fill_time.csv");
  std::string text = "x_m,y_m,z_m,fill_time_s\n";
  for (std::size_t k = 0; k < node_.size(); ++k) {
    const Vec3 x = position_[k];
    if (std::isnan(fill_time_[k])) fmt::format_to(std::back_inserter(text), "{},{},{},nan\n", x.x, x.y, x.z);
    else fmt::format_to(std::back_inserter(text), "{},{},{},{}\n", x.x, x.y, x.z, fill_time_[k]);
    if (text.size() >= kPiece) {
      out.write(text);
      text.clear();
    }
  }
  out.write(text);
  out.commit();
  write_part_fill_times(dir / "fill_time.vtp", position_, fill_time_);
}

void PartFillTimes::write_surface(const std::filesystem::path& file, const SurfaceMesh& surface,
                                  const Lattice3& lattice) const {
  std::map<std::array<int, 3>, double> time_at;
  const double dx = lattice.spacing;
  auto index_of = [&](Vec3 x) {
    return std::array<int, 3>{static_cast<int>(std::floor((x.x - lattice.origin.x) / dx)),
                        static_cast<int>(std::floor((x.y - lattice.origin.y) / dx)),
                        static_cast<int>(std::floor((x.z - lattice.origin.z) / dx))};
  };
  for (std::size_t k = 0; k < node_.size(); ++k) time_at[index_of(position_[k])] = fill_time_[k];
  // The figures colour the triangles by their vertices: a large triangle of an STL or CAD face is split
  // into n^2, n its longest edge over 1.5 dx (at most 300,000 triangles in all), so that the map
  // resolves the front.
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> faces;
  const double budget = 3e5 / std::max<std::size_t>(surface.triangles.size(), 1);
  for (const auto& t : surface.triangles) {
    const Vec3 a = surface.vertices[t[0]], b = surface.vertices[t[1]], c = surface.vertices[t[2]];
    const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
    const int n = std::clamp(static_cast<int>(std::ceil(longest / (1.5 * dx))), 1,
                             std::max(1, static_cast<int>(std::sqrt(budget))));
    const auto first = static_cast<std::uint32_t>(points.size());
    auto index = [&](int i, int j) { return first + static_cast<std::uint32_t>(i * (n + 1) - i * (i - 1) / 2 + j); };
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n - i; ++j)
        points.push_back(a + (static_cast<double>(i) / n) * (b - a) + (static_cast<double>(j) / n) * (c - a));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n - i; ++j) {
        faces.push_back({index(i, j), index(i + 1, j), index(i, j + 1)});
        if (j + 1 < n - i) faces.push_back({index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)});
      }
  }
  nlohmann::json vertices = nlohmann::json::array(), times = nlohmann::json::array(),
                 triangles = nlohmann::json::array();
  for (const Vec3& v : points) {
    vertices.push_back({v.x, v.y, v.z});
    // The nearest node within two spacings that the resin reached.
    const std::array<int, 3> c = index_of(v);
    double best = 1e300, best_time = std::nan("");
    for (int dk = -2; dk <= 2; ++dk)
      for (int dj = -2; dj <= 2; ++dj)
        for (int di = -2; di <= 2; ++di) {
          const std::array<int, 3> n{c[0] + di, c[1] + dj, c[2] + dk};
          const auto found = time_at.find(n);
          if (found == time_at.end() || std::isnan(found->second)) continue;
          const double d = norm(lattice.node(n) - v);
          if (d < best && d <= 2.0 * dx) {
            best = d;
            best_time = found->second;
          }
        }
    times.push_back(std::isnan(best_time) ? nlohmann::json(nullptr) : nlohmann::json(best_time));
  }
  for (const auto& t : faces) triangles.push_back({t[0], t[1], t[2]});
  const nlohmann::json doc = {{"format", "lcmsph-surface-fill-time"}, {"version", 1}, {"vertices_m", vertices},
                              {"triangles", triangles}, {"fill_time_s", times}};
  write_file_atomically(file, doc.dump());
}

}  // namespace lcmsph
