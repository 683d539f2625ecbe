// Output writers: VTP/PVD frames, CSV time series, summary JSON, console progress.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "common/output_error.hpp"
#include "output/progress.hpp"
#include "output/summary_writer.hpp"
#include "output/timeseries_writer.hpp"
#include "output/vtp_writer.hpp"
#include "sph/particles.hpp"
#include "vtk_decode.hpp"

namespace fs = std::filesystem;
using namespace lcmsph;

namespace {

using vtk_decode::data_array;
using vtk_decode::decode_vtk_binary;


// ---- helpers ----------------------------------------------------------------------------------

class OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("lcmsph_output_") + info->test_suite_name() + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> read_lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::size_t count_of(const std::string& text, char c) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), c));
}

Particles three_particles() {
  Particles p;
  p.push_back(0.001, 0.002, 0.1, -0.2, 1100.0, 1e-6, ParticleKind::resin, 0);
  p.push_back(-0.5, 0.25, 0.0, 0.0, 1000.0, 2e-6, ParticleKind::wall, -1);
  p.push_back(1.0 / 3.0, 7.0, 0.3, 0.4, 1050.5, 3e-6, ParticleKind::inlet, 2);
  p.p = {12.5, -3.25, 1.0e5};
  return p;
}

// A minimal well-formedness check: every element closed in order, nothing after the root, no stray
// '<' in text. Enough to catch broken writers without pulling in an XML library.
::testing::AssertionResult is_well_formed_xml(const std::string& xml) {
  std::vector<std::string> open;
  bool root_seen = false;
  std::size_t pos = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    const std::size_t end = xml.find('>', pos);
    if (end == std::string::npos) return ::testing::AssertionFailure() << "unclosed tag at " << pos;
    const std::string tag = xml.substr(pos + 1, end - pos - 1);
    if (tag.empty()) return ::testing::AssertionFailure() << "empty tag at " << pos;
    if (tag.front() == '?') {
      if (tag.back() != '?') return ::testing::AssertionFailure() << "bad declaration";
    } else if (tag.front() == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) {
        return ::testing::AssertionFailure() << "unexpected </" << name << ">";
      }
      open.pop_back();
    } else {
      if (open.empty() && root_seen) return ::testing::AssertionFailure() << "second root";
      root_seen = true;
      if (tag.back() != '/') open.push_back(tag.substr(0, tag.find_first_of(" \t\n/")));
      if (count_of(tag, '"') % 2 != 0) return ::testing::AssertionFailure() << "odd quotes: " << tag;
    }
    pos = end + 1;
  }
  if (!open.empty()) return ::testing::AssertionFailure() << "<" << open.back() << "> not closed";
  if (!root_seen) return ::testing::AssertionFailure() << "no root element";
  return ::testing::AssertionSuccess();
}

std::string attribute(const std::string& xml, const std::string& element, const std::string& name) {
  const std::size_t start = xml.find("<" + element + " ");
  if (start == std::string::npos) return {};
  const std::size_t end = xml.find('>', start);
  const std::string tag = xml.substr(start, end - start);
  const std::size_t at = tag.find(" " + name + "=\"");
  if (at == std::string::npos) return {};
  const std::size_t value = at + name.size() + 3;
  return tag.substr(value, tag.find('"', value) - value);
}

std::string read_stream(std::FILE* stream) {
  std::fflush(stream);
  std::rewind(stream);
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, stream)) > 0;) text.append(buffer, n);
  return text;
}

using VtpWriterTest = OutputTest;
using PvdCollectionTest = OutputTest;
using TimeseriesWriterTest = OutputTest;
using SummaryWriterTest = OutputTest;

}  // namespace

// ---- VTP --------------------------------------------------------------------------------------

