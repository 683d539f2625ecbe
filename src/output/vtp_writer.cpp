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

namespace lcmsph {

namespace {

// ---- binary encoding --------------------------------------------------------------------------

template <class T>
void append_little_endian(std::string& bytes, T value) {
  static_assert(std::is_trivially_copyable_v<T>);
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  // The file header promises LittleEndian whatever the host is.
  if constexpr (std::endian::native == std::endian::big) std::reverse(raw, raw + sizeof(T));
  bytes.append(raw, sizeof(T));
}

std::string base64_encode(std::string_view bytes) {
  static constexpr char alphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t triple = (std::uint32_t(std::uint8_t(bytes[i])) << 16) |
                                 (std::uint32_t(std::uint8_t(bytes[i + 1])) << 8) |
                                 std::uint32_t(std::uint8_t(bytes[i + 2]));
    out += alphabet[(triple >> 18) & 63];
    out += alphabet[(triple >> 12) & 63];
    out += alphabet[(triple >> 6) & 63];
    out += alphabet[triple & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t triple = std::uint32_t(std::uint8_t(bytes[i])) << 16;
    if (rest == 2) triple |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
    out += alphabet[(triple >> 18) & 63];
    out += alphabet[(triple >> 12) & 63];
    out += rest == 2 ? alphabet[(triple >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// VTK's uncompressed inline "binary" format: one base64 stream holding a UInt64 byte count followed
// by the raw values. (Header and data are encoded together: VTK's reader decodes them as one stream.)
template <class T>
std::string encode_vtk_binary(const std::vector<T>& values) {
  std::string bytes;
  bytes.reserve(sizeof(std::uint64_t) + values.size() * sizeof(T));
  append_little_endian(bytes, static_cast<std::uint64_t>(values.size() * sizeof(T)));
  for (const T& v : values) append_little_endian(bytes, v);
  return base64_encode(bytes);
}

template <class T> constexpr std::string_view vtk_type_name();
template <> constexpr std::string_view vtk_type_name<double>() { return "Float64"; }
template <> constexpr std::string_view vtk_type_name<std::int64_t>() { return "Int64"; }
template <> constexpr std::string_view vtk_type_name<std::int32_t>() { return "Int32"; }
template <> constexpr std::string_view vtk_type_name<std::uint8_t>() { return "UInt8"; }

// ---- arrays in VTK layout ---------------------------------------------------------------------

// Interleaves two planar components into (a, b, 0) triples: VTK points and vectors are 3D.
std::vector<double> as_xyz(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> xyz;
  xyz.reserve(3 * a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    xyz.push_back(a[i]);
    xyz.push_back(b[i]);
    xyz.push_back(0.0);
  }
  return xyz;
}

std::vector<std::uint8_t> kind_codes(const std::vector<ParticleKind>& kind) {
  std::vector<std::uint8_t> codes(kind.size());
  std::transform(kind.begin(), kind.end(), codes.begin(),
                 [](ParticleKind k) { return static_cast<std::uint8_t>(k); });
  return codes;
}

// Vertex cell i holds point i alone: connectivity 0..n-1, offsets (one past each cell's end) 1..n.
std::vector<std::int64_t> counting(std::int64_t first, std::size_t n) {
  std::vector<std::int64_t> values(n);
  for (std::size_t i = 0; i < n; ++i) values[i] = first + static_cast<std::int64_t>(i);
  return values;
}

void check_consistent(const Particles& particles) {
  const std::size_t n = particles.size();
  const bool same = particles.y.size() == n && particles.vx.size() == n && particles.vy.size() == n &&
                    particles.rho.size() == n && particles.p.size() == n && particles.m.size() == n &&
                    particles.kind.size() == n && particles.tag.size() == n;
  if (!same) throw std::invalid_argument("write_vtp: particle arrays have different lengths");
}

// ---- XML --------------------------------------------------------------------------------------

template <class T>
void append_data_array(std::string& xml, std::string_view name, int components,
                       const std::vector<T>& values) {
  fmt::format_to(std::back_inserter(xml),
                 "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
                 "format=\"binary\">{}</DataArray>\n",
                 vtk_type_name<T>(), name, components, encode_vtk_binary(values));
}

void append_point_data(std::string& xml, const Particles& particles, double pressure_datum) {
  xml += "      <PointData Scalars=\"pressure\" Vectors=\"velocity\">\n";
  append_data_array(xml, "velocity", 3, as_xyz(particles.vx, particles.vy));
  std::vector<double> pressure = particles.p;
  for (double& p : pressure) p += pressure_datum;
  append_data_array(xml, "pressure", 1, pressure);
  append_data_array(xml, "density", 1, particles.rho);
  append_data_array(xml, "mass", 1, particles.m);
  append_data_array(xml, "kind", 1, kind_codes(particles.kind));
  append_data_array(xml, "tag", 1, particles.tag);
  xml += "      </PointData>\n";
}

void append_points_and_verts(std::string& xml, const Particles& particles) {
  const std::size_t n = particles.size();
  xml += "      <Points>\n";
  append_data_array(xml, "Points", 3, as_xyz(particles.x, particles.y));
  xml += "      </Points>\n";
  xml += "      <Verts>\n";
  append_data_array(xml, "connectivity", 1, counting(0, n));
  append_data_array(xml, "offsets", 1, counting(1, n));
  xml += "      </Verts>\n";
}

std::string vtp_document(const Particles& particles, double time, double pressure_datum) {
  const std::size_t n = particles.size();
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n";
  xml += "  <PolyData>\n";
  // Lets ParaView show the time of a single frame opened without the .pvd.
  fmt::format_to(std::back_inserter(xml),
                 "    <FieldData>\n"
                 "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
                 "format=\"ascii\">{}</DataArray>\n"
                 "    </FieldData>\n",
                 time);
  fmt::format_to(std::back_inserter(xml),
                 "    <Piece NumberOfPoints=\"{0}\" NumberOfVerts=\"{0}\" NumberOfLines=\"0\" "
                 "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                 n);
  append_point_data(xml, particles, pressure_datum);
  append_points_and_verts(xml, particles);
  xml += "    </Piece>\n";
  xml += "  </PolyData>\n";
  xml += "</VTKFile>\n";
  return xml;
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
  write_file_atomically(file, vtp_document(particles, time, pressure_datum));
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
