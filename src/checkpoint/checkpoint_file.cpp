#include "checkpoint/checkpoint_file.hpp"

#include <zlib.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <system_error>

#include "common/atomic_file.hpp"
#include "common/output_error.hpp"
#include "common/state_stream.hpp"

namespace lcmsph {

namespace {

constexpr char kMagic[8] = {'L', 'C', 'M', 'S', 'P', 'H', 'C', 'K'};
constexpr std::uint32_t kByteOrderMark = 0x01020304;
constexpr std::size_t kHeaderSize = sizeof(kMagic) + 4 + 4 + 8 + 4;

std::uint32_t crc32_update(std::uint32_t crc, std::string_view bytes) {
  uLong c = crc;
  // zlib takes a uInt length: feed large payloads in pieces.
  for (std::size_t offset = 0; offset < bytes.size();) {
    const std::size_t piece = std::min<std::size_t>(bytes.size() - offset, 1u << 30);
    c = crc32(c, reinterpret_cast<const Bytef*>(bytes.data() + offset), static_cast<uInt>(piece));
    offset += piece;
  }
  return static_cast<std::uint32_t>(c);
}

std::uint32_t crc32_of(std::string_view bytes) { return crc32_update(static_cast<std::uint32_t>(crc32(0L, Z_NULL, 0)), bytes); }

template <class T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
T get(const std::string& in, std::size_t& at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof(T));
  at += sizeof(T);
  return v;
}

// The step in "step_000001234.ckpt", or -1.
long long step_of(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  if (name.size() < 11 || name.rfind("step_", 0) != 0 || file.extension() != ".ckpt") return -1;
  const std::string digits = name.substr(5, name.size() - 10);
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  return std::stoll(digits);
}

}  // namespace

namespace {

std::string header_of(std::uint64_t payload_size, std::uint32_t crc) {
  std::string header;
  header.reserve(kHeaderSize);
  header.append(kMagic, sizeof(kMagic));
  put<std::uint32_t>(header, kCheckpointFormatVersion);
  put<std::uint32_t>(header, kByteOrderMark);
  put<std::uint64_t>(header, payload_size);
  put<std::uint32_t>(header, crc);
  return header;
}

// A streamed state's pieces, checksummed and written to the file in blocks of 1 MB (an archive's
// values come a few bytes at a time; its arrays go straight through).
class ChecksummedFileSink {
 public:
  explicit ChecksummedFileSink(AtomicFileWriter* out) : out_(out) {
    if (out_ != nullptr) block_.reserve(kBlock);
  }
  void operator()(std::string_view piece) {
    crc_ = crc32_update(crc_, piece);
    if (out_ == nullptr) return;
    if (block_.size() + piece.size() > kBlock) flush();
    if (piece.size() >= kBlock) out_->write(piece);
    else block_.append(piece);
  }
  void flush() {
    if (!block_.empty()) out_->write(block_);
    block_.clear();
  }
  std::uint32_t crc() const { return crc_; }

 private:
  static constexpr std::size_t kBlock = 1 << 20;
  AtomicFileWriter* out_;
  std::string block_;
  std::uint32_t crc_ = static_cast<std::uint32_t>(crc32(0L, Z_NULL, 0));
};

}  // namespace

void write_checkpoint_file(const std::filesystem::path& file, std::string_view payload) {
  write_file_atomically(file, {header_of(payload.size(), crc32_of(payload)), payload});  // no copy of the payload
}

void write_checkpoint_file(const std::filesystem::path& file, const StateWriter& state) {
  ChecksummedFileSink digest(nullptr);
  StateArchive count = StateArchive::streaming(StateArchive::Use::checkpoint, digest);
  state(count);
  AtomicFileWriter out(file);
  out.write(header_of(count.written(), digest.crc()));
  ChecksummedFileSink sink(&out);
  StateArchive write = StateArchive::streaming(StateArchive::Use::checkpoint, sink);
  state(write);
  sink.flush();
  if (write.written() != count.written() || sink.crc() != digest.crc())
    throw OutputError(fmt::format("cannot write {}: the state changed while it was written", file.string()));
  out.commit();
}

