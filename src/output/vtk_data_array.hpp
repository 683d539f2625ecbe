#pragma once
// One DataArray of a VTK XML file in VTK's inline "binary" form (base64 of a UInt64 byte count and the
// raw little-endian values), written as it is encoded: the particle snapshots (vtp_writer) and the
// seeding of a 3D part (part_vtp) share it.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

#include "common/atomic_file.hpp"

namespace lcmsph {
namespace vtk_detail {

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

}  // namespace vtk_detail

// One DataArray of `count` values value(0) .. value(count - 1), in VTK's uncompressed inline "binary"
// format: one base64 stream of a UInt64 byte count followed by the raw values (header and data are
// encoded together: VTK's reader decodes them as one stream).
template <class T, class Value>
void write_vtk_data_array(AtomicFileWriter& out, std::string_view name, int components, std::size_t count, Value value) {
  out.write(fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"binary\">",
                        vtk_detail::vtk_type_name<T>(), name, components));
  vtk_detail::Base64Writer base64(out);
  std::string bytes;
  vtk_detail::append_little_endian(bytes, static_cast<std::uint64_t>(count * sizeof(T)));
  for (std::size_t i = 0; i < count; ++i) {
    vtk_detail::append_little_endian(bytes, static_cast<T>(value(i)));
    if (bytes.size() >= 4096) {
      base64.put(bytes);
      bytes.clear();
    }
  }
  base64.put(bytes);
  base64.finish();
  out.write("</DataArray>\n");
}

}  // namespace lcmsph
