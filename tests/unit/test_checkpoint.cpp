// Checkpoint files (issue 5): a file that is torn, corrupted, of another format version or not a
// checkpoint is refused with the reason; the directory keeps the newest two and, resuming, falls back
// past a bad newest one to the previous one. The state stream refuses a layout it does not expect.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "checkpoint/checkpoint_file.hpp"
#include "common/atomic_file.hpp"
#include "common/output_error.hpp"
#include "sph/particles.hpp"
#include "common/state_stream.hpp"

namespace {

namespace fs = std::filesystem;
using namespace lcmsph;

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "lcmsph_ckpt_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string bytes_of(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  static void write_bytes(const fs::path& file, const std::string& bytes) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  }

  fs::path dir_;
};

std::string sample_payload() {
  StateArchive out;
  out.section("test");
  double number = 3.25;
  std::vector<int> list{1, 2, 3};
  std::string name = "gate";
  out.value(number);
  out.values(list);
  out.text(name);
  return out.bytes();
}

TEST_F(CheckpointTest, RoundTripsThePayloadExactly) {
  const fs::path file = dir_ / "a.ckpt";
  write_checkpoint_file(file, sample_payload());
  const CheckpointRead read = read_checkpoint_file(file);
  ASSERT_TRUE(read.problem.empty()) << read.problem;
  EXPECT_EQ(read.payload, sample_payload());
  EXPECT_FALSE(fs::exists(dir_ / "a.ckpt.tmp"));
}

TEST_F(CheckpointTest, RefusesTornCorruptForeignAndOtherVersionFiles) {
  const fs::path file = dir_ / "a.ckpt";
  write_checkpoint_file(file, sample_payload());
  const std::string good = bytes_of(file);

  write_bytes(file, good.substr(0, good.size() - 1));  // torn: the last byte never reached the disk
  EXPECT_NE(read_checkpoint_file(file).problem.find("torn"), std::string::npos);
  write_bytes(file, good.substr(0, 10));  // torn inside the header
  EXPECT_NE(read_checkpoint_file(file).problem.find("torn"), std::string::npos);

  std::string flipped = good;
  flipped[flipped.size() - 3] ^= 0x10;  // one bit of the payload
  write_bytes(file, flipped);
  EXPECT_NE(read_checkpoint_file(file).problem.find("checksum"), std::string::npos);

  std::string other_version = good;
  other_version[8] = static_cast<char>(kCheckpointFormatVersion + 1);
  write_bytes(file, other_version);
  EXPECT_NE(read_checkpoint_file(file).problem.find("format version"), std::string::npos);

  write_bytes(file, "not a checkpoint at all, but long enough for a header");
  EXPECT_NE(read_checkpoint_file(file).problem.find("not an lcmsph checkpoint"), std::string::npos);
  EXPECT_FALSE(read_checkpoint_file(dir_ / "missing.ckpt").problem.empty());
}

TEST_F(CheckpointTest, DirectoryKeepsTheNewestTwoAndFallsBackPastABadOne) {
  const CheckpointDirectory checkpoints(dir_ / "checkpoints");
  for (long long step : {10, 20, 30}) checkpoints.write(step, sample_payload() + std::to_string(step));
  const std::vector<fs::path> files = checkpoints.files();
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].filename(), "step_000000030.ckpt");
  EXPECT_EQ(files[1].filename(), "step_000000020.ckpt");

  std::vector<std::string> notes;
  auto found = checkpoints.newest_sound(notes);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->file, files[0]);
  EXPECT_TRUE(notes.empty());

  fs::resize_file(files[0], fs::file_size(files[0]) - 5);
  found = checkpoints.newest_sound(notes);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->file, files[1]);
  EXPECT_EQ(found->payload, sample_payload() + "20");
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("using the previous checkpoint"), std::string::npos);

  fs::resize_file(files[1], 3);
  notes.clear();
  EXPECT_FALSE(checkpoints.newest_sound(notes));
  EXPECT_EQ(notes.size(), 2u);
}