TEST_F(VtpWriterTest, WritesWellFormedPolyDataWithAllArrays) {
  const fs::path file = dir_ / "frame.vtp";
  write_vtp(file, three_particles(), 0.125);
  const std::string xml = read_text(file);

  EXPECT_TRUE(is_well_formed_xml(xml));
  EXPECT_EQ(attribute(xml, "VTKFile", "type"), "PolyData");
  EXPECT_EQ(attribute(xml, "VTKFile", "byte_order"), "LittleEndian");
  EXPECT_EQ(attribute(xml, "VTKFile", "header_type"), "UInt64");
  EXPECT_EQ(attribute(xml, "Piece", "NumberOfPoints"), "3");
  EXPECT_EQ(attribute(xml, "Piece", "NumberOfVerts"), "3");
  for (const char* name : {"velocity", "pressure", "density", "mass", "kind", "tag", "Points",
                           "connectivity", "offsets", "TimeValue"}) {
    EXPECT_FALSE(data_array(xml, name).first.empty()) << name;
  }
  EXPECT_NE(data_array(xml, "velocity").first.find("NumberOfComponents=\"3\""), std::string::npos);
  EXPECT_NE(data_array(xml, "kind").first.find("type=\"UInt8\""), std::string::npos);
  EXPECT_NE(data_array(xml, "tag").first.find("type=\"Int32\""), std::string::npos);
  EXPECT_EQ(std::stod(data_array(xml, "TimeValue").second), 0.125);
  EXPECT_FALSE(fs::exists(dir_ / "frame.vtp.tmp"));
}

TEST_F(VtpWriterTest, BinaryArraysDecodeToTheParticleValues) {
  const Particles particles = three_particles();
  const fs::path file = dir_ / "frame.vtp";
  write_vtp(file, particles, 0.0);
  const std::string xml = read_text(file);

  EXPECT_EQ(decode_vtk_binary<double>(data_array(xml, "pressure").second), particles.p);
  EXPECT_EQ(decode_vtk_binary<double>(data_array(xml, "density").second), particles.rho);
  EXPECT_EQ(decode_vtk_binary<double>(data_array(xml, "mass").second), particles.m);
  EXPECT_EQ(decode_vtk_binary<std::int32_t>(data_array(xml, "tag").second), particles.tag);
  EXPECT_EQ(decode_vtk_binary<std::uint8_t>(data_array(xml, "kind").second),
            (std::vector<std::uint8_t>{0, 1, 2}));

  const auto points = decode_vtk_binary<double>(data_array(xml, "Points").second);
  const auto velocity = decode_vtk_binary<double>(data_array(xml, "velocity").second);
  ASSERT_EQ(points.size(), 9u);
  ASSERT_EQ(velocity.size(), 9u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(points[3 * i], particles.x[i]);
    EXPECT_EQ(points[3 * i + 1], particles.y[i]);
    EXPECT_EQ(points[3 * i + 2], 0.0);
    EXPECT_EQ(velocity[3 * i], particles.vx[i]);
    EXPECT_EQ(velocity[3 * i + 1], particles.vy[i]);
    EXPECT_EQ(velocity[3 * i + 2], 0.0);
  }
  EXPECT_EQ(decode_vtk_binary<std::int64_t>(data_array(xml, "connectivity").second),
            (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(decode_vtk_binary<std::int64_t>(data_array(xml, "offsets").second),
            (std::vector<std::int64_t>{1, 2, 3}));
}

TEST_F(VtpWriterTest, WritesAnEmptyParticleSet) {
  const fs::path file = dir_ / "empty.vtp";
  write_vtp(file, Particles{}, 1.0);
  const std::string xml = read_text(file);
  EXPECT_TRUE(is_well_formed_xml(xml));
  EXPECT_EQ(attribute(xml, "Piece", "NumberOfPoints"), "0");
  EXPECT_TRUE(decode_vtk_binary<double>(data_array(xml, "pressure").second).empty());
}

TEST_F(VtpWriterTest, RejectsArraysOfDifferentLengthsAndLeavesNoFile) {
  Particles particles = three_particles();
  particles.rho.pop_back();
  const fs::path file = dir_ / "bad.vtp";
  EXPECT_THROW(write_vtp(file, particles, 0.0), std::invalid_argument);
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(dir_ / "bad.vtp.tmp"));
}

TEST_F(VtpWriterTest, ThrowsWhenTheDirectoryDoesNotExist) {
  EXPECT_THROW(write_vtp(dir_ / "missing" / "frame.vtp", three_particles(), 0.0),
               std::runtime_error);
}

// ---- PVD --------------------------------------------------------------------------------------

TEST_F(PvdCollectionTest, IsValidFromConstructionAndListsAddedFramesInOrder) {
  const fs::path pvd = dir_ / "run.pvd";
  PvdCollection collection(pvd);
  std::string xml = read_text(pvd);
  EXPECT_TRUE(is_well_formed_xml(xml));
  EXPECT_EQ(xml.find("<DataSet"), std::string::npos);

  collection.add(0.0, "frames/frame_000000.vtp");
  collection.add(0.1, "frames/frame_000001.vtp");
  xml = read_text(pvd);
  EXPECT_TRUE(is_well_formed_xml(xml));
  EXPECT_EQ(attribute(xml, "VTKFile", "type"), "Collection");
  const std::size_t first = xml.find("file=\"frames/frame_000000.vtp\"");
  const std::size_t second = xml.find("file=\"frames/frame_000001.vtp\"");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(second, std::string::npos);
  EXPECT_LT(first, second);
  EXPECT_NE(xml.find("timestep=\"0.1\""), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "run.pvd.tmp"));
}

