#pragma once
// A 3D part from its CAD file to the lattice nodes inside it, with every check on the way: the file
// reads as one closed solid, its size is plausible for its unit, and its walls are thick enough for
// the spacing.
#include <string>
#include <vector>

#include "case/case.hpp"
#include "geometry/cad_surface.hpp"
#include "geometry/solid_lattice.hpp"

namespace lcmsph {

// A problem of the part, with the case key at fault: "mold.file" (the file does not give a solid),
// "mold.unit" (a size implausible for the unit) or "sph.spacing" (a wall thinner than 3 spacings).
struct PartError : CadError {
  PartError(std::string key, const std::string& message) : CadError(message), key(std::move(key)) {}
  std::string key;
};

struct SeededPart {
  SurfaceMesh surface;                     // welded, closed and oriented outward
  Lattice3 lattice;
  std::vector<std::array<int, 3>> nodes;   // inside, by k, then j, then i
  double seeded_volume() const {           // nodes x dx^3
    return static_cast<double>(nodes.size()) * lattice.spacing * lattice.spacing * lattice.spacing;
  }
};

// Walls need this many spacings through them.
inline constexpr double kParticlesThroughWall = 3.0;
// The CAD surface is meshed with triangles of this many spacings at most (and 24 per turn of a curved
// face): the lattice's nodes then lie on the right side of a curved face of radius R up to a sag of
// (4 dx)^2 / (8 R), below dx / 10 for R > 20 dx.
inline constexpr double kSurfaceMeshSpacings = 4.0;

// Reads mold.file (through lcmsph-cad), checks it and seeds the lattice of `spacing` inside it. Throws
// PartError.
SeededPart seed_part(const MoldGeometry& mold, double spacing);
// The same in two steps, so that what seeding would cost can be judged from the surface first: the
// part's surface read, welded, checked closed and oriented outward; then seeded.
SurfaceMesh read_part_surface(const MoldGeometry& mold, double spacing);
SeededPart seed_part(const MoldGeometry& mold, SurfaceMesh surface, double spacing);
// The volume a closed, oriented surface encloses, m^3, and its area, m^2.
double surface_volume(const SurfaceMesh& surface);
double surface_area(const SurfaceMesh& surface);

}  // namespace lcmsph
