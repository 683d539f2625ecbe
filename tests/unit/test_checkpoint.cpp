// Checkpoint files (issue 5): a file that is torn, corrupted, of another format version or not a
// checkpoint is refused with the reason; the directory keeps the newest two and, resuming, falls back
// past a bad newest one to the previous one. The state stream refuses a layout it does not expect.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "checkpoint/checkpoint_file.hpp"
#include "checkpoint/particles_state.hpp"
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
  StateWriter out;
  out.section("test");
  out.value(3.25);
  out.values(std::vector<int>{1, 2, 3});
  out.text("gate");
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

TEST_F(CheckpointTest, StateReaderRefusesAnotherLayoutAndRunningPastTheEnd) {
  const std::string payload = sample_payload();
  StateReader wrong(payload);
  EXPECT_THROW(wrong.section("other"), CheckpointError);

  StateReader in(payload);
  in.section("test");
  EXPECT_EQ(in.value<double>(), 3.25);
  std::vector<int> values;
  in.values(values);
  EXPECT_EQ(values, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(in.text(), "gate");
  EXPECT_TRUE(in.at_end());
  EXPECT_THROW(in.value<double>(), CheckpointError);

  StateReader truncated(std::string_view(payload).substr(0, payload.size() - 2));
  truncated.section("test");
  truncated.value<double>();
  truncated.values(values);
  EXPECT_THROW(truncated.text(), CheckpointError);
}

TEST_F(CheckpointTest, ParticlesRoundTripInStorageOrder) {
  Particles P;
  P.push_back(0.1, 0.2, 0.3, 0.4, 1000.0, 0.5, ParticleKind::resin, 3);
  P.push_back(1.1, 1.2, 1.3, 1.4, 1001.0, 1.5, ParticleKind::wall, -1);
  P.p = {12.5, -3.0};
  StateWriter out;
  save_particles(out, P);
  Particles back;
  StateReader in(out.bytes());
  load_particles(in, back);
  EXPECT_EQ(back.x, P.x);
  EXPECT_EQ(back.vy, P.vy);
  EXPECT_EQ(back.p, P.p);
  EXPECT_EQ(back.kind, P.kind);
  EXPECT_EQ(back.tag, P.tag);
  EXPECT_TRUE(in.at_end());
}

}  // namespace