TEST_F(PvdCollectionTest, EscapesSpecialCharactersInFileNames) {
  const fs::path pvd = dir_ / "run.pvd";
  PvdCollection collection(pvd);
  collection.add(1.0, "a&b\"c.vtp");
  const std::string xml = read_text(pvd);
  EXPECT_TRUE(is_well_formed_xml(xml));
  EXPECT_NE(xml.find("file=\"a&amp;b&quot;c.vtp\""), std::string::npos);
}

// ---- CSV --------------------------------------------------------------------------------------

TEST_F(TimeseriesWriterTest, WritesHeaderThenOneFlushedRowPerAppend) {
  const fs::path csv = dir_ / "timeseries.csv";
  TimeseriesWriter writer(csv, {"time_s", "filled_fraction", "gate,1"});
  writer.append({0.0, 0.0, 1.0e5});
  writer.append({0.1, 1.0 / 3.0, std::numeric_limits<double>::quiet_NaN()});
  writer.append({0.2, 0.5, -std::numeric_limits<double>::quiet_NaN()});

  // Read while the writer is still open: each row must already be in the .partial file, and no
  // timeseries.csv may exist before the run has ended.
  EXPECT_FALSE(fs::exists(csv));
  const auto lines = read_lines(writer.partial_path());
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "time_s,filled_fraction,\"gate,1\"");
  EXPECT_EQ(lines[1], "0,0,100000");
  EXPECT_EQ(lines[2].substr(0, 4), "0.1,");
  EXPECT_EQ(lines[2].substr(lines[2].size() - 4), ",nan");
  EXPECT_EQ(lines[3], "0.2,0.5,nan");

  // Round trip: the printed third of the first column reads back as the same double.
  const std::string value = lines[2].substr(4, lines[2].rfind(',') - 4);
  EXPECT_EQ(std::strtod(value.c_str(), nullptr), 1.0 / 3.0);
}

