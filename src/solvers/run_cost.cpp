#include "solvers/run_cost.hpp"

#include <sys/statvfs.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "solvers/solver_registry.hpp"

namespace lcmsph {

namespace {

// The solver's own constants (bytes per particle, throughput) are its registry entry's.
constexpr double kBaseBytes = 20e6;  // the program, MPI and hypre, before any particle
constexpr double kSnapshotBytesPerParticle = 120.0, kRowBytes = 400.0;
constexpr double kWeek = 7.0 * 24.0 * 3600.0;
constexpr double kEndTimeFactor = 1000.0;  // end times beyond this many fill estimates are refused
// The resin a filling run holds on average over its steps, as a fraction of the full cavity's (Darcy
// case 1 to 99 %: 0.65 at 1 mm; the panel at 2 mm: 0.5).
constexpr double kMeanFill = 0.6;

double perimeter(const Polygon& p) {
  double length = 0.0;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    const Vec2 a = p.points[i], b = p.points[(i + 1) % p.points.size()];
    length += std::hypot(b.x - a.x, b.y - a.y);
  }
  return length;
}

double boundary_length(const MoldGeometry& mold) {
  double length = perimeter(mold.outline);
  for (const Polygon& hole : mold.polygon_holes) length += perimeter(hole);
  for (const Circle& hole : mold.circle_holes) length += 2.0 * M_PI * hole.radius;
  return length;
}

}  // namespace

RunCost estimate_run_cost(const Case& c, const DerivedParameters& d) {
  RunCost cost;
  const double dx = c.sph.spacing;
  const SolverCost& solver = solver_entry(c.simulation.solver).cost;
  const double walls = boundary_length(c.mold) * std::max(d.wall_layers, 1) / dx;
  double gate_width = 0.0;
  for (const GateSpec& g : c.gates)
    gate_width += g.hole < 0 ? std::hypot(g.to.x - g.from.x, g.to.y - g.from.y)
                             : 2.0 * M_PI * c.mold.circle_holes[static_cast<std::size_t>(g.hole)].radius;
  cost.particles = d.cavity_area / (dx * dx) + walls + gate_width * std::max(d.inlet_layers, 1) / dx;
  const double fill = d.fill_time_lower_bound > 0.0 && std::isfinite(d.fill_time_lower_bound)
                          ? d.fill_time_lower_bound
                          : c.simulation.end_time;
  cost.simulated_time =
      solver.fill_factor > 0.0 ? std::min(c.simulation.end_time, solver.fill_factor * fill) : c.simulation.end_time;
  const double dt = solver.time_step(d);
  cost.steps = dt > 0.0 ? std::ceil(cost.simulated_time / dt) : HUGE_VAL;
  // A run that fills from empty and stops when full holds part of its resin over its steps.
  const double resin = d.cavity_area / (dx * dx);
  const double mean_particles =
      solver.fill_factor > 0.0 && !solver.fixed_particles ? cost.particles - (1.0 - kMeanFill) * resin : cost.particles;
  cost.particle_steps = mean_particles * cost.steps;
  cost.memory_bytes = kBaseBytes + cost.particles * solver.bytes_per_particle;
  cost.wall_seconds = cost.particle_steps * solver.seconds_per_particle_step(mean_particles);
  const double rows = c.simulation.output_interval > 0.0 ? cost.simulated_time / c.simulation.output_interval : 0.0;
  const double snapshot_interval = c.output.snapshot_interval > 0.0 ? c.output.snapshot_interval : c.simulation.output_interval;
  const double snapshots = c.output.snapshots && snapshot_interval > 0.0 ? cost.simulated_time / snapshot_interval : 0.0;
  cost.output_bytes = rows * kRowBytes + snapshots * cost.particles * kSnapshotBytesPerParticle;
  return cost;
}

std::vector<CostRefusal> cost_refusals(const Case& c, const DerivedParameters& d, const RunCost& cost,
                                       double memory_available, double disk_available) {
  std::vector<CostRefusal> refusals;
  if (memory_available > 0.0 && cost.memory_bytes > 0.8 * memory_available)
    refusals.push_back({"sph.spacing", fmt::format("{:.3g} m gives about {:.3g} particles, which need about {} of "
                                                   "memory; this machine has {}", c.sph.spacing, cost.particles,
                                                   human_bytes(cost.memory_bytes), human_bytes(memory_available))});
  const double fill = d.fill_time_lower_bound;
  if (fill > 0.0 && std::isfinite(fill) && c.simulation.end_time > kEndTimeFactor * fill)
    refusals.push_back({"simulation.end_time", fmt::format("{:.3g} s is {:.3g} times the fill-time estimate ({:.3g} s)",
                                                           c.simulation.end_time, c.simulation.end_time / fill, fill)});
  if (!(cost.wall_seconds <= kWeek)) {
    const auto fixed_step_key = solver_entry(c.simulation.solver).cost.fixed_step_key;
    const char* fixed_step = fixed_step_key ? fixed_step_key(c) : nullptr;
    const bool long_end = fill > 0.0 && std::isfinite(fill) && c.simulation.end_time > kEndTimeFactor * fill;
    const std::string key = fixed_step ? fixed_step : long_end ? "simulation.end_time" : "sph.spacing";
    refusals.push_back({key, fmt::format("about {:.3g} steps of {:.3g} particles ({:.3g} particle-steps) would take "
                                         "about {} on 2 cores", cost.steps, cost.particles, cost.particle_steps,
                                         human_duration(cost.wall_seconds))});
  }
  if (disk_available > 0.0 && cost.output_bytes > disk_available)
    refusals.push_back({"simulation.output_interval",
                        fmt::format("{:.3g} s gives about {} of time series and snapshots; the disk has {} free",
                                    c.simulation.output_interval, human_bytes(cost.output_bytes),
                                    human_bytes(disk_available))});
  return refusals;
}

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : -1.0;
}

double free_disk_bytes(const std::string& path) {
  std::filesystem::path p = std::filesystem::absolute(path.empty() ? "." : path);
  std::error_code error;
  while (!p.empty() && !std::filesystem::exists(p, error)) p = p.parent_path();
  struct statvfs fs {};
  if (p.empty() || ::statvfs(p.c_str(), &fs) != 0) return -1.0;
  return static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
}

std::string human_bytes(double bytes) {
  if (!std::isfinite(bytes)) return "an unbounded amount";
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int k = 0;
  while (bytes >= 1000.0 && k < 6) bytes /= 1000.0, ++k;
  return k < 6 || bytes < 1000.0 ? fmt::format("{:.3g} {}", bytes, units[k]) : fmt::format("{:.3g} EB", bytes);
}

std::string human_duration(double seconds) {
  if (!std::isfinite(seconds)) return "forever";
  if (seconds < 120.0) return fmt::format("{:.3g} s", seconds);
  if (seconds < 7200.0) return fmt::format("{:.3g} min", seconds / 60.0);
  if (seconds < 2.0 * 86400.0) return fmt::format("{:.3g} h", seconds / 3600.0);
  if (seconds < 2.0 * 365.25 * 86400.0) return fmt::format("{:.3g} days", seconds / 86400.0);
  return fmt::format("{:.3g} years", seconds / (365.25 * 86400.0));
}

}  // namespace lcmsph
