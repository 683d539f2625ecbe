#pragma once
// A 3D part read from a CAD or mesh file ([mold] file): the closed surface of the cavity as triangles,
// in metres. The file itself is read by the helper program lcmsph-cad (src/cad/, through the Gmsh API),
// which answers with a JSON document; this side runs it, reads the answer and checks it.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "case/case.hpp"
#include "common/vec3.hpp"

namespace lcmsph {

// A file that does not give a usable solid, with a one-line reason (without the file's name: the caller
// puts it, and the case key, in front).
struct CadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A part whose size is implausible for its unit, found before it is meshed.
struct CadExtentError : CadError {
  explicit CadExtentError(Vec3 extent) : CadError("implausible extent"), extent(extent) {}
  Vec3 extent;  // m, by the unit the case gives
};

// "(x, y, z) mm": a point of the part in the unit of its file, for messages.
std::string in_unit(Vec3 p, const LengthUnit& unit);

// The range of plausible part sizes (the largest extent), in metres.
inline constexpr double kMinPartSize = 1e-3;
inline constexpr double kMaxPartSize = 20.0;

struct SurfaceMesh {
  std::vector<Vec3> vertices;                             // m
  std::vector<std::array<std::uint32_t, 3>> triangles;    // indices into vertices
  std::vector<int> face_of_triangle;                      // the file's surface entity of each triangle
  std::map<std::string, std::vector<int>> named_surfaces; // physical groups: name -> surface entities
  std::optional<double> cad_volume;                       // m^3, OpenCASCADE's, for a CAD (not mesh) file
  std::string kind;                                       // "cad" or "mesh"
  Vec3 lower() const;                                     // bounding box of the vertices
  Vec3 upper() const;
};

// The bounding box of triangle t of `mesh`.
struct Box3 {
  Vec3 low, high;
};
Box3 triangle_box(const SurfaceMesh& mesh, std::size_t t);

// The helper's answer (its "lcmsph-surface" document, lengths in the file's unit) in metres. Throws
// CadExtentError for an answer that the part's size is implausible, CadError for one that says why the
// file failed ({"error": ...}) and for any document that is not a well-formed surface (indices out of
// range, numbers that are not finite).
SurfaceMesh parse_surface_document(std::string_view json, const LengthUnit& unit);

// Runs lcmsph-cad on `file` and returns its surface: CAD files meshed with triangles no longer than
// `mesh_size` metres, unless its largest extent is outside [kMinPartSize, kMaxPartSize] (CadExtentError,
// before the meshing). Throws CadError when the helper cannot be run, says the file fails, crashes (the
// signal is named) or gives no answer within `time_limit_s`.
SurfaceMesh read_cad_surface(const std::string& file, const LengthUnit& unit, double mesh_size,
                             double time_limit_s = 600.0);

// The helper's path: lcmsph-cad beside the running program when it is there, else where the build put it.
std::string cad_helper_path();

}  // namespace lcmsph
