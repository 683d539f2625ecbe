#pragma once
// A solver's or an observer's state as a flat byte string, for checkpoints: plain values and arrays
// in this machine's byte order (the checkpoint header records it), with named section markers, so
// that a reader that expects another layout (a missed field, another format version) stops with a
// clear error instead of reading values into the wrong places.
//
// Each class names its fields once, in one `serialise(StateArchive&)`, and the archive either writes
// them (a new archive) or reads them back into the same places (an archive over a checkpoint's
// bytes): no field can be saved and not loaded, or loaded in another order.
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

class StateArchive {
 public:
  StateArchive() = default;                                              // writes
  explicit StateArchive(std::string_view bytes) : reading_(true), in_(bytes) {}  // reads `bytes`

  bool loading() const { return reading_; }

  // A named marker; reading, throws CheckpointError unless the next item is the marker `name`.
  void section(std::string_view name) {
    std::string found(name);
    text(found);
    if (found != name)
      throw CheckpointError("checkpoint layout: expected section '" + std::string(name) + "', found '" +
                            found.substr(0, 40) + "'");
  }

  template <class T>
  void value(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (reading_) std::memcpy(&v, take(sizeof(T)), sizeof(T));
    else out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }

  template <class T>
  void values(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::uint64_t n = v.size();
    value(n);
    if (reading_) {
      if (n > (in_.size() - position_) / sizeof(T)) throw CheckpointError("checkpoint layout: array runs past the end");
      v.resize(n);
      if (n > 0) std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
    } else if (n > 0) {
      out_.append(reinterpret_cast<const char*>(v.data()), n * sizeof(T));
    }
  }

  // An array whose length the case fixes: one of another length is refused ("checkpoint layout:
  // `what`").
  template <class T>
  void values(std::vector<T>& v, std::size_t expected, std::string_view what) {
    values(v);
    require(v.size() == expected, what);
  }

  void text(std::string& s) {
    std::uint64_t n = s.size();
    value(n);
    if (reading_) {
      if (n > in_.size() - position_) throw CheckpointError("checkpoint layout: text runs past the end");
      s.assign(take(n), n);
    } else {
      out_.append(s);
    }
  }

  // The elements of `v` one by one, through `element(archive, T&)`: their count is written, or read
  // (at most `limit`) and `v` resized to it first.
  template <class T, class Element>
  void each(std::vector<T>& v, Element&& element, std::uint64_t limit = UINT32_MAX) {
    std::uint64_t n = v.size();
    value(n);
    if (reading_) {
      require(n <= limit, "implausibly many entries");
      v.resize(n);
    }
    for (T& item : v) element(*this, item);
  }

  // Reading, a check of what was read: throws CheckpointError("checkpoint layout: `what`") unless ok.
  void require(bool ok, std::string_view what) const {
    if (reading_ && !ok) throw CheckpointError("checkpoint layout: " + std::string(what));
  }

  // Writing: the bytes so far.
  const std::string& bytes() const { return out_; }
  std::string release() { return std::move(out_); }
  // Reading: whether every byte has been read.
  bool at_end() const { return position_ == in_.size(); }

 private:
  const char* take(std::size_t n) {
    if (n > in_.size() - position_) throw CheckpointError("checkpoint layout: value runs past the end");
    const char* start = in_.data() + position_;
    position_ += n;
    return start;
  }

  bool reading_ = false;
  std::string out_;
  std::string_view in_;
  std::size_t position_ = 0;
};

}  // namespace lcmsph
