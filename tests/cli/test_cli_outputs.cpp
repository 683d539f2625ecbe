// Command-line tests: the real binary on shipped case files, and the output directory contract of
// issue 2 (timeseries.csv, summary.json, case.toml, particles.pvd + particles/*.vtp, exit codes).
// Runs are kept to a few seconds each; no accuracy is asserted here (see tests/validation).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "case/case_loader.hpp"
#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using lcmsph_cli_test::CommandResult;
using lcmsph_cli_test::Csv;
using lcmsph_cli_test::read_csv;
using lcmsph_cli_test::read_text;
using lcmsph_cli_test::run_lcmsph;
using lcmsph_cli_test::split_lines;
using lcmsph_cli_test::TempDir;

const std::string kStripShort = std::string(LCMSPH_TEST_DATA) + "/strip_short.toml";
constexpr double kEndTime = 0.02;         // s, the --set below
constexpr double kOutputInterval = 0.01;  // s, simulation.output_interval of strip_short.toml

// The .vtp files a .pvd collection lists, as written (relative to the .pvd's directory).
std::vector<std::string> pvd_frames(const fs::path& pvd) {
  const std::string text = read_text(pvd);
  const std::regex dataset(R"re(<DataSet[^>]*\bfile="([^"]+)")re");
  std::vector<std::string> files;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset); it != std::sregex_iterator(); ++it) {
    files.push_back((*it)[1].str());
  }
  return files;
}

// One run of the 3 cm strip, shared by the tests of the contract below.
struct ContractRun {
  TempDir tmp;
  fs::path out;
  CommandResult result;
};

std::unique_ptr<ContractRun> run_strip_short(const std::vector<std::string>& extra_sets) {
  auto run = std::make_unique<ContractRun>();
  run->out = run->tmp.path() / "out";
  // One thread: a few hundred particles run faster on one than on two, and ctest -j then does not
  // oversubscribe the cores (spinning OpenMP threads slowed these runs thirtyfold).
  std::vector<std::string> args = {"run",   kStripShort, "--out", run->out.string(), "--threads", "1",
                                   "--set", "simulation.end_time=" + std::to_string(kEndTime)};
  for (const std::string& set : extra_sets) args.insert(args.end(), {"--set", set});
  run->result = run_lcmsph(args);
  return run;
}

TEST(Cli, CheckPrintsDerivedNumbers) {
  const CommandResult r = run_lcmsph(std::string("check ") + LCMSPH_EXAMPLES + "/validation/strip_1d_u01.toml");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("sound speed"), std::string::npos) << r.output;
}

