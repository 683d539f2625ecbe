// `lcmsph check` on a 3D part: its file read, checked and seeded (geometry/part_seeding.hpp).
#include <fmt/format.h>

#include <chrono>
#include <cstdio>

#include "app/commands.hpp"
#include "case/case_key_source.hpp"
#include "geometry/part_seeding.hpp"

namespace lcmsph::app {

int check_part_command(const Case& c, const std::string& case_file, const std::vector<std::string>& overrides) {
  const auto start = std::chrono::steady_clock::now();
  SeededPart part;
  try {
    part = seed_part(c.mold, c.sph.spacing);
  } catch (const PartError& e) {
    fmt::print(stderr, "error: {}\n", case_key_error(read_case_file(case_file), case_file, overrides, e.key, e.what()).what());
    return 2;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const LengthUnit& unit = c.mold.unit;
  const Vec3 lower = (1.0 / unit.metres) * part.surface.lower(), upper = (1.0 / unit.metres) * part.surface.upper();
  fmt::print("case {}: valid (a 3D part: read, checked and seeded; running it is not available yet)\n", case_file);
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
  for (const auto& [name, faces] : part.surface.named_surfaces)
    fmt::print("  named surface      '{}' ({} face(s))\n", name, faces.size());
  fmt::print("  read and seeded in {:.2f} s\n", seconds);
  return 0;
}

}  // namespace lcmsph::app
