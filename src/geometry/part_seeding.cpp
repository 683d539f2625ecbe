#include "geometry/part_seeding.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "geometry/closed_surface.hpp"
#include "geometry/wall_thickness.hpp"

namespace lcmsph {
namespace {

PartError implausible_size(Vec3 extent, const MoldGeometry& mold) {
  const double largest = std::max({extent.x, extent.y, extent.z});
  const Vec3 in_file = (1.0 / mold.unit.metres) * extent;
  return PartError("mold.unit", fmt::format("{}: the part measures {:.4g} x {:.4g} x {:.4g} {} ({:.4g} m across), not "
                                           "a plausible part (1 mm to 20 m): is its unit not \"{}\"?",
                                           mold.file, in_file.x, in_file.y, in_file.z, mold.unit.name, largest,
                                           mold.unit.name));
}

}  // namespace

SurfaceMesh read_part_surface(const MoldGeometry& mold, double spacing) {
  SurfaceMesh surface;
  try {
    surface = read_cad_surface(mold.file_path, mold.unit, kSurfaceMeshSpacings * spacing);
  } catch (const CadExtentError& e) {
    throw implausible_size(e.extent, mold);
  } catch (const CadError& e) {
    throw PartError("mold.file", fmt::format("{}: {}", mold.file, e.what()));
  }
  try {
    weld_vertices(surface);
    check_closed(surface, mold.unit);
    orient_outward(surface, mold.unit);
  } catch (const CadError& e) {
    throw PartError("mold.file", fmt::format("{}: {}", mold.file, e.what()));
  }
  return surface;
}

double surface_volume(const SurfaceMesh& surface) {
  double six = 0.0;
  for (const auto& t : surface.triangles)
    six += dot(surface.vertices[t[0]], cross(surface.vertices[t[1]], surface.vertices[t[2]]));
  return std::abs(six) / 6.0;
}

double surface_area(const SurfaceMesh& surface) {
  double twice = 0.0;
  for (const auto& t : surface.triangles)
    twice += norm(cross(surface.vertices[t[1]] - surface.vertices[t[0]], surface.vertices[t[2]] - surface.vertices[t[0]]));
  return 0.5 * twice;
}

SeededPart seed_part(const MoldGeometry& mold, double spacing) { return seed_part(mold, read_part_surface(mold, spacing), spacing); }

SeededPart seed_part(const MoldGeometry& mold, SurfaceMesh surface, double spacing) {
  SeededPart part;
  part.surface = std::move(surface);
  try {
    part.lattice = make_solid_lattice(part.surface, spacing);
    part.nodes = solid_nodes(part.surface, part.lattice, mold.unit);
  } catch (const CadError& e) {
    throw PartError("mold.file", fmt::format("{}: {}", mold.file, e.what()));
  }
  if (part.nodes.empty())
    throw PartError("sph.spacing", fmt::format("{}: no lattice node of spacing {:.4g} m lies inside the part", mold.file,
                                               spacing));
  std::vector<Vec3> positions;
  positions.reserve(part.nodes.size());
  for (const auto& n : part.nodes) positions.push_back(part.lattice.node(n));
  const double minimum = kParticlesThroughWall * spacing;
  if (const auto thin = thinnest_wall(part.surface, positions, minimum)) {
    throw PartError("sph.spacing",
                    fmt::format("{}: a wall only {:.4g} {} thick at {}: {:.2g} particles through it, fewer than {:.0f}; "
                                "sph.spacing = {:.3g} m or less resolves it",
                                mold.file, thin->thickness / mold.unit.metres, mold.unit.name,
                                in_unit(thin->where, mold.unit), thin->thickness / spacing, kParticlesThroughWall,
                                0.999 * thin->thickness / kParticlesThroughWall));
  }
  return part;
}

}  // namespace lcmsph
