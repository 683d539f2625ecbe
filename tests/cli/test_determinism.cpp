// Determinism (issue 5): the same case gives the same outputs bit for bit, run again and on another
// thread count. Every parallel loop of both solvers writes per particle (or per row), the neighbour
// lists are sorted per particle, the reductions are maxima or sequential sums, and the Darcy solver's
// two concurrent solves each run one sequential CG: nothing depends on how the work is split.
// Checked on the real binary: timeseries.csv and fill_time.csv byte for byte, summary.json without its
// wall-clock entries.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "solvers/linear_solver.hpp"

namespace {

namespace fs = std::filesystem;
using lcmsph_cli_test::read_text;
using lcmsph_cli_test::run_lcmsph;
using lcmsph_cli_test::TempDir;

nlohmann::json summary_without_clock(const fs::path& dir) {
  nlohmann::json s = nlohmann::json::parse(read_text(dir / "summary.json"));
  for (const char* key : {"wall_s", "particle_steps_per_s", "peak_rss_bytes", "phase_wall_s", "threads"}) s.erase(key);
  return s;
}

void expect_identical_runs(const std::string& case_file, const std::string& end_time,
                           const std::vector<std::string>& sets = {}) {
  TempDir tmp;
  const fs::path first = tmp.path() / "first", again = tmp.path() / "again", one = tmp.path() / "one_thread";
  for (const auto& [dir, threads] : {std::pair{first, "2"}, std::pair{again, "2"}, std::pair{one, "1"}}) {
    std::vector<std::string> args = {"run", case_file, "--out", dir.string(), "--threads", threads, "--set",
                                     "simulation.end_time=" + end_time};
    for (const std::string& set : sets) {
      args.push_back("--set");
      args.push_back(set);
    }
    const auto r = run_lcmsph(args);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  for (const char* file : {"timeseries.csv", "fill_time.csv"}) {
    const std::string reference = read_text(first / file);
    ASSERT_FALSE(reference.empty()) << file;
    EXPECT_EQ(read_text(again / file), reference) << file << " differs between two identical runs";
    EXPECT_EQ(read_text(one / file), reference) << file << " differs between 2 threads and 1";
  }
  EXPECT_EQ(summary_without_clock(again), summary_without_clock(first));
  EXPECT_EQ(summary_without_clock(one), summary_without_clock(first));
}

TEST(Determinism, DarcyCase1IsBitIdenticalAcrossRunsAndThreadCounts) {
  expect_identical_runs(std::string(LCMSPH_EXAMPLES) + "/darcy/case1_single_gate.toml", "1.0");
}

// The fixed-particle Darcy solver on AMG from the start, so that its kept hierarchies are in it too.
TEST(Determinism, DarcyCvCase1IsBitIdenticalAcrossRunsAndThreadCounts) {
  expect_identical_runs(std::string(LCMSPH_EXAMPLES) + "/darcy/case1_single_gate.toml", "2.0",
                        {"simulation.solver=\"darcy_cv\"",
                         std::string("darcy.linear_solver=") + (lcmsph::amg_available() ? "\"amg\"" : "\"cg\"")});
}

TEST(Determinism, WcsphStripIsBitIdenticalAcrossRunsAndThreadCounts) {
  expect_identical_runs(std::string(LCMSPH_TEST_DATA) + "/strip_short.toml", "0.02");
}

}  // namespace
