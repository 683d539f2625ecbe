#pragma once
// A solver's or an observer's state as a flat byte string, for checkpoints: plain values and arrays
// in this machine's byte order (the checkpoint header records it), with named section markers, so
// that a reader that expects another layout (a missed field, another format version) stops with a
// clear error instead of reading values into the wrong places.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace lcmsph {

// A checkpoint that cannot be used: torn, corrupt, of another format or another case.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  void section(std::string_view name) { text(name); }

  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }

  template <class T>
  void values(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(v.size());
    if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }

  void text(std::string_view s) {
    value<std::uint64_t>(s.size());
    bytes_.append(s.data(), s.size());
  }

  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class StateReader {
 public:
  explicit StateReader(std::string_view bytes) : bytes_(bytes) {}

  // Throws CheckpointError unless the next item is the marker `name`.
  void section(std::string_view name) {
    const std::string found = text();
    if (found != name)
      throw CheckpointError("checkpoint layout: expected section '" + std::string(name) + "', found '" +
                            found.substr(0, 40) + "'");
  }

  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }

  template <class T>
  void value(T& out) { out = value<T>(); }

  template <class T>
  void values(std::vector<T>& out) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::uint64_t n = value<std::uint64_t>();
    if (n > (bytes_.size() - position_) / sizeof(T)) throw CheckpointError("checkpoint layout: array runs past the end");
    out.resize(n);
    if (n > 0) std::memcpy(out.data(), take(n * sizeof(T)), n * sizeof(T));
  }

  std::string text() {
    const std::uint64_t n = value<std::uint64_t>();
    if (n > bytes_.size() - position_) throw CheckpointError("checkpoint layout: text runs past the end");
    const char* start = take(n);
    return std::string(start, n);
  }

  bool at_end() const { return position_ == bytes_.size(); }

 private:
  const char* take(std::size_t n) {
    if (n > bytes_.size() - position_) throw CheckpointError("checkpoint layout: value runs past the end");
    const char* start = bytes_.data() + position_;
    position_ += n;
    return start;
  }

  std::string_view bytes_;
  std::size_t position_ = 0;
};

}  // namespace lcmsph