// A pressure gate round a circle hole, for the Darcy solver: check names the solver and the gate's
// pressure (not a velocity), and gives the 1D fill estimate, not a lower bound.
TEST(Cli, CheckPrintsTheSolverAndTheGatePressure) {
  const CommandResult r = run_lcmsph({"check", std::string(LCMSPH_TEST_DATA) + "/darcy_port.toml"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* text : {"solver             darcy", "gate 'inject'", "pressure 1e+05 Pa",
                           "round circle hole 'port'", "fill time          about", "an estimate"}) {
    EXPECT_NE(r.output.find(text), std::string::npos) << "no '" << text << "' in:\n" << r.output;
  }
  const auto gate_line = r.output.find("gate 'inject'");
  ASSERT_NE(gate_line, std::string::npos);
  const std::string gate = r.output.substr(gate_line, r.output.find('\n', gate_line) - gate_line);
  EXPECT_EQ(gate.find("velocity"), std::string::npos) << gate;
  EXPECT_EQ(r.output.find("nan"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("inf"), std::string::npos) << r.output;
  // The weakly compressible strip says which solver it is too.
  const CommandResult strip = run_lcmsph({"check", kStripShort});
  EXPECT_NE(strip.output.find("solver             wcsph"), std::string::npos) << strip.output;
  EXPECT_NE(strip.output.find("velocity 0.1 m/s"), std::string::npos) << strip.output;
}

TEST(Cli, ShippedExamplesAreValid) {
  for (const char* name : {"strip_1d_u005.toml", "strip_1d_u01.toml"}) {
    const CommandResult r = run_lcmsph({"check", std::string(LCMSPH_EXAMPLES) + "/validation/" + name});
    EXPECT_EQ(r.exit_code, 0) << name << "\n" << r.output;
  }
}

// ---- a run that reaches its end time -------------------------------------------------------------

class OutputContract : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { run_ = run_strip_short({"output.snapshots=true"}).release(); }
  static void TearDownTestSuite() {
    delete run_;
    run_ = nullptr;
  }
  static const fs::path& out() { return run_->out; }
  static ContractRun* run_;
};
ContractRun* OutputContract::run_ = nullptr;

TEST_F(OutputContract, ExitsZeroAndWritesEveryFile) {
  EXPECT_EQ(run_->result.exit_code, 0) << run_->result.output;
  for (const char* file : {"timeseries.csv", "summary.json", "case.toml", "particles.pvd", "fill_time.csv"}) {
    EXPECT_TRUE(fs::is_regular_file(out() / file)) << file << " missing in " << out();
  }
  EXPECT_TRUE(fs::is_directory(out() / "particles"));
}

// fill_time.csv: one row per cavity node; the share of nodes wetted by the end agrees with the filled
// fraction within one column of nodes (the strip is 30 columns long), and no node is wetted after the end.
TEST_F(OutputContract, FillTimeMapAgreesWithTheFilledFraction) {
  const Csv map = read_csv(out() / "fill_time.csv");
  ASSERT_EQ(map.header, (std::vector<std::string>{"x_m", "y_m", "fill_time_s"}));
  const Csv series = read_csv(out() / "timeseries.csv");
  const double filled = series.rows.back()[series.column("filled_fraction")];
  std::size_t wetted = 0;
  for (const auto& row : map.rows) {
    if (std::isnan(row[2])) continue;
    ++wetted;
    EXPECT_GE(row[2], 0.0);
    EXPECT_LE(row[2], kEndTime + 1e-9);
  }
  ASSERT_FALSE(map.rows.empty());
  const double fraction = static_cast<double>(wetted) / static_cast<double>(map.rows.size());
  EXPECT_NEAR(fraction, filled, 1.0 / 30.0) << wetted << " of " << map.rows.size() << " nodes";
}

TEST_F(OutputContract, TimeseriesHasTheDocumentedColumns) {
  const Csv csv = read_csv(out() / "timeseries.csv");
  ASSERT_FALSE(csv.header.empty());
  EXPECT_EQ(csv.header.front(), "time_s");
  for (const char* name : {"time_s", "filled_fraction", "filled_fraction_mean", "front_xmin_m", "front_xmax_m", "front_ymin_m",
                           "front_ymax_m", "max_density_variation", "p_inlet_Pa"}) {
    EXPECT_NE(csv.column(name), csv.header.size()) << "no column " << name;
  }
  // Wall-clock figures belong in summary.json, so that identical runs give identical series.
  for (const std::string& name : csv.header) {
    EXPECT_EQ(name.find("wall"), std::string::npos) << "wall-clock column " << name;
  }
}

// run_simulation samples once at t = 0, then at the first step at or past each multiple of the output
// interval; the step that ends the run is sampled too, and when it is also the step that passes the
// last multiple (end_time a multiple of the interval, as here) that is one row, not two. So end_time
// 0.02 s at 0.01 s gives rows at 0, 0.01 and 0.02 s (each within one time step past the mark).
TEST_F(OutputContract, TimeseriesHasOneRowPerOutputInterval) {
  const Csv csv = read_csv(out() / "timeseries.csv");
  ASSERT_EQ(csv.rows.size(), 3u) << read_text(out() / "timeseries.csv");
  const std::size_t time = csv.column("time_s");
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    ASSERT_EQ(csv.rows[k].size(), csv.header.size()) << "row " << k;
    const double mark = static_cast<double>(k) * kOutputInterval;
    EXPECT_GE(csv.rows[k][time], mark - 1e-9) << "row " << k;
    EXPECT_LT(csv.rows[k][time], mark + 1e-3) << "row " << k;  // dt is microseconds
  }
  EXPECT_EQ(csv.rows.front()[time], 0.0);
  EXPECT_GE(csv.rows.back()[time], kEndTime - 1e-12);
  // Resin has come in by the end, and the gate reports a finite pressure.
  EXPECT_GT(csv.rows.back()[csv.column("filled_fraction")], 0.0);
  EXPECT_TRUE(std::isfinite(csv.rows.back()[csv.column("p_inlet_Pa")]));
}

