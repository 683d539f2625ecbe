#pragma once
// Checkpoint files and the directory that keeps them (OUT_DIR/checkpoints).
// A file is: "LCMSPHCK", the format version, a byte-order mark, the payload's size and its CRC-32
// (zlib), then the payload (a StateArchive's bytes). It is written atomically (temporary file, fsync,
// rename, fsync of the directory), and a reader checks every one of those fields, so a file torn by
// a kill or a power cut, or corrupted later, is never taken for a good one.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/state_stream.hpp"

namespace lcmsph {

// 2: every class's state through one serialise function (common/state_stream.hpp), the loop's milestones
// as plain pairs, trapped air and dry spots without per-entry arrays. 3: the vents' records (vents that
// close) and the weakly compressible solver's vent buffer. 4: the particles' z and vz (3D parts).
inline constexpr std::uint32_t kCheckpointFormatVersion = 4;

// Writes a state into the archive it is given; called twice by a streamed write, it must write the
// same bytes both times.
using StateWriter = std::function<void(StateArchive&)>;

// Throws OutputError if it cannot be written.
void write_checkpoint_file(const std::filesystem::path& file, std::string_view payload);
// The same with the payload streamed from `state` into the file: once to count and checksum it, once
// to write it, in blocks, so that no copy of a large state is held. A state that changed between the
// two (its checksum differs) throws OutputError and leaves any earlier file as it was.
void write_checkpoint_file(const std::filesystem::path& file, const StateWriter& state);

struct CheckpointRead {
  std::string payload;
  std::string problem;  // empty when the file is sound, else why it cannot be used
  std::uint32_t version = kCheckpointFormatVersion;  // the format version its header gives
};
CheckpointRead read_checkpoint_file(const std::filesystem::path& file);

// The checkpoints of one run, named by step (step_000001234.ckpt); the newest `keep` are kept.
class CheckpointDirectory {
 public:
  explicit CheckpointDirectory(std::filesystem::path directory, int keep = 2);

  // Writes the checkpoint of `step`, then removes all but the newest `keep`. Returns its path.
  std::filesystem::path write(long long step, std::string_view payload) const;
  std::filesystem::path write(long long step, const StateWriter& state) const;  // streamed

  // The checkpoint files present, newest first.
  std::vector<std::filesystem::path> files() const;

  struct Found {
    std::filesystem::path file;
    std::string payload;
  };
  // The newest sound checkpoint; each newer one that is torn or corrupt adds a line to `notes`
  // ("FILE: why; using the previous one"). None when there is no sound one. Throws CheckpointError,
  // one line naming its version, at a checkpoint of another format version (another lcmsph's).
  std::optional<Found> newest_sound(std::vector<std::string>& notes) const;

  const std::filesystem::path& path() const { return directory_; }

 private:
  std::filesystem::path file_of(long long step) const;
  void remove_older() const;

  std::filesystem::path directory_;
  int keep_;
};

}  // namespace lcmsph
