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
  // What a written state is for. A checkpoint is resumed, bit for bit. A fallback is a state this
  // process may go back to and end with (the run loop's last sound state): what only makes a resume
  // bit-identical (a kept preconditioner) can be left out of it, and is, since it can be as large as
  // the rest of the state.
  enum class Use : std::uint8_t { checkpoint, fallback };

  StateArchive() = default;  // writes a checkpoint's state
  // Writes a state for `use` into `buffer`'s storage: its bytes are dropped and its capacity kept, so
  // that the state that replaces an earlier one of about its size does not grow a second copy.
  explicit StateArchive(Use use, std::string buffer = {}) : use_(use), out_(std::move(buffer)) { out_.clear(); }
  explicit StateArchive(std::string_view bytes) : reading_(true), in_(bytes) {}  // reads `bytes`
  // Counts the bytes a state for `use` takes and keeps none of them: the size to reserve before the
  // state is written, so that a large one is not copied as its buffer grows.
  static StateArchive counter(Use use) {
    StateArchive a(use);
    a.counting_ = true;
    return a;
  }
  // Writes a state for `use` piece by piece into `sink` (a callable taking std::string_view), keeping
  // none of it: a checkpoint streamed to its file, without the copy in memory that was a large run's
  // peak (the panel at 1 mm: 150 MB). `sink` must outlive the archive.
  template <class Sink>
  static StateArchive streaming(Use use, Sink& sink) {
    StateArchive a(use);
    a.counting_ = true;
    a.sink_ = &sink;
    a.send_ = [](void* to, std::string_view piece) { (*static_cast<Sink*>(to))(piece); };
    return a;
  }

  bool loading() const { return reading_; }
  // Writing: whether the state is for a checkpoint (see Use).
  bool for_checkpoint() const { return use_ == Use::checkpoint; }
  // Writing: room for `bytes` in all, so that a state of a known size is written without regrowing.
  void reserve(std::size_t bytes) { out_.reserve(bytes); }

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
    else put(reinterpret_cast<const char*>(&v), sizeof(T));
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
      put(reinterpret_cast<const char*>(v.data()), n * sizeof(T));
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
      put(s.data(), s.size());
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

  // Writing: the bytes so far (none when counting or streaming), and their count.
  const std::string& bytes() const { return out_; }
  std::size_t written() const { return counting_ ? counted_ : out_.size(); }
  std::string release() { return std::move(out_); }
  // Reading: whether every byte has been read.
  bool at_end() const { return position_ == in_.size(); }

 private:
  void put(const char* data, std::size_t n) {
    if (counting_) {
      counted_ += n;
      if (sink_ != nullptr) send_(sink_, std::string_view(data, n));
    } else {
      out_.append(data, n);
    }
  }

  const char* take(std::size_t n) {
    if (n > in_.size() - position_) throw CheckpointError("checkpoint layout: value runs past the end");
    const char* start = in_.data() + position_;
    position_ += n;
    return start;
  }

  bool reading_ = false;
  Use use_ = Use::checkpoint;
  bool counting_ = false;
  std::size_t counted_ = 0;
  void* sink_ = nullptr;  // streaming(): where the pieces go, and how
  void (*send_)(void*, std::string_view) = nullptr;
  std::string out_;
  std::string_view in_;
  std::size_t position_ = 0;
};

}  // namespace lcmsph
