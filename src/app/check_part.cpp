// `lcmsph check` on a 3D part: its file read, checked and seeded (geometry/part_seeding.hpp).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <cstdio>

#include "app/commands.hpp"
#include "app/load_validated_case.hpp"
#include "case/case_key_source.hpp"
#include "geometry/part_boundary.hpp"
#include "geometry/part_seeding.hpp"
#include "output/part_vtp.hpp"
#include "solvers/derived_parameters.hpp"
#include "common/output_error.hpp"

namespace lcmsph::app {

namespace {

std::string describe_place(const PartOpening& o, const LengthUnit& unit) {
  const PartPlace& p = o.place;
  const std::string at = in_unit(p.centre, unit);
  const double r = p.radius / unit.metres;
  switch (p.shape) {
    case PartPlaceShape::surface: return fmt::format("the surface '{}'", p.surface);
    case PartPlaceShape::ball: return fmt::format("the surface within {:.4g} {} of {}", r, unit.name, at);
    case PartPlaceShape::disc: return fmt::format("a disc of radius {:.4g} {} at {}", r, unit.name, at);
    case PartPlaceShape::rectangle:
      return fmt::format("a rectangle of {:.4g} x {:.4g} {} at {}", p.length / unit.metres, p.width / unit.metres,
                         unit.name, at);
    case PartPlaceShape::sphere_port: return fmt::format("a spherical port of radius {:.4g} {} at {}", r, unit.name, at);
    case PartPlaceShape::hemisphere_port: return fmt::format("a hemispherical port of radius {:.4g} {} at {}", r, unit.name, at);
  }
  return {};
}

void print_openings(const Case& c, const PartOpenings& openings, const std::vector<BoundaryNode>& boundary) {
  std::vector<std::size_t> nodes(openings.all().size(), 0);
  std::size_t walls = 0;
  for (const BoundaryNode& b : boundary) (b.opening < 0 ? walls : nodes[static_cast<std::size_t>(b.opening)]) += 1;
  for (std::size_t k = 0; k < openings.all().size(); ++k) {
    const PartOpening& o = openings.all()[k];
    std::string drive;
    if (o.gate) {
      const GateSpec& g = c.gates[k];
      drive = g.drive == GateDrive::pressure ? fmt::format("pressure {:.4g} Pa, ", g.pressure)
                                             : fmt::format("velocity {:.4g} m/s, ", g.velocity);
    }
    fmt::print("  {:<19}{}{}: {:.4g} m^2, {} {} nodes\n", fmt::format("{} '{}'", o.gate ? "gate" : "vent", o.name), drive,
               describe_place(o, c.mold.unit), o.area, nodes[k], o.gate ? "buffer" : "ambient");
  }
  fmt::print("  walls              {} nodes outside the part within the kernel's support\n", walls);
}

}  // namespace

int check_part_command(const Case& c, const std::string& case_file, const std::vector<std::string>& overrides,
                       const std::string& seeding_dir, bool force) {
  const auto start = std::chrono::steady_clock::now();
  SeededPart part;
  std::optional<PartOpenings> openings;
  std::vector<BoundaryNode> boundary;
  const int layers = wall_layers(c.sph);
  PartCost cost;
  try {
    SurfaceMesh surface = read_part_surface(c.mold, c.sph.spacing);
    bool refused = false;
    cost = costly_part_check(c, surface, gate_areas(c, surface), case_file, overrides, "", force, refused);
    if (refused) return 2;  // before seeding it
    part = seed_part(c.mold, std::move(surface), c.sph.spacing);
    openings.emplace(part.surface, c.gates, c.vents, c.mold.unit, c.sph.spacing);
    boundary = seed_part_boundary(part, *openings, layers);
  } catch (const PartError& e) {
    fmt::print(stderr, "error: {}\n", case_key_error(read_case_file(case_file), case_file, overrides, e.key, e.what()).what());
    return 2;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const LengthUnit& unit = c.mold.unit;
  const Vec3 lower = (1.0 / unit.metres) * part.surface.lower(), upper = (1.0 / unit.metres) * part.surface.upper();
  fmt::print("case {}: valid (a 3D part: read, checked and seeded)\n", case_file);
  fmt::print("  solver             darcy_cv on the part's lattice (Darcy on fixed particles, one pressure solve per step)\n");
  fmt::print("  part               {} ({}, unit {}): {} triangles on its surface, closed\n", c.mold.file,
             part.surface.kind == "cad" ? "a CAD solid" : "a surface mesh", unit.name, part.surface.triangles.size());
  fmt::print("  bounding box       ({:.6g}, {:.6g}, {:.6g}) to ({:.6g}, {:.6g}, {:.6g}) {}\n", lower.x, lower.y, lower.z,
             upper.x, upper.y, upper.z, unit.name);
  if (part.surface.cad_volume) fmt::print("  volume             {:.6g} m^3 (the CAD solid's)\n", *part.surface.cad_volume);
  const double seeded = part.seeded_volume();
  fmt::print("  particles          {} resin when full, dx = {:.4g} m: {:.6g} m^3{}\n", part.nodes.size(),
             c.sph.spacing, seeded,
             part.surface.cad_volume
                 ? fmt::format(" ({:+.2f} % of the solid's)", 100.0 * (seeded / *part.surface.cad_volume - 1.0))
                 : std::string());
  fmt::print("  walls              at least {:.0f} particles through every wall\n", kParticlesThroughWall);
  print_openings(c, *openings, boundary);
  for (const auto& [name, faces] : part.surface.named_surfaces)
    fmt::print("  named surface      '{}' ({} face(s))\n", name, faces.size());
  const RunCost& run = cost.run;
  fmt::print("  fill time          about {:.4g} s (an estimate: the pore volume over the velocity gates' rates, or the "
             "1D fill over the flow length {:.4g} m of a pressure gate)\n", cost.fill_time, cost.flow_length);
  fmt::print("  cost               about {:.3g} steps, {:.3g} particle-steps: {} of memory, about {} on 2 cores\n",
             run.steps, run.particle_steps, human_bytes(run.memory_bytes), human_duration(run.wall_seconds));
  fmt::print("  read and seeded in {:.2f} s\n", seconds);
  if (seeding_dir.empty()) return 0;
  try {
    write_part_seeding(seeding_dir, part, *openings, boundary);
  } catch (const OutputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 4;
  }
  fmt::print("  seeding written    {}/seeding.vtp, {}/surface.vtp\n", seeding_dir, seeding_dir);
  return 0;
}

}  // namespace lcmsph::app
