// The output directory (issue 5): another case's results are never overwritten without --overwrite,
// nor files that are not lcmsph's; an unfinished run points to --resume; a directory that cannot be
// created or a disk that fills up stops the run with exit status 4 and no file that reads as a result.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using lcmsph_cli_test::read_text;
using lcmsph_cli_test::run_lcmsph;
using lcmsph_cli_test::shell_quoted;
using lcmsph_cli_test::TempDir;

const std::string kCase = std::string(LCMSPH_EXAMPLES) + "/darcy/case1_single_gate.toml";

lcmsph_cli_test::CommandResult short_run(const fs::path& out, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> arguments = {"run", kCase, "--out", out.string(), "--set", "simulation.end_time=0.2"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return run_lcmsph(arguments);
}

TEST(OutputDirectory, SameCaseIsRerunAnotherCaseIsRefusedUnlessOverwrite) {
  TempDir tmp;
  const fs::path out = tmp.path() / "run";
  ASSERT_EQ(short_run(out).exit_code, 0);
  const std::string first = read_text(out / "timeseries.csv");
  const auto again = short_run(out);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(read_text(out / "timeseries.csv"), first);

  const auto other = short_run(out, {"--set", "resin.viscosity=0.2"});
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("another case"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("--overwrite"), std::string::npos) << other.output;
  EXPECT_EQ(read_text(out / "timeseries.csv"), first) << "the refused run touched the old results";

  const auto replaced = short_run(out, {"--set", "resin.viscosity=0.2", "--overwrite"});
  EXPECT_EQ(replaced.exit_code, 0) << replaced.output;
  EXPECT_NE(read_text(out / "timeseries.csv"), first);
  EXPECT_NE(read_text(out / "case.toml").find("0.2"), std::string::npos);
}

// sensors.csv, dry_spots.csv and geometry.json are lcmsph's own files too: a rerun of a case with
// sensors into its own results is not refused as foreign, and --overwrite removes what the new case
// does not write.
TEST(OutputDirectory, SensorsAndGeometryFilesAreTheRunsOwn) {
  TempDir tmp;
  const fs::path with_sensor = tmp.path() / "case1_sensor.toml", out = tmp.path() / "run";
  std::ofstream(with_sensor) << read_text(kCase) << "\n[[sensor]]\nname = \"mid\"\nat = [0.04, 0.02]\n";
  const std::vector<std::string> run = {"run", with_sensor.string(), "--out", out.string(), "--set",
                                        "simulation.end_time=0.2"};
  ASSERT_EQ(run_lcmsph(run).exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "sensors.csv"));
  ASSERT_TRUE(fs::exists(out / "geometry.json"));
  const auto again = run_lcmsph(run);
  EXPECT_EQ(again.exit_code, 0) << again.output;

  const auto replaced = short_run(out, {"--overwrite"});
  EXPECT_EQ(replaced.exit_code, 0) << replaced.output;
  EXPECT_FALSE(fs::exists(out / "sensors.csv")) << "--overwrite left the old case's sensors.csv";
  EXPECT_EQ(read_text(out / "geometry.json").find("\"mid\""), std::string::npos) << "geometry.json of the old case";
}

TEST(OutputDirectory, ForeignFilesAreRefusedAndKeptWithOverwrite) {
  TempDir tmp;
  const fs::path out = tmp.path() / "mine";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "my notes\n";
  const auto refused = short_run(out);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("not empty"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(out / "case.toml"));

  const auto forced = short_run(out, {"--overwrite"});
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(read_text(out / "notes.txt"), "my notes\n");
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

TEST(OutputDirectory, AnUnfinishedRunPointsToResume) {
  TempDir tmp;
  const fs::path out = tmp.path() / "run";
  const std::vector<std::string> checkpointed = {"--set", "output.checkpoint_interval=0.05"};
  ASSERT_EQ(short_run(out, checkpointed).exit_code, 0);
  fs::remove(out / "summary.json");  // as if killed before its end
  const auto again = short_run(out, checkpointed);
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_NE(again.output.find("unfinished run"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("lcmsph run --resume"), std::string::npos) << again.output;
}

TEST(OutputDirectory, ResumeRefusesWhatItCannotContinue) {
  TempDir tmp;
  const fs::path out = tmp.path() / "run";
  ASSERT_EQ(short_run(out).exit_code, 0);
  const auto ended = run_lcmsph({"run", "--resume", out.string()});
  EXPECT_EQ(ended.exit_code, 2);
  EXPECT_NE(ended.output.find("nothing to resume"), std::string::npos) << ended.output;
  const auto missing = run_lcmsph({"run", "--resume", (tmp.path() / "none").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("no such directory"), std::string::npos) << missing.output;
  const auto both = run_lcmsph({"run", kCase, "--resume", out.string()});
  EXPECT_EQ(both.exit_code, 2);
  fs::remove(out / "summary.json");  // killed before its end, and before any checkpoint
  const auto none = run_lcmsph({"run", "--resume", out.string()});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.output.find("no sound checkpoint"), std::string::npos) << none.output;
}

// Two runs never write into one directory at once: the second is refused while the first holds the
// directory's lock (here: a whole case 1, stopped by SIGTERM once the second has been refused).
TEST(OutputDirectory, ASecondRunIntoABusyDirectoryIsRefused) {
  TempDir tmp;
  const std::string out = shell_quoted((tmp.path() / "run").string());  // case.toml there: the lock is held
  const std::string binary = shell_quoted(LCMSPH_BINARY), case_file = shell_quoted(kCase);
  const auto r = lcmsph_cli_test::run_shell(binary + " run " + case_file + " --out " + out + " >/dev/null 2>&1 & first=$!; "
                                            "while [ ! -e " + out + "/case.toml ]; do sleep 0.02; done; " + binary + " run " + case_file + " --out " + out +
                                            "; second=$?; " + binary + " run --resume " + out + "; resume=$?; "
                                            "kill -TERM $first; wait $first; echo \"second=$second resume=$resume\"");
  EXPECT_NE(r.output.find("another lcmsph run is writing there"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("second=2 resume=2"), std::string::npos) << r.output;
}

TEST(OutputDirectory, AnUncreatableDirectoryExitsFour) {
  const auto r = run_lcmsph({"run", kCase, "--out", "/proc/lcmsph_no_such/out", "--set", "simulation.end_time=0.2"});
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("cannot create directory"), std::string::npos) << r.output;
}

// A full disk, made by a file-size limit (ulimit -f, in 512-byte blocks for /bin/sh): the first
// snapshot cannot be written. Exit 4, a message naming the file, and no timeseries.csv or
// summary.json that could be read as a result.
TEST(OutputDirectory, AFullDiskExitsFourAndLeavesNoResult) {
  TempDir tmp;
  const fs::path full = tmp.path() / "full";
  const auto limited = lcmsph_cli_test::run_shell("ulimit -f 40; exec " + shell_quoted(LCMSPH_BINARY) + " run " +
                                                  shell_quoted(kCase) + " --out " + shell_quoted(full.string()) +
                                                  " --set simulation.end_time=0.2");
  EXPECT_EQ(limited.exit_code, 4) << limited.output;
  EXPECT_NE(limited.output.find("File too large"), std::string::npos) << limited.output;
  EXPECT_FALSE(fs::exists(full / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(full / "summary.json"));
  for (const auto& entry : fs::recursive_directory_iterator(full))
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
}

}  // namespace
