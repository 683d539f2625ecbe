#pragma once
// Reading back what the VTK XML writers write (tests only): a DataArray's text by its name, and its
// inline "binary" values.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace lcmsph::vtk_decode {

// The opening tag and the text of the DataArray named `name`.
inline std::pair<std::string, std::string> data_array(const std::string& xml, const std::string& name) {
  const std::size_t at = xml.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const std::size_t start = xml.rfind('<', at);
  const std::size_t body = xml.find('>', at) + 1;
  const std::size_t end = xml.find("</DataArray>", body);
  return {xml.substr(start, body - start), xml.substr(body, end - body)};
}

inline std::string base64_decode(const std::string& text) {
  auto value_of = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  unsigned buffer = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=') break;
    const int v = value_of(c);
    if (v < 0) continue;
    buffer = (buffer << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((buffer >> bits) & 0xFF);
    }
  }
  return out;
}

// Decodes a VTK "binary" array (UInt64 byte count, then the values), checking the count. The test
// host is little endian, like the file.
template <class T>
std::vector<T> decode_vtk_binary(const std::string& base64) {
  const std::string bytes = base64_decode(base64);
  std::uint64_t size = 0;
  EXPECT_GE(bytes.size(), sizeof size);
  if (bytes.size() < sizeof size) return {};
  std::memcpy(&size, bytes.data(), sizeof size);
  EXPECT_EQ(size, bytes.size() - sizeof size);
  EXPECT_EQ(size % sizeof(T), 0u);
  std::vector<T> values(size / sizeof(T));
  if (size > 0) std::memcpy(values.data(), bytes.data() + sizeof size, size);
  return values;
}

}  // namespace lcmsph::vtk_decode
