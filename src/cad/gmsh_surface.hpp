#pragma once
// What the CAD helper (lcmsph-cad) makes of a part's file through the Gmsh API: the closed surface of
// the cavity as triangles, in the file's own length unit, with the faces they lie on and the named
// surfaces (physical groups) of the file. Gmsh and OpenCASCADE run only in that helper process: linked
// into lcmsph they would add some 40 MB to every run, and a crash in them would take the run with it.
#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lcmsph::cad {

struct PartSurface {
  std::vector<std::array<double, 3>> nodes;          // file units
  std::vector<std::array<std::size_t, 3>> triangles;  // indices into nodes
  std::vector<int> face_of_triangle;                  // the file's surface entity each triangle lies on
  std::map<std::string, std::vector<int>> named_surfaces;  // physical group name -> surface entities
  int solids = 0;                                      // volumes of a CAD (OpenCASCADE) file; 0 for a mesh
  std::optional<double> cad_volume;                   // file units cubed, OpenCASCADE's mass property
  std::string kind;                                    // "cad" or "mesh"
};

// A part whose largest extent lies outside the plausible range lcmsph gives (its unit is likely wrong):
// found before meshing, which at a wrong unit could take hours.
struct ImplausibleExtent : std::runtime_error {
  explicit ImplausibleExtent(std::array<double, 3> extent)
      : std::runtime_error("implausible extent"), extent(extent) {}
  std::array<double, 3> extent;  // file units
};

// Reads `path` (.step/.stp/.iges/.igs/.brep: one solid, meshed on its surface with elements no longer
// than `mesh_size` file units and at least 24 per turn of a curved face; .stl/.msh: the triangles as
// they are, the boundary faces of the tetrahedra for a volume mesh). Throws std::runtime_error with a
// one-line reason when the file cannot be read or is not one solid. gmsh must be initialised.
// Throws ImplausibleExtent when the part's largest extent is outside [min_extent, max_extent] file units.
PartSurface read_part_surface(const std::string& path, double mesh_size, double min_extent, double max_extent);

// Writes `surface` as the JSON document lcmsph reads (geometry/cad_surface.hpp): "lcmsph-surface" 1.
std::string surface_json(const PartSurface& surface);

// Opens `input` (any file Gmsh reads, a .geo script with the OpenCASCADE kernel included) and writes
// `output` in the format its extension names (.step, .brep, .stl meshed on its surface, .msh ...), with
// the same mesh options as read_part_surface when `mesh_size` is given, Gmsh's (or the script's) otherwise.
void convert_file(const std::string& input, const std::string& output, std::optional<double> mesh_size);

}  // namespace lcmsph::cad
