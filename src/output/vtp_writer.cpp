#include "output/vtp_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include "common/atomic_file.hpp"
#include "output/vtk_data_array.hpp"

namespace lcmsph {

namespace {

void check_consistent(const Particles& particles) {
  const std::size_t n = particles.size();
  const bool same = particles.y.size() == n && particles.z.size() == n && particles.vx.size() == n &&
                    particles.vy.size() == n && particles.vz.size() == n &&
                    particles.rho.size() == n && particles.p.size() == n && particles.m.size() == n &&
                    particles.kind.size() == n && particles.tag.size() == n;
  if (!same) throw std::invalid_argument("write_vtp: particle arrays have different lengths");
}

// VTK points and vectors are 3D: the three components interleaved into (a, b, c) triples (c is 0 in 2D).
void write_xyz_array(AtomicFileWriter& out, std::string_view name, const std::vector<double>& a,
                     const std::vector<double>& b, const std::vector<double>& c) {
  write_vtk_data_array<double>(out, name, 3, 3 * a.size(), [&](std::size_t k) {
    const std::size_t i = k / 3;
    return k % 3 == 0 ? a[i] : k % 3 == 1 ? b[i] : c[i];
  });
}

void write_point_data(AtomicFileWriter& out, const Particles& P, double pressure_datum) {
  const std::size_t n = P.size();
  out.write("      <PointData Scalars=\"pressure\" Vectors=\"velocity\">\n");
  write_xyz_array(out, "velocity", P.vx, P.vy, P.vz);
  write_vtk_data_array<double>(out, "pressure", 1, n, [&](std::size_t i) { return P.p[i] + pressure_datum; });
  write_vtk_data_array<double>(out, "density", 1, n, [&](std::size_t i) { return P.rho[i]; });
  write_vtk_data_array<double>(out, "mass", 1, n, [&](std::size_t i) { return P.m[i]; });
  write_vtk_data_array<std::uint8_t>(out, "kind", 1, n, [&](std::size_t i) { return static_cast<std::uint8_t>(P.kind[i]); });
  write_vtk_data_array<std::int32_t>(out, "tag", 1, n, [&](std::size_t i) { return P.tag[i]; });
  out.write("      </PointData>\n");
}

// Vertex cell i holds point i alone: connectivity 0..n-1, offsets (one past each cell's end) 1..n.
void write_points_and_verts(AtomicFileWriter& out, const Particles& P) {
  const std::size_t n = P.size();
  out.write("      <Points>\n");
  write_xyz_array(out, "Points", P.x, P.y, P.z);
  out.write("      </Points>\n      <Verts>\n");
  write_vtk_data_array<std::int64_t>(out, "connectivity", 1, n, [](std::size_t i) { return static_cast<std::int64_t>(i); });
  write_vtk_data_array<std::int64_t>(out, "offsets", 1, n, [](std::size_t i) { return static_cast<std::int64_t>(i) + 1; });
  out.write("      </Verts>\n");
}

void write_vtp_document(AtomicFileWriter& out, const Particles& particles, double time, double pressure_datum) {
  out.write("<?xml version=\"1.0\"?>\n"
            "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
            "  <PolyData>\n");
  // Lets ParaView show the time of a single frame opened without the .pvd.
  out.write(fmt::format("    <FieldData>\n"
                        "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
                        "format=\"ascii\">{}</DataArray>\n"
                        "    </FieldData>\n",
                        time));
  out.write(fmt::format("    <Piece NumberOfPoints=\"{0}\" NumberOfVerts=\"{0}\" NumberOfLines=\"0\" "
                        "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                        particles.size()));
  write_point_data(out, particles, pressure_datum);
  write_points_and_verts(out, particles);
  out.write("    </Piece>\n  </PolyData>\n</VTKFile>\n");
}

std::string xml_attribute_escaped(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

void write_vtp(const std::filesystem::path& file, const Particles& particles, double time,
               double pressure_datum) {
  check_consistent(particles);
  AtomicFileWriter out(file);
  write_vtp_document(out, particles, time, pressure_datum);
  out.commit();
}

PvdCollection::PvdCollection(std::filesystem::path pvd_file) : pvd_file_(std::move(pvd_file)) {
  rewrite();  // an empty but valid collection, and an early error if the directory is unwritable
}

void PvdCollection::add(double time, const std::string& relative_vtp_path) {
  frames_.emplace_back(time, relative_vtp_path);
  rewrite();
}

void PvdCollection::rewrite() const {
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  xml += "  <Collection>\n";
  for (const auto& [time, path] : frames_) {
    // "{}" prints the shortest decimal that reads back as the same double.
    fmt::format_to(std::back_inserter(xml),
                   "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", time,
                   xml_attribute_escaped(path));
  }
  xml += "  </Collection>\n";
  xml += "</VTKFile>\n";
  write_file_atomically(pvd_file_, xml);
}

}  // namespace lcmsph
