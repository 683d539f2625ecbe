// libFuzzer target (issue 21): arbitrary bytes as the CAD helper's answer (geometry/cad_surface.hpp),
// through everything lcmsph does with it: reading the document, welding, the closed-surface check, the
// inside test on a lattice of 16 spacings across the part and the wall-thickness check. A malformed
// answer must end in CadError (or std::invalid_argument from a part of zero size); a crash, a hang, a
// leak or a sanitizer report is a failure. What Gmsh itself makes of a damaged file is the CLI tests'
// part (tests/cli/test_cad_parts.cpp): the helper runs Gmsh in its own process.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "geometry/closed_surface.hpp"
#include "geometry/solid_lattice.hpp"
#include "geometry/wall_thickness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const lcmsph::LengthUnit mm{"mm", 1e-3};
  try {
    lcmsph::SurfaceMesh mesh = lcmsph::parse_surface_document(text, mm);
    lcmsph::weld_vertices(mesh);
    lcmsph::check_closed(mesh, mm);
    const lcmsph::Vec3 extent = mesh.upper() - mesh.lower();
    const double spacing = std::max({extent.x, extent.y, extent.z}) / 16.0;
    const lcmsph::Lattice3 lattice = lcmsph::make_solid_lattice(mesh, spacing);
    std::vector<lcmsph::Vec3> nodes;
    for (const auto& n : lcmsph::solid_nodes(mesh, lattice, mm)) nodes.push_back(lattice.node(n));
    (void)lcmsph::thinnest_wall(mesh, nodes, 3.0 * spacing);
  } catch (const std::exception&) {
    // the clean error path
  }
  return 0;
}
