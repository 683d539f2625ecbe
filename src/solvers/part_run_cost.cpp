#include "solvers/part_run_cost.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geometry/part_seeding.hpp"
#include "solvers/derived_parameters.hpp"

namespace lcmsph {

namespace {

// Measured on the curved panel (examples/cad, 1.3 mm, 308,000 particles; docs/3d-parts.md): peak
// memory and the mean wall time per particle-step over its fill on 2 threads.
constexpr double kBaseBytes = 60e6;  // the program, hypre and the CAD surface
constexpr double kBytesPerParticle = 850.0;
constexpr double kSecondsPerParticleStep = 1.0e-6;
constexpr double kSnapshotBytesPerParticle = 120.0, kRowBytes = 400.0;
constexpr double kWeek = 7.0 * 24.0 * 3600.0;

}  // namespace

PartCost estimate_part_run_cost(const Case& c, const SurfaceMesh& surface, const std::vector<double>& gate_areas) {
  PartCost cost;
  const double dx = c.sph.spacing, h = c.sph.smoothing_ratio * dx;
  const Vec3 lo = surface.lower(), hi = surface.upper();
  const double volume = surface_volume(surface), size = norm(hi - lo);
  cost.cavity_particles = volume / (dx * dx * dx);
  cost.boundary_particles = surface_area(surface) * wall_layers(c.sph) / (dx * dx);
  RunCost& run = cost.run;
  run.particles = cost.cavity_particles + cost.boundary_particles;
  // The flow length: the farthest corner of the box from the nearest gate.
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 x{corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z};
    double nearest = HUGE_VAL;
    for (const GateSpec& g : c.gates)
      nearest = std::min(nearest, g.part.shape == PartPlaceShape::surface ? size : norm(x - g.part.centre));
    cost.flow_length = std::max(cost.flow_length, std::isfinite(nearest) ? nearest : size);
  }
  double rate = 0.0, pressure_fill = HUGE_VAL;
  const double k = std::max({c.preform.permeability, c.preform.permeability_2, c.preform.permeability_3});
  for (std::size_t gate = 0; gate < c.gates.size(); ++gate) {
    const GateSpec& g = c.gates[gate];
    if (g.drive == GateDrive::velocity) rate += c.preform.porosity * g.velocity * gate_areas.at(gate);
    else if (g.pressure > 0.0)
      pressure_fill = std::min(pressure_fill, c.preform.porosity * c.resin.viscosity * cost.flow_length *
                                                  cost.flow_length / (2.0 * k * g.pressure));
  }
  cost.fill_time = std::min(rate > 0.0 ? c.preform.porosity * volume / rate : HUGE_VAL, pressure_fill);
  run.simulated_time = std::isfinite(cost.fill_time) ? std::min(c.simulation.end_time, 1.1 * cost.fill_time)
                                                     : c.simulation.end_time;
  const double fraction = std::isfinite(cost.fill_time) && cost.fill_time > 0.0 ? std::min(1.0, run.simulated_time / cost.fill_time) : 1.0;
  run.steps = std::ceil(1.2 * fraction * cost.flow_length / (c.darcy.courant * h));
  run.particle_steps = run.particles * run.steps;
  run.memory_bytes = kBaseBytes + run.particles * kBytesPerParticle;
  run.wall_seconds = run.particle_steps * kSecondsPerParticleStep;
  const double rows = c.simulation.output_interval > 0.0 ? run.simulated_time / c.simulation.output_interval : 0.0;
  const double every = c.output.snapshot_interval > 0.0 ? c.output.snapshot_interval : c.simulation.output_interval;
  const double snapshots = c.output.snapshots && every > 0.0 ? run.simulated_time / every : 0.0;
  run.output_bytes = rows * kRowBytes + snapshots * run.particles * kSnapshotBytesPerParticle;
  return cost;
}

std::vector<CostRefusal> part_cost_refusals(const Case& c, const PartCost& cost, double memory_available,
                                            double disk_available) {
  std::vector<CostRefusal> refusals;
  const RunCost& run = cost.run;
  if (memory_available > 0.0 && run.memory_bytes > 0.8 * memory_available)
    refusals.push_back({"sph.spacing", fmt::format("{:.3g} m gives the part about {:.3g} particles, which need about {} "
                                                   "of memory; this machine has {}", c.sph.spacing, run.particles,
                                                   human_bytes(run.memory_bytes), human_bytes(memory_available))});
  if (!(run.wall_seconds <= kWeek))
    refusals.push_back({"sph.spacing", fmt::format("about {:.3g} steps of {:.3g} particles would take about {} on 2 cores",
                                                   run.steps, run.particles, human_duration(run.wall_seconds))});
  if (disk_available > 0.0 && run.output_bytes > disk_available)
    refusals.push_back({"simulation.output_interval",
                        fmt::format("{:.3g} s gives about {} of time series and snapshots; the disk has {} free",
                                    c.simulation.output_interval, human_bytes(run.output_bytes),
                                    human_bytes(disk_available))});
  return refusals;
}

}  // namespace lcmsph