TEST_F(TimeseriesWriterTest, RejectsRowsOfTheWrongSize) {
  TimeseriesWriter writer(dir_ / "timeseries.csv", {"a", "b"});
  EXPECT_THROW(writer.append({1.0}), std::invalid_argument);
  EXPECT_THROW(writer.append({1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_NO_THROW(writer.append({1.0, 2.0}));
  EXPECT_EQ(read_lines(writer.partial_path()).size(), 2u);
}

TEST_F(TimeseriesWriterTest, FinishRenamesThePartialFileToTheFinalName) {
  const fs::path csv = dir_ / "timeseries.csv";
  TimeseriesWriter writer(csv, {"a", "b"});
  writer.append({1.0, 2.0});
  writer.finish();
  EXPECT_FALSE(fs::exists(writer.partial_path()));
  EXPECT_EQ(read_text(csv), "a,b\n1,2\n");
}

TEST_F(TimeseriesWriterTest, ResumeDropsTheRowsAfterTheCheckpointAndAppends) {
  const fs::path csv = dir_ / "timeseries.csv";
  std::uint64_t at_checkpoint = 0;
  {
    TimeseriesWriter writer(csv, {"a", "b"});
    writer.append({1.0, 2.0});
    writer.sync();
    at_checkpoint = writer.bytes_written();
    writer.append({3.0, 4.0});  // written after the checkpoint, then the run was killed
  }
  TimeseriesWriter resumed = TimeseriesWriter::resume(csv, {"a", "b"}, at_checkpoint);
  EXPECT_EQ(resumed.bytes_written(), at_checkpoint);
  resumed.append({5.0, 6.0});
  resumed.finish();
  EXPECT_EQ(read_text(csv), "a,b\n1,2\n5,6\n");
}

TEST_F(TimeseriesWriterTest, ResumeRefusesAShorterFileOrAnotherHeader) {
  const fs::path csv = dir_ / "timeseries.csv";
  { TimeseriesWriter writer(csv, {"a", "b"}); }
  EXPECT_THROW(TimeseriesWriter::resume(csv, {"a", "b"}, 1000), OutputError);
  EXPECT_THROW(TimeseriesWriter::resume(csv, {"a", "c"}, 4), OutputError);
  EXPECT_THROW(TimeseriesWriter::resume(dir_ / "none.csv", {"a"}, 2), OutputError);
}

TEST_F(TimeseriesWriterTest, RejectsNoColumnsAndUnwritablePaths) {
  EXPECT_THROW(TimeseriesWriter(dir_ / "a.csv", {}), std::invalid_argument);
  EXPECT_THROW(TimeseriesWriter(dir_ / "missing" / "a.csv", {"t"}), std::runtime_error);
}

// ---- summary JSON -----------------------------------------------------------------------------

TEST_F(SummaryWriterTest, WritesAllKeysAndMergesExtra) {
  RunSummary summary;
  summary.status = RunStatus::filled;
  summary.fill_time_s = 12.5;
  summary.fill_milestones = {{0.5, 3.0}, {0.9, 9.0}, {0.95, 10.5}, {0.99, 12.5}};
  summary.steps = 123456;
  summary.particles_max = 20000;
  summary.wall_s = 42.0;
  summary.dt_s = 1e-5;
  summary.sound_speed_m_s = 15.0;
  summary.max_density_variation = 0.008;
  summary.gates = {{"left", 2.0e5}, {"right", 1.5e5}};
  summary.extra = {{"case", "plate.toml"}, {"threads", 8}};

  const fs::path file = dir_ / "summary.json";
  write_summary_json(file, summary);
  EXPECT_FALSE(fs::exists(dir_ / "summary.json.tmp"));
  const auto json = nlohmann::json::parse(read_text(file));

  for (const char* key : {"status", "fill_time_s", "time_to_fraction_s", "steps", "particles_max",
                          "wall_s", "dt_s", "sound_speed_m_s", "max_density_variation", "gates",
                          "message", "case", "threads"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["status"], "filled");
  EXPECT_EQ(json["fill_time_s"], 12.5);
  EXPECT_EQ(json["time_to_fraction_s"]["0.5"], 3.0);
  EXPECT_EQ(json["time_to_fraction_s"]["0.9"], 9.0);
  EXPECT_EQ(json["time_to_fraction_s"]["0.95"], 10.5);
  EXPECT_EQ(json["time_to_fraction_s"]["0.99"], 12.5);
  EXPECT_EQ(json["steps"], 123456);
  EXPECT_EQ(json["particles_max"], 20000);
  EXPECT_EQ(json["dt_s"], 1e-5);
  EXPECT_EQ(json["gates"]["left"]["max_pressure_Pa"], 2.0e5);
  EXPECT_EQ(json["gates"]["right"]["max_pressure_Pa"], 1.5e5);
  EXPECT_EQ(json["message"], "");
  EXPECT_EQ(json["case"], "plate.toml");
  EXPECT_EQ(json["threads"], 8);
}

TEST_F(SummaryWriterTest, AbsentFillTimeAndNaNBecomeNull) {
  RunSummary summary;
  summary.status = RunStatus::diverged;
  summary.fill_milestones = {{0.5, 3.0}};
  summary.max_density_variation = std::numeric_limits<double>::quiet_NaN();
  summary.message = "density variation above 10% at step 100";
  write_summary_json(dir_ / "summary.json", summary);
  const auto json = nlohmann::json::parse(read_text(dir_ / "summary.json"));
  EXPECT_TRUE(json["fill_time_s"].is_null());
  EXPECT_TRUE(json["max_density_variation"].is_null());
  EXPECT_EQ(json["time_to_fraction_s"].size(), 1u);
  EXPECT_TRUE(json["gates"].is_object());
  EXPECT_TRUE(json["gates"].empty());
  EXPECT_EQ(json["message"], summary.message);
}

TEST_F(SummaryWriterTest, RejectsExtraThatIsNotAnObjectOrShadowsAKey) {
  RunSummary summary;
  summary.status = RunStatus::end_time;
  summary.extra = nlohmann::json::array({1, 2});
  EXPECT_THROW(write_summary_json(dir_ / "a.json", summary), std::invalid_argument);
  summary.extra = {{"status", "filled"}};
  EXPECT_THROW(write_summary_json(dir_ / "a.json", summary), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_ / "a.json"));
}

// ---- progress ---------------------------------------------------------------------------------

TEST(ProgressReporterTest, LogsOneLinePerIntervalWhenNotATerminal) {
  std::FILE* stream = std::tmpfile();
  ASSERT_NE(stream, nullptr);
  EXPECT_FALSE(stream_is_terminal(stream));
  {
    ProgressReporter progress(stream, 1.0, 0.1, false);
    for (int step = 0; step <= 100; ++step) {  // t = 0, 0.01, ..., 1.0: ten multiples of 0.1
      progress.update(step * 0.01, step * 0.005, step * 0.1);
    }
    progress.finish("filled at t=1.0000 s");
  }
  const std::string text = read_stream(stream);
  std::fclose(stream);

  EXPECT_EQ(count_of(text, '\n'), 11u) << text;
  EXPECT_EQ(count_of(text, '\r'), 0u);
  // Over t = 0 to 0.1: 5 % filled in 0.1 s (+50 %/s), 1 s of wall time for 0.1 s, 0.9 s to go.
  EXPECT_EQ(text.rfind("t=0.1000 s  filled=5.0%  +50%/s  elapsed 1.0 s  end_time in 9.0 s\n", 0), 0u) << text;
  EXPECT_NE(text.find("t=1.0000 s  filled=50.0%"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 21), "filled at t=1.0000 s\n");
}

TEST(ProgressReporterTest, LogsOnceWhenSeveralIntervalsPassInOneUpdate) {
  std::FILE* stream = std::tmpfile();
  ASSERT_NE(stream, nullptr);
  ProgressReporter progress(stream, 1.0, 0.1, false);
  progress.update(0.35, 0.1, 1.0);
  progress.update(0.36, 0.1, 1.1);
  progress.update(0.41, 0.1, 1.2);
  const std::string text = read_stream(stream);
  std::fclose(stream);
  EXPECT_EQ(count_of(text, '\n'), 2u) << text;
  // The first line has one sample, so no rate yet.
  EXPECT_EQ(text.substr(0, text.find('\n')), "t=0.3500 s  filled=10.0%  --%/s  elapsed 1.0 s  end_time in --");
}

// The lines of a log written by `progress`, one string each.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Case 1 by the Darcy solver near its end: the filled fraction rises and then falls as the vents drain
// faster than the gate feeds. The line shows the recent rate, which turns negative; the whole run's average
// (+10 %/s at the end) would not.
TEST(ProgressReporterTest, TheFillRateIsRecentAndGoesNegativeWhileTheVentsDrain) {
  std::FILE* stream = std::tmpfile();
  ASSERT_NE(stream, nullptr);
  ProgressReporter progress(stream, 8.0, 0.02, false);
  for (int k = 0; k <= 200; ++k) {  // t = 0 to 4 s, every 0.02 s
    const double filled = k <= 150 ? 0.003 * k : 0.45 - 0.001 * (k - 150);  // +15 %/s, then -5 %/s
    progress.update(0.02 * k, filled, 0.01 * k);
  }
  const std::vector<std::string> lines = lines_of(read_stream(stream));
  std::fclose(stream);
  ASSERT_EQ(lines.size(), 200u);
  EXPECT_NE(lines[99].find("t=2.0000 s  filled=30.0%  +15%/s  "), std::string::npos) << lines[99];
  EXPECT_NE(lines[199].find("t=4.0000 s  filled=40.0%  -5.0%/s  "), std::string::npos) << lines[199];
}

// A run that slows down tenfold (the WCSPH step shrinking, say): the time to end_time follows the recent
// pace, not the whole run's.
TEST(ProgressReporterTest, TheTimeToEndTimeIsAtTheRecentWallPace) {
  std::FILE* stream = std::tmpfile();
  ASSERT_NE(stream, nullptr);
  ProgressReporter progress(stream, 1.0, 0.1, false);
  for (int k = 0; k <= 50; ++k) {  // t = 0 to 0.5 s: 10 wall s per simulated s, then 100 from t = 0.4 s
    const double wall = k <= 40 ? 0.1 * k : 4.0 + 1.0 * (k - 40);
    progress.update(0.01 * k, 0.2, wall);
  }
  const std::vector<std::string> lines = lines_of(read_stream(stream));
  std::fclose(stream);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[3], "t=0.4000 s  filled=20.0%  +0.0%/s  elapsed 4.0 s  end_time in 6.0 s");
  // 100 wall s per simulated s over the last 0.1 s, 0.5 s to go; the whole run's 28 s per s would say 14 s.
  EXPECT_EQ(lines[4], "t=0.5000 s  filled=20.0%  +0.0%/s  elapsed 14 s  end_time in 50 s");
}

// The widest line of a usual run: a signed rate with a decimal and a five-character time to end_time.
TEST(ProgressReporterTest, TheTerminalLineShowsTheFillRateAndFitsIn80Columns) {
  std::FILE* stream = std::tmpfile();
  ASSERT_NE(stream, nullptr);
  ProgressReporter progress(stream, 8.0, 0.02, true);
  for (int k = 0; k <= 100; ++k) progress.update(0.02 * k, 0.5 - 0.00024 * k, 1.25 * k);  // -1.2 %/s; 62.5 wall s/s
  progress.finish("end_time reached");
  const std::string text = read_stream(stream);
  std::fclose(stream);
  const std::string last = text.substr(text.rfind('\r') + 1, text.find('\n') - text.rfind('\r') - 1);
  EXPECT_EQ(last, "[#####---------------] 2.0000/8.0000 s  47.6% filled -1.2%/s  end_time in 6m15s");
  EXPECT_LT(last.size(), 80u);
}

TEST(ProgressReporterTest, RedrawsOneLineAtMostFiveTimesASecondOnATerminal) {
  std::FILE* stream = std::tmpfile();
  ASSERT_NE(stream, nullptr);
  ProgressReporter progress(stream, 1.0, 0.1, true);
  for (int step = 0; step <= 100; ++step) progress.update(step * 0.01, 0.5, step * 0.01);  // 1 s wall
  progress.finish("end_time reached");
  const std::string text = read_stream(stream);
  std::fclose(stream);

  const std::size_t redraws = count_of(text, '\r');
  EXPECT_GE(redraws, 5u) << text;
  EXPECT_LE(redraws, 7u) << text;  // ~5 in the second, plus the first draw and the final one
  EXPECT_EQ(count_of(text, '\n'), 2u);  // the ended progress line, then the status line
  EXPECT_NE(text.find("1.0000/1.0000 s"), std::string::npos);
  EXPECT_NE(text.find("50.0% filled"), std::string::npos);
  EXPECT_NE(text.find("[####################]"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 17), "end_time reached\n");
}

TEST(ProgressReporterTest, RejectsNonPositiveTimes) {
  EXPECT_THROW(ProgressReporter(stdout, 0.0, 0.1, false), std::invalid_argument);
  EXPECT_THROW(ProgressReporter(stdout, 1.0, 0.0, false), std::invalid_argument);
}