TEST_F(CheckpointTest, DirectoryRefusesACheckpointOfAnotherFormatVersionInOneLine) {
  const CheckpointDirectory checkpoints(dir_ / "checkpoints");
  const fs::path file = checkpoints.write(10, sample_payload());
  std::string older = bytes_of(file);
  older[8] = static_cast<char>(kCheckpointFormatVersion - 1);  // the version follows the 8-byte magic
  write_bytes(file, older);
  std::vector<std::string> notes;
  try {
    checkpoints.newest_sound(notes);
    FAIL() << "a checkpoint of format version " << kCheckpointFormatVersion - 1 << " was taken";
  } catch (const CheckpointError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(fmt::format("checkpoint format version {}, written by an older lcmsph",
                                       kCheckpointFormatVersion - 1)),
              std::string::npos) << message;
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST_F(CheckpointTest, ArchiveRefusesAnotherLayoutAndRunningPastTheEnd) {
  const std::string payload = sample_payload();
  StateArchive wrong(payload);
  EXPECT_THROW(wrong.section("other"), CheckpointError);

  StateArchive in(payload);
  EXPECT_TRUE(in.loading());
  in.section("test");
  double number = 0.0;
  std::vector<int> values;
  std::string name;
  in.value(number);
  in.values(values);
  in.text(name);
  EXPECT_EQ(number, 3.25);
  EXPECT_EQ(values, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(name, "gate");
  EXPECT_TRUE(in.at_end());
  EXPECT_THROW(in.value(number), CheckpointError);

  StateArchive truncated(std::string_view(payload).substr(0, payload.size() - 2));
  truncated.section("test");
  truncated.value(number);
  truncated.values(values);
  EXPECT_THROW(truncated.text(name), CheckpointError);

  StateArchive sized(payload);
  sized.section("test");
  sized.value(number);
  EXPECT_THROW(sized.values(values, 4, "four values expected"), CheckpointError);
}

// One serialise function for both directions: what it writes, it reads back into the same places.
TEST_F(CheckpointTest, ArchiveReadsBackWhatItWroteThroughTheSameFunction) {
  struct Sample {
    double a = 0.0;
    std::vector<std::int32_t> list;
    std::vector<std::vector<double>> nested;
    void serialise(StateArchive& archive) {
      archive.section("sample");
      archive.value(a);
      archive.values(list);
      archive.each(nested, [](StateArchive& inner, std::vector<double>& v) { inner.values(v); });
    }
  };
  Sample original{2.5, {4, -1}, {{1.0}, {}, {2.0, 3.0}}};
  StateArchive out;
  original.serialise(out);
  Sample back;
  StateArchive in(out.bytes());
  back.serialise(in);
  EXPECT_TRUE(in.at_end());
  EXPECT_EQ(back.a, original.a);
  EXPECT_EQ(back.list, original.list);
  EXPECT_EQ(back.nested, original.nested);
}

// The checkpoint's buffer is reserved at the size a counting pass finds (run_simulation): the count
// must be the bytes the same function writes, and the counter must keep none of them.
TEST_F(CheckpointTest, CounterCountsTheBytesAWriteTakes) {
  std::vector<double> values(1000, 1.5);
  std::vector<std::int32_t> ids{7, 8, 9};
  std::string text = "a gate";
  const auto write = [&](StateArchive& a) {
    a.section("counted");
    a.values(values);
    a.values(ids);
    a.text(text);
    double one = 1.0;
    a.value(one);
  };
  StateArchive counter = StateArchive::counter(StateArchive::Use::checkpoint);
  write(counter);
  StateArchive out;
  write(out);
  EXPECT_EQ(counter.written(), out.bytes().size());
  EXPECT_TRUE(counter.bytes().empty());
  EXPECT_EQ(out.written(), out.bytes().size());
  EXPECT_GT(out.written(), 8000u);
}

// A checkpoint streamed from its state (run_simulation) is the file a buffered write of the same
// state gives, byte for byte, across several of its 1 MB blocks; a state that changes between the
// counting pass and the write throws, and leaves the file that was there as it was, and no .tmp.
TEST_F(CheckpointTest, StreamedCheckpointIsTheBufferedOneAndRefusesAStateThatChanged) {
  std::vector<double> values(400000);  // 3.2 MB
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = 0.5 * static_cast<double>(k);
  std::vector<std::int32_t> ids(1000, 7);
  int passes = 0;
  const StateWriter state = [&](StateArchive& a) {
    ++passes;
    a.section("streamed");
    for (std::int32_t& id : ids) a.value(id);  // many small pieces
    a.values(values);
    std::string text = "a gate";
    a.text(text);
  };
  StateArchive buffered;
  state(buffered);
  const fs::path by_buffer = dir_ / "buffered.ckpt", by_stream = dir_ / "streamed.ckpt";
  write_checkpoint_file(by_buffer, buffered.bytes());
  passes = 0;
  write_checkpoint_file(by_stream, state);
  EXPECT_EQ(passes, 2);
  EXPECT_EQ(bytes_of(by_stream), bytes_of(by_buffer));
  const CheckpointRead read = read_checkpoint_file(by_stream);
  EXPECT_TRUE(read.problem.empty()) << read.problem;
  EXPECT_EQ(read.payload, buffered.bytes());

  const std::string before = bytes_of(by_stream);
  const StateWriter changing = [&](StateArchive& a) {
    state(a);
    values[12345] += 1.0;  // the second pass writes another value of the same size
  };
  EXPECT_THROW(write_checkpoint_file(by_stream, changing), OutputError);
  EXPECT_EQ(bytes_of(by_stream), before);
  for (const auto& entry : fs::directory_iterator(dir_)) EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
}

// A fallback state is written into the storage of the one it replaces (run_simulation's last good
// state), and says what it is for.
TEST_F(CheckpointTest, FallbackArchiveReusesTheStorageItIsGiven) {
  std::string previous(1 << 16, 'x');
  const std::size_t capacity = previous.capacity();
  StateArchive out(StateArchive::Use::fallback, std::move(previous));
  EXPECT_FALSE(out.for_checkpoint());
  EXPECT_TRUE(out.bytes().empty());
  std::vector<double> values(100, 2.0);
  out.values(values);
  const std::string bytes = out.release();
  EXPECT_EQ(bytes.size(), sizeof(std::uint64_t) + 100 * sizeof(double));
  EXPECT_TRUE(StateArchive().for_checkpoint());
  EXPECT_GE(capacity, std::size_t{1} << 16);
}

// Snapshots and checkpoints are written in pieces (common/atomic_file.hpp): a writer that never
// commits (an exception part-way) leaves the old file as it was and no .tmp; one that commits leaves
// the pieces in order.
TEST_F(CheckpointTest, AtomicWriterInPiecesCommitsWholeOrLeavesTheOldFile) {
  const fs::path file = dir_ / "snapshot.vtp";
  write_bytes(file, "old");
  {
    AtomicFileWriter out(file);
    out.write("half of a new ");
  }
  EXPECT_EQ(bytes_of(file), "old");
  EXPECT_FALSE(fs::exists(dir_ / "snapshot.vtp.tmp"));
  {
    AtomicFileWriter out(file);
    out.write("new ");
    out.write(std::string(100000, 'z'));
    out.write(" end");
    out.commit();
  }
  EXPECT_EQ(bytes_of(file), "new " + std::string(100000, 'z') + " end");
  EXPECT_FALSE(fs::exists(dir_ / "snapshot.vtp.tmp"));
  write_file_atomically(file, {"header|", "payload"});
  EXPECT_EQ(bytes_of(file), "header|payload");
}

TEST_F(CheckpointTest, ParticlesRoundTripInStorageOrder) {
  Particles P;
  P.push_back(0.1, 0.2, 0.3, 0.4, 1000.0, 0.5, ParticleKind::resin, 3);
  P.push_back(1.1, 1.2, 1.3, 1.4, 1001.0, 1.5, ParticleKind::wall, -1);
  P.p = {12.5, -3.0};
  StateArchive out;
  P.serialise(out);
  Particles back;
  StateArchive in(out.bytes());
  back.serialise(in);
  EXPECT_EQ(back.x, P.x);
  EXPECT_EQ(back.vy, P.vy);
  EXPECT_EQ(back.p, P.p);
  EXPECT_EQ(back.kind, P.kind);
  EXPECT_EQ(back.tag, P.tag);
  EXPECT_TRUE(in.at_end());
}

}  // namespace
