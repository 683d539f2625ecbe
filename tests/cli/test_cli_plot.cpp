// `lcmsph plot` and `lcmsph compare` (issue 3): the figures of a run and the overlays of several, drawn
// by tools/lcmsph_plot.py with Debian's python3-matplotlib; bad input gives one line and exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_command.hpp"

namespace fs = std::filesystem;
using namespace lcmsph_cli_test;

namespace {

bool is_png(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG" && fs::file_size(file) > 10000;
}

class PlotCommand : public ::testing::Test {
 protected:
  // The single-gate case for 0.1 s (a few thousand steps), with snapshots.
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const CommandResult r = run_lcmsph({"run", std::string(LCMSPH_EXAMPLES) + "/paper/case1_single_gate.toml", "--out",
                                        run().string(), "--threads", "1", "--set", "simulation.end_time=0.1",
                                        "--set", "output.snapshot_interval=0.025"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path run() { return dir_->path() / "run"; }
  static TempDir* dir_;
};
TempDir* PlotCommand::dir_ = nullptr;

TEST_F(PlotCommand, WritesEveryFigureOfARun) {
  const fs::path figures = dir_->path() / "figures";
  const CommandResult r = run_lcmsph({"plot", run().string(), "--out", figures.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"snapshots.png", "wetted_fraction.png", "gate_pressure.png", "fill_time_map.png"})
    EXPECT_TRUE(is_png(figures / name)) << name << "\n" << r.output;
}

TEST_F(PlotCommand, ComparesRuns) {
  const fs::path figures = dir_->path() / "compare";
  const CommandResult r =
      run_lcmsph({"compare", run().string(), run().string(), "--out", figures.string(), "--labels", "a,b"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"gate_pressure_compare.png", "wetted_fraction_compare.png"})
    EXPECT_TRUE(is_png(figures / name)) << name << "\n" << r.output;
  EXPECT_TRUE(fs::is_regular_file(figures / "compare.json"));
}

TEST(PlotCommandErrors, AMissingRunDirectoryIsOneLineAndExitTwo) {
  TempDir dir;
  const CommandResult r = run_lcmsph({"plot", (dir.path() / "no_such_run").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "more than one line:\n" << r.output;
}

TEST(PlotCommandErrors, ADirectoryWithoutResultsIsOneLineAndExitTwo) {
  TempDir dir;
  const CommandResult r = run_lcmsph({"plot", dir.path().string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("timeseries.csv"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "more than one line:\n" << r.output;
}

}  // namespace