TEST_F(OutputContract, SummaryHasTheDocumentedKeys) {
  const nlohmann::json s = nlohmann::json::parse(read_text(out() / "summary.json"));
  EXPECT_EQ(s.at("status"), "end_time");
  EXPECT_TRUE(s.at("fill_time_s").is_null());
  ASSERT_TRUE(s.at("steps").is_number_integer());
  EXPECT_GT(s.at("steps").get<long long>(), 0);
  ASSERT_TRUE(s.at("particles_max").is_number_integer());
  EXPECT_GT(s.at("particles_max").get<long long>(), 0);
  ASSERT_TRUE(s.at("wall_s").is_number());
  EXPECT_GE(s.at("wall_s").get<double>(), 0.0);
  ASSERT_TRUE(s.at("dt_s").is_number());
  EXPECT_GT(s.at("dt_s").get<double>(), 0.0);
  ASSERT_TRUE(s.at("sound_speed_m_s").is_number());
  EXPECT_GT(s.at("sound_speed_m_s").get<double>(), 0.0);
  ASSERT_TRUE(s.at("max_density_variation").is_number());
  EXPECT_GE(s.at("max_density_variation").get<double>(), 0.0);
  ASSERT_TRUE(s.at("gates").at("inlet").at("max_pressure_Pa").is_number());
  EXPECT_TRUE(s.at("time_to_fraction_s").is_object());
}

TEST_F(OutputContract, CaseTomlIsTheCaseAsRunAndChecksClean) {
  const fs::path case_toml = out() / "case.toml";
  ASSERT_TRUE(fs::is_regular_file(case_toml));
  const CommandResult r = run_lcmsph({"check", case_toml.string()});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // The overrides are applied in it.
  const lcmsph::Case as_run = lcmsph::load_case(case_toml.string());
  EXPECT_EQ(as_run.simulation.end_time, kEndTime);
  EXPECT_TRUE(as_run.output.snapshots);
  EXPECT_EQ(as_run.mold.outline.points.size(), 4u);
}

TEST_F(OutputContract, PvdListsSnapshotsThatExist) {
  const std::vector<std::string> frames = pvd_frames(out() / "particles.pvd");
  ASSERT_GE(frames.size(), 2u) << read_text(out() / "particles.pvd");  // t = 0 and the end at least
  for (const std::string& frame : frames) {
    EXPECT_TRUE(frame.starts_with("particles/") && frame.ends_with(".vtp")) << frame;
    const fs::path vtp = out() / frame;
    ASSERT_TRUE(fs::is_regular_file(vtp)) << vtp;
    const std::string text = read_text(vtp);
    for (const char* array : {"Points", "velocity", "pressure", "density", "kind"}) {
      EXPECT_NE(text.find(std::string("Name=\"") + array + "\""), std::string::npos) << array << " in " << vtp;
    }
  }
}

TEST_F(OutputContract, IdenticalRunsGiveIdenticalSeries) {
  const std::unique_ptr<ContractRun> again = run_strip_short({"output.snapshots=true"});
  ASSERT_EQ(again->result.exit_code, 0) << again->result.output;
  EXPECT_EQ(read_text(again->out / "timeseries.csv"), read_text(out() / "timeseries.csv"));
}

// ---- a run that diverges ------------------------------------------------------------------------

// A sound speed of 5 m/s, far below what eq. (14) asks for, lets the density run away.
TEST(DivergedRun, ExitsThreeWithTheReasonAndTheLastGoodState) {
  const std::unique_ptr<ContractRun> run = run_strip_short({"sph.sound_speed=5"});
  EXPECT_EQ(run->result.exit_code, 3) << run->result.output;
  const nlohmann::json s = nlohmann::json::parse(read_text(run->out / "summary.json"));
  EXPECT_EQ(s.at("status"), "diverged");
  ASSERT_TRUE(s.at("message").is_string());
  const std::string message = s.at("message").get<std::string>();
  EXPECT_FALSE(message.empty());
  EXPECT_NE(message.find("sph.sound_speed"), std::string::npos) << message;
  EXPECT_TRUE(s.at("fill_time_s").is_null());
  // The last good state is saved: the collection's last frame exists.
  const std::vector<std::string> frames = pvd_frames(run->out / "particles.pvd");
  ASSERT_FALSE(frames.empty());
  EXPECT_TRUE(fs::is_regular_file(run->out / frames.back())) << frames.back();
  EXPECT_TRUE(fs::is_regular_file(run->out / "case.toml"));
  EXPECT_TRUE(fs::is_regular_file(run->out / "timeseries.csv"));
}

}  // namespace
