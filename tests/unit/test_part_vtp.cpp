// The seeding of a 3D part as ParaView reads it: the nodes with their kinds, openings and depths, and
// the surface's triangles with their faces and openings, decoded back from the files.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "geometry/closed_surface.hpp"
#include "output/part_vtp.hpp"
#include "test_surfaces.hpp"
#include "vtk_decode.hpp"

namespace lcmsph {
namespace {

using vtk_decode::data_array;
using vtk_decode::decode_vtk_binary;

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(PartSeedingVtp, HoldsEveryNodeWithItsKindAndEveryTriangleWithItsFace) {
  const double dx = 1e-3;
  const LengthUnit m{"m", 1.0};
  SeededPart part;
  part.surface = test_surfaces::box({0, 0, 0}, {10 * dx, 6 * dx, 4 * dx}, true);
  part.surface.named_surfaces["end"] = {6};
  orient_outward(part.surface, m);
  part.lattice = make_solid_lattice(part.surface, dx);
  part.nodes = solid_nodes(part.surface, part.lattice, m);
  GateSpec gate;
  gate.name = "in";
  gate.part = {PartPlaceShape::ball, "", {0, 3 * dx, 2 * dx}, 1.5 * dx, {}};
  VentSpec vent;
  vent.name = "out";
  vent.part.surface = "end";
  const PartOpenings openings(part.surface, {gate}, {vent}, m, dx);
  const std::vector<BoundaryNode> boundary = seed_part_boundary(part, openings, 3);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("lcmsph_part_vtp_" + std::to_string(getpid()));
  write_part_seeding(dir, part, openings, boundary);

  const std::string seeding = read_text(dir / "seeding.vtp");
  const auto kind = decode_vtk_binary<std::uint8_t>(data_array(seeding, "kind").second);
  const auto opening = decode_vtk_binary<std::int32_t>(data_array(seeding, "opening").second);
  const auto depth = decode_vtk_binary<double>(data_array(seeding, "depth").second);
  const auto points = decode_vtk_binary<double>(data_array(seeding, "Points").second);
  const std::size_t n = part.nodes.size() + boundary.size();
  ASSERT_EQ(kind.size(), n);
  ASSERT_EQ(points.size(), 3 * n);
  EXPECT_EQ(static_cast<std::size_t>(std::count(kind.begin(), kind.end(), 0)), 10u * 6u * 4u);
  std::size_t buffers = 0, ambient = 0;
  for (std::size_t b = 0; b < boundary.size(); ++b) {
    const std::size_t i = part.nodes.size() + b;
    EXPECT_EQ(opening[i], boundary[b].opening);
    EXPECT_EQ(depth[i], boundary[b].depth);
    EXPECT_EQ(kind[i], boundary[b].opening < 0 ? 1 : boundary[b].opening == 0 ? 2 : 3);
    buffers += kind[i] == 2;
    ambient += kind[i] == 3;
    const Vec3 p = part.lattice.node(boundary[b].node);
    EXPECT_EQ(points[3 * i], p.x);
    EXPECT_EQ(points[3 * i + 2], p.z);
  }
  EXPECT_GT(buffers, 0u);
  EXPECT_EQ(ambient, 6u * 4u * 3u);  // straight behind the x = 10 dx face

  const std::string surface = read_text(dir / "surface.vtp");
  const auto faces = decode_vtk_binary<std::int32_t>(data_array(surface, "face").second);
  EXPECT_EQ(faces, part.surface.face_of_triangle);
  const auto connectivity = decode_vtk_binary<std::int64_t>(data_array(surface, "connectivity").second);
  ASSERT_EQ(connectivity.size(), 3 * part.surface.triangles.size());
  EXPECT_EQ(connectivity[4], part.surface.triangles[1][1]);
  const auto surface_openings = decode_vtk_binary<std::int32_t>(data_array(surface, "opening").second);
  for (std::size_t t = 0; t < faces.size(); ++t) EXPECT_EQ(surface_openings[t] == 1, faces[t] == 6) << t;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lcmsph
