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

// Base64 of a byte stream given in pieces, written to the file in blocks: a snapshot's arrays are
// encoded as they are read, never held whole (at a million particles the document is 120 MB).
class Base64Writer {
 public:
  explicit Base64Writer(AtomicFileWriter& out) : out_(out) {}

  void put(std::string_view bytes) {
    for (const char c : bytes) {
      group_[grouped_++] = static_cast<std::uint8_t>(c);
      if (grouped_ == 3) encode_group();
    }
    if (text_.size() >= kBlock) flush();
  }

  // The last group padded with '=', and everything written.
  void finish() {
    if (grouped_ > 0) {
      const int rest = grouped_;
      for (int k = grouped_; k < 3; ++k) group_[k] = 0;
      encode_group();
      text_[text_.size() - 1] = '=';
      if (rest == 1) text_[text_.size() - 2] = '=';
    }
    flush();
  }

 private:
  static constexpr std::size_t kBlock = 1 << 16;

  void encode_group() {
    static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const std::uint32_t triple = (std::uint32_t(group_[0]) << 16) | (std::uint32_t(group_[1]) << 8) | group_[2];
    for (const int shift : {18, 12, 6, 0}) text_ += alphabet[(triple >> shift) & 63];
    grouped_ = 0;
  }

  void flush() {
    out_.write(text_);
    text_.clear();
  }

  AtomicFileWriter& out_;
  std::uint8_t group_[3] = {0, 0, 0};
  int grouped_ = 0;
  std::string text_;
};

template <class T> constexpr std::string_view vtk_type_name();
template <> constexpr std::string_view vtk_type_name<double>() { return "Float64"; }
template <> constexpr std::string_view vtk_type_name<std::int64_t>() { return "Int64"; }
template <> constexpr std::string_view vtk_type_name<std::int32_t>() { return "Int32"; }
template <> constexpr std::string_view vtk_type_name<std::uint8_t>() { return "UInt8"; }

void check_consistent(const Particles& particles) {
  const std::size_t n = particles.size();
  const bool same = particles.y.size() == n && particles.vx.size() == n && particles.vy.size() == n &&
                    particles.rho.size() == n && particles.p.size() == n && particles.m.size() == n &&
                    particles.kind.size() == n && particles.tag.size() == n;
  if (!same) throw std::invalid_argument("write_vtp: particle arrays have different lengths");
}

// ---- XML --------------------------------------------------------------------------------------

// One DataArray of `count` values value(0) .. value(count - 1), in VTK's uncompressed inline "binary"
// format: one base64 stream of a UInt64 byte count followed by the raw values (header and data are
// encoded together: VTK's reader decodes them as one stream).
template <class T, class Value>
void write_data_array(AtomicFileWriter& out, std::string_view name, int components, std::size_t count, Value value) {
  out.write(fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"binary\">",
                        vtk_type_name<T>(), name, components));
  Base64Writer base64(out);
  std::string bytes;
  append_little_endian(bytes, static_cast<std::uint64_t>(count * sizeof(T)));
  for (std::size_t i = 0; i < count; ++i) {
    append_little_endian(bytes, static_cast<T>(value(i)));
    if (bytes.size() >= 4096) {
      base64.put(bytes);
      bytes.clear();
    }
  }
  base64.put(bytes);
  base64.finish();
  out.write("</DataArray>\n");
}

// VTK points and vectors are 3D: two planar components interleaved into (a, b, 0) triples.
void write_xyz_array(AtomicFileWriter& out, std::string_view name, const std::vector<double>& a,
                     const std::vector<double>& b) {
  write_data_array<double>(out, name, 3, 3 * a.size(), [&](std::size_t k) {
    const std::size_t i = k / 3;
    return k % 3 == 0 ? a[i] : k % 3 == 1 ? b[i] : 0.0;
  });
}

void write_point_data(AtomicFileWriter& out, const Particles& P, double pressure_datum) {
  const std::size_t n = P.size();
  out.write("      <PointData Scalars=\"pressure\" Vectors=\"velocity\">\n");
  write_xyz_array(out, "velocity", P.vx, P.vy);
  write_data_array<double>(out, "pressure", 1, n, [&](std::size_t i) { return P.p[i] + pressure_datum; });
  write_data_array<double>(out, "density", 1, n, [&](std::size_t i) { return P.rho[i]; });
  write_data_array<double>(out, "mass", 1, n, [&](std::size_t i) { return P.m[i]; });
  write_data_array<std::uint8_t>(out, "kind", 1, n, [&](std::size_t i) { return static_cast<std::uint8_t>(P.kind[i]); });
  write_data_array<std::int32_t>(out, "tag", 1, n, [&](std::size_t i) { return P.tag[i]; });
  out.write("      </PointData>\n");
}

// Vertex cell i holds point i alone: connectivity 0..n-1, offsets (one past each cell's end) 1..n.
void write_points_and_verts(AtomicFileWriter& out, const Particles& P) {
  const std::size_t n = P.size();
  out.write("      <Points>\n");
  write_xyz_array(out, "Points", P.x, P.y);
  out.write("      </Points>\n      <Verts>\n");
  write_data_array<std::int64_t>(out, "connectivity", 1, n, [](std::size_t i) { return static_cast<std::int64_t>(i); });
  write_data_array<std::int64_t>(out, "offsets", 1, n, [](std::size_t i) { return static_cast<std::int64_t>(i) + 1; });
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
