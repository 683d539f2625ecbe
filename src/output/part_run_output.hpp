#pragma once
// What a run on a 3D part writes besides its snapshots (vtp_writer): the time series with the 3D
// names (volumes in m^3, flow rates in m^3/s, masses in kg; a 2D run's names stay as they are), the
// fill-time map of the part's nodes (fill_time.csv with z_m, fill_time.vtp for ParaView) and the fill
// time on the part's surface for the figures (surface_fill_time.json).
#include <filesystem>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "geometry/cad_surface.hpp"
#include "geometry/solid_lattice.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

// One row's numbers, from the solver.
struct PartDiagnostics {
  double time = 0.0, filled_fraction = 0.0;
  std::vector<double> gate_pressures, gate_flow_rates;  // Pa, m^3/s
  double injected_volume = 0.0, vented_volume = 0.0, resin_volume = 0.0;  // m^3 of the part
  std::size_t resin_particles = 0, total_particles = 0;
  double max_speed = 0.0;  // m/s
  long long steps = 0;
  double rest_density = 0.0;  // kg/m^3: the masses are rho0 times the volumes
  Vec3 front_min{}, front_max{};  // the resin's extent (the nodes' centres +- dx / 2), m; NaN without resin
};

// The columns, with vent_<name>_open after them for each vent that can close (the run loop appends its
// 1 or 0 to each row).
std::vector<std::string> part_timeseries_columns(const Case& c);
std::vector<double> part_timeseries_row(const PartDiagnostics& d);

// For every cavity node (a particle of tag `cavity_tag`), the time its fill fraction m / (rho dx^3)
// first reached 1/2, interpolated linearly between two updates; NaN while it has not.
class PartFillTimes {
 public:
  PartFillTimes(const Particles& particles, std::int32_t cavity_tag, double spacing);
  void update(const Particles& particles, double time);
  const std::vector<double>& fill_times() const { return fill_time_; }
  // The fill time of cavity particle `particle` (NaN while not reached, or for another particle).
  double fill_time_of(std::uint32_t particle) const;
  // fill_time.csv ("x_m,y_m,z_m,fill_time_s", "nan" for a node never reached) and fill_time.vtp (the
  // nodes as vertices with the point array fill_time_s), each written atomically. Throws OutputError.
  void write(const std::filesystem::path& dir) const;
  // surface_fill_time.json: the part's surface (vertices in m, triangles, each of the surface's split
  // to about 1.5 dx) and at each vertex the fill time of the nearest node within two spacings (null
  // where none was reached). Throws OutputError.
  void write_surface(const std::filesystem::path& file, const SurfaceMesh& surface, const Lattice3& lattice) const;

 private:
  std::vector<std::uint32_t> node_;  // particle index of each cavity node
  std::vector<Vec3> position_;
  std::vector<double> fill_time_, last_fill_;
  double cell_ = 0.0, last_time_ = 0.0;
};

}  // namespace lcmsph