CheckpointRead read_checkpoint_file(const std::filesystem::path& file) {
  CheckpointRead result;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    result.problem = "cannot be opened";
    return result;
  }
  // Read at its size in one piece: a checkpoint can be a large part of the run's memory.
  std::string bytes;
  in.seekg(0, std::ios::end);
  const std::streamoff file_size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (file_size > 0) {
    bytes.resize(static_cast<std::size_t>(file_size));
    in.read(bytes.data(), file_size);
    bytes.resize(static_cast<std::size_t>(in.gcount()));
  }
  if (bytes.size() < kHeaderSize || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    result.problem = bytes.size() < kHeaderSize ? fmt::format("torn: {} bytes, shorter than a header", bytes.size())
                                                : "not an lcmsph checkpoint";
    return result;
  }
  std::size_t at = sizeof(kMagic);
  const auto version = result.version = get<std::uint32_t>(bytes, at);
  const auto order = get<std::uint32_t>(bytes, at);
  const auto size = get<std::uint64_t>(bytes, at);
  const auto crc = get<std::uint32_t>(bytes, at);
  if (version != kCheckpointFormatVersion) {
    result.problem = fmt::format("format version {}, this lcmsph reads version {}", version, kCheckpointFormatVersion);
  } else if (order != kByteOrderMark) {
    result.problem = "written on a machine of another byte order";
  } else if (bytes.size() - kHeaderSize != size) {
    result.problem = fmt::format("torn: {} payload bytes of {}", bytes.size() - kHeaderSize, size);
  } else if (crc32_of(std::string_view(bytes).substr(kHeaderSize)) != crc) {
    result.problem = "corrupt: checksum mismatch";
  } else {
    bytes.erase(0, kHeaderSize);
    result.payload = std::move(bytes);
  }
  return result;
}

CheckpointDirectory::CheckpointDirectory(std::filesystem::path directory, int keep)
    : directory_(std::move(directory)), keep_(std::max(keep, 1)) {}

std::filesystem::path CheckpointDirectory::file_of(long long step) const {
  create_output_directory(directory_);
  return directory_ / fmt::format("step_{:09d}.ckpt", step);
}

void CheckpointDirectory::remove_older() const {
  const std::vector<std::filesystem::path> all = files();
  for (std::size_t k = static_cast<std::size_t>(keep_); k < all.size(); ++k) {
    std::error_code ignored;  // an old checkpoint left behind costs disk space, nothing else
    std::filesystem::remove(all[k], ignored);
  }
}

std::filesystem::path CheckpointDirectory::write(long long step, std::string_view payload) const {
  const std::filesystem::path file = file_of(step);
  write_checkpoint_file(file, payload);
  remove_older();
  return file;
}

std::filesystem::path CheckpointDirectory::write(long long step, const StateWriter& state) const {
  const std::filesystem::path file = file_of(step);
  write_checkpoint_file(file, state);
  remove_older();
  return file;
}

std::vector<std::filesystem::path> CheckpointDirectory::files() const {
  std::vector<std::pair<long long, std::filesystem::path>> found;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory_, error)) {
    const long long step = step_of(entry.path());
    if (step >= 0 && entry.is_regular_file()) found.emplace_back(step, entry.path());
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::filesystem::path> files;
  for (auto& [step, path] : found) files.push_back(std::move(path));
  return files;
}

std::optional<CheckpointDirectory::Found> CheckpointDirectory::newest_sound(std::vector<std::string>& notes) const {
  for (const std::filesystem::path& file : files()) {
    CheckpointRead read = read_checkpoint_file(file);
    if (read.problem.empty()) return Found{file, std::move(read.payload)};
    // Another lcmsph's checkpoints are all of its format: none of them can be continued.
    if (read.version != kCheckpointFormatVersion)
      throw CheckpointError(fmt::format("{}: checkpoint format version {}, written by {} lcmsph; this one reads "
                                        "version {}: run the case again without --resume", file.string(),
                                        read.version, read.version < kCheckpointFormatVersion ? "an older" : "a newer",
                                        kCheckpointFormatVersion));
    notes.push_back(fmt::format("{}: {}; using the previous checkpoint", file.string(), read.problem));
  }
  return std::nullopt;
}

}  // namespace lcmsph
