#include "output/part_vtp.hpp"

#include <fmt/format.h>

#include "common/output_error.hpp"
#include "output/vtk_data_array.hpp"

namespace lcmsph {
namespace {

constexpr std::uint8_t kResin = 0, kWall = 1, kGateBuffer = 2, kVentAir = 3;

void write_header(AtomicFileWriter& out, std::size_t points, std::size_t verts, std::size_t polys) {
  out.write("<?xml version=\"1.0\"?>\n"
            "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
            "  <PolyData>\n");
  out.write(fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" "
                        "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
                        points, verts, polys));
}

void write_points(AtomicFileWriter& out, std::size_t count, auto position) {
  out.write("      <Points>\n");
  write_vtk_data_array<double>(out, "Points", 3, 3 * count,
                               [&](std::size_t k) { return position(k / 3)[static_cast<int>(k % 3)]; });
  out.write("      </Points>\n");
}

void write_cells(AtomicFileWriter& out, const char* kind, std::size_t cells, int points_per_cell, auto point) {
  out.write(fmt::format("      <{}>\n", kind));
  write_vtk_data_array<std::int64_t>(out, "connectivity", 1, cells * static_cast<std::size_t>(points_per_cell),
                                     [&](std::size_t k) { return static_cast<std::int64_t>(point(k)); });
  write_vtk_data_array<std::int64_t>(out, "offsets", 1, cells, [&](std::size_t c) {
    return static_cast<std::int64_t>((c + 1) * static_cast<std::size_t>(points_per_cell));
  });
  out.write(fmt::format("      </{}>\n", kind));
}

void write_footer(AtomicFileWriter& out) { out.write("    </Piece>\n  </PolyData>\n</VTKFile>\n"); }

void write_seeding(const std::filesystem::path& file, const SeededPart& part, const PartOpenings& openings,
                   const std::vector<BoundaryNode>& boundary) {
  const std::size_t resin = part.nodes.size(), n = resin + boundary.size();
  const auto position = [&](std::size_t i) { return part.lattice.node(i < resin ? part.nodes[i] : boundary[i - resin].node); };
  const auto kind = [&](std::size_t i) -> std::uint8_t {
    if (i < resin) return kResin;
    const std::int32_t o = boundary[i - resin].opening;
    return o < 0 ? kWall : static_cast<std::size_t>(o) < openings.gates() ? kGateBuffer : kVentAir;
  };
  AtomicFileWriter out(file);
  write_header(out, n, n, 0);
  out.write("      <PointData Scalars=\"kind\">\n");
  write_vtk_data_array<std::uint8_t>(out, "kind", 1, n, kind);
  write_vtk_data_array<std::int32_t>(out, "opening", 1, n, [&](std::size_t i) { return i < resin ? -1 : boundary[i - resin].opening; });
  write_vtk_data_array<double>(out, "depth", 1, n, [&](std::size_t i) { return i < resin ? 0.0 : boundary[i - resin].depth; });
  out.write("      </PointData>\n");
  write_points(out, n, position);
  write_cells(out, "Verts", n, 1, [](std::size_t k) { return k; });
  write_footer(out);
  out.commit();
}

void write_surface(const std::filesystem::path& file, const SeededPart& part, const PartOpenings& openings) {
  const SurfaceMesh& mesh = part.surface;
  const std::size_t triangles = mesh.triangles.size();
  AtomicFileWriter out(file);
  write_header(out, mesh.vertices.size(), 0, triangles);
  out.write("      <CellData Scalars=\"opening\">\n");
  write_vtk_data_array<std::int32_t>(out, "face", 1, triangles, [&](std::size_t t) { return mesh.face_of_triangle[t]; });
  write_vtk_data_array<std::int32_t>(out, "opening", 1, triangles, [&](std::size_t t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 centroid = (1.0 / 3.0) * (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]);
    return openings.at(centroid, static_cast<std::uint32_t>(t));
  });
  out.write("      </CellData>\n");
  write_points(out, mesh.vertices.size(), [&](std::size_t v) { return mesh.vertices[v]; });
  write_cells(out, "Polys", triangles, 3, [&](std::size_t k) { return mesh.triangles[k / 3][k % 3]; });
  write_footer(out);
  out.commit();
}

}  // namespace

void write_part_fill_times(const std::filesystem::path& file, const std::vector<Vec3>& nodes,
                           const std::vector<double>& fill_times) {
  const std::size_t n = nodes.size();
  AtomicFileWriter out(file);
  write_header(out, n, n, 0);
  out.write("      <PointData Scalars=\"fill_time_s\">\n");
  write_vtk_data_array<double>(out, "fill_time_s", 1, n, [&](std::size_t i) { return fill_times[i]; });
  out.write("      </PointData>\n");
  write_points(out, n, [&](std::size_t i) { return nodes[i]; });
  write_cells(out, "Verts", n, 1, [](std::size_t k) { return k; });
  write_footer(out);
  out.commit();
}

void write_part_seeding(const std::filesystem::path& dir, const SeededPart& part, const PartOpenings& openings,
                        const std::vector<BoundaryNode>& boundary) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw OutputError(fmt::format("{}: cannot create the directory: {}", dir.string(), error.message()));
  write_seeding(dir / "seeding.vtp", part, openings, boundary);
  write_surface(dir / "surface.vtp", part, openings);
}

}  // namespace lcmsph
