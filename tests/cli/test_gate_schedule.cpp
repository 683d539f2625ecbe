// Gates over time (issue 6): a gate that opens at a time, a velocity ramp, and sequential injection
// (one gate closes and another opens when resin reaches a sensor), through the real binary, against
// the injected volume the schedule implies: with a velocity gate the resin area grows at U(t) w, so
// the 1D front is at the integral of U(t).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using lcmsph_cli_test::Csv;
using lcmsph_cli_test::read_csv;
using lcmsph_cli_test::read_text;
using lcmsph_cli_test::run_lcmsph;
using lcmsph_cli_test::TempDir;

constexpr double kDx = 1e-3, kW = 0.004;  // the strip's spacing and height

// The shipped 1D strip (Darcy solver) with its gate's lines replaced by `gate` and `extra` appended.
fs::path strip_case(const TempDir& dir, const std::string& gate, const std::string& extra) {
  std::string text = read_text(fs::path(LCMSPH_EXAMPLES) / "validation/strip_1d_u01.toml");
  const std::string old_drive = "velocity = 0.1            # m/s, interstitial (the paper's infusion velocity)";
  const auto at = text.find(old_drive);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, old_drive.size(), gate);
  text += extra;
  const fs::path file = dir.path() / "strip.toml";
  std::ofstream(file) << text;
  return file;
}

Csv run(const TempDir& dir, const fs::path& file, const std::string& end_time, const std::string& solver = "darcy",
        const std::string& extra_set = "output.snapshots=false") {
  const fs::path out = dir.path() / "run";
  const auto result = run_lcmsph({"run", file.string(), "--out", out.string(), "--set", "simulation.solver=\"" + solver + "\"",
                                  "--set", "simulation.end_time=" + end_time, "--set", "output.snapshots=false", "--set",
                                  extra_set});
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return read_csv(out / "timeseries.csv");
}

TEST(GateSchedule, DarcyGateOpeningLaterFillsFromThen) {
  TempDir dir;
  const Csv csv = run(dir, strip_case(dir, "velocity = 0.1\nopen_at = 0.3", ""), "1.0");
  const std::size_t t = csv.column("time_s"), q = csv.column("q_inlet_m2_s"), v = csv.column("injected_volume_m2");
  for (const std::vector<double>& row : csv.rows) {
    const double expected = kW * 0.1 * std::max(0.0, row[t] - 0.3);  // U (t - 0.3) w
    EXPECT_NEAR(row[v], expected, kDx * kW + 1e-12) << "t = " << row[t];
    if (row[t] < 0.3 - 1e-9) {
      EXPECT_EQ(row[q], 0.0) << "t = " << row[t];
    }
  }
  EXPECT_NEAR(csv.rows.back()[csv.column("front_xmax_m")], 0.1 * 0.7, 0.01 * 0.07 + kDx);
}

TEST(GateSchedule, DarcyVelocityRampInjectsItsIntegral) {
  TempDir dir;
  // 0 -> 0.1 m/s over 0.4 s, then held: the integral is 0.05 t^2 / 0.4 before, 0.02 + 0.1 (t - 0.4) after.
  const Csv csv = run(dir, strip_case(dir, "velocity = [[0.0, 0.0], [0.4, 0.1]]", ""), "1.0");
  const std::size_t t = csv.column("time_s"), q = csv.column("q_inlet_m2_s"), v = csv.column("injected_volume_m2");
  for (const std::vector<double>& row : csv.rows) {
    const double s = row[t], u = s < 0.4 ? 0.1 * s / 0.4 : 0.1;
    const double integral = s < 0.4 ? 0.05 * s * s / 0.4 : 0.02 + 0.1 * (s - 0.4);
    EXPECT_NEAR(row[v], kW * integral, kDx * kW + 1e-12) << "t = " << s;
    // eps U(t) w, of U set at the start of the last step (at most 0.01 s before: 0.0025 m/s)
    EXPECT_NEAR(row[q], 0.5 * u * kW, 0.5 * 0.0025 * kW) << "t = " << s;
  }
  const double front = csv.rows.back()[csv.column("front_xmax_m")];
  std::printf("[ gate ramp ] front at t = 1 s: %.2f mm (integral of U: 80.00 mm)\n", 1e3 * front);
  EXPECT_NEAR(front, 0.08, 0.01 * 0.08 + kDx);
}

// An 8 x 3 cm plate (case 1's) filled from its left edge until the resin reaches the sensor "mid", then
// from a gate in the middle of its top edge instead.
constexpr const char* kSequential = R"([simulation]
solver = "darcy"
end_time = 0.8
output_interval = 0.02

[resin]
viscosity = 0.1
density = 1400.0

[preform]
porosity = 0.5
permeability = 1e-9

[capillary]
pressure = "off"

[sph]
spacing = 1e-3

[mold]
outline = [[0.0, 0.0], [0.08, 0.0], [0.08, 0.03], [0.0, 0.03]]

[[gate]]
name = "left"
from = [0.0, 0.0]
to = [0.0, 0.03]
velocity = 0.05
close_when = "mid"

[[gate]]
name = "top"
from = [0.04, 0.03]
to = [0.06, 0.03]
velocity = 0.05
open_when = "mid"

[[vent]]
name = "right"
from = [0.08, 0.0]
to = [0.08, 0.03]

[[sensor]]
name = "mid"
at = [0.02, 0.015]

[output]
snapshots = false
)";

TEST(GateSchedule, SequentialInjectionSwitchesGatesWhenTheSensorIsReached) {
  TempDir dir;
  const fs::path file = dir.path() / "sequential.toml";
  std::ofstream(file) << kSequential;
  const fs::path out = dir.path() / "run";
  const auto result = run_lcmsph({"run", file.string(), "--out", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Csv csv = read_csv(out / "timeseries.csv");
  const nlohmann::json summary = nlohmann::json::parse(read_text(out / "summary.json"));
  const double wet = summary.at("sensors").at("mid").at("first_wet_s").get<double>();
  std::printf("[ sequential ] sensor 'mid' wet at %.4f s (1D front U t: 0.4 s)\n", wet);
  EXPECT_NEAR(wet, 0.4, 0.02 * 0.4 + 0.5 * kDx / 0.05);
  const double left = 0.05 * 0.03, top = 0.05 * 0.02;  // U w of each gate
  const std::size_t t = csv.column("time_s"), q_left = csv.column("q_left_m2_s"), q_top = csv.column("q_top_m2_s");
  const std::size_t v = csv.column("injected_volume_m2");
  int before = 0, after = 0;
  for (const std::vector<double>& row : csv.rows) {
    if (row[t] < wet - 1e-9) {
      EXPECT_EQ(row[q_top], 0.0) << "t = " << row[t];
      EXPECT_NEAR(row[q_left], 0.5 * left, 1e-12) << "t = " << row[t];
      EXPECT_NEAR(row[v], left * row[t], kDx * 0.03 + 1e-12) << "t = " << row[t];
      ++before;
    } else if (row[t] > wet + 0.05) {
      EXPECT_EQ(row[q_left], 0.0) << "t = " << row[t];
      EXPECT_NEAR(row[q_top], 0.5 * top, 1e-12) << "t = " << row[t];
      // The left gate's until the switch, then the top gate's (within a row of each and a step).
      EXPECT_NEAR(row[v], left * wet + top * (row[t] - wet), kDx * 0.05 + 0.02 * left) << "t = " << row[t];
      ++after;
    }
  }
  EXPECT_GT(before, 10);
  EXPECT_GT(after, 10);
}

TEST(GateSchedule, WcsphVelocityRampAndOpening) {
  TempDir dir;
  std::string text = read_text(fs::path(LCMSPH_TEST_DATA) / "strip_short.toml");
  const std::string old_drive = "velocity = 0.1            # m/s, interstitial (the paper's infusion velocity)";
  const auto at = text.find(old_drive);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, old_drive.size(), "velocity = [[0.0, 0.05], [0.02, 0.1]]\nopen_at = 0.005");
  const fs::path file = dir.path() / "short.toml";
  std::ofstream(file) << text;
  const Csv csv = run(dir, file, "0.04", "wcsph");
  const std::size_t t = csv.column("time_s"), q = csv.column("q_inlet_m2_s"), v = csv.column("injected_volume_m2");
  for (const std::vector<double>& row : csv.rows) {
    const double s = row[t];
    const double u = s < 0.005 ? 0.0 : s < 0.02 ? 0.05 + 0.05 * s / 0.02 : 0.1;
    // The integral of U from 0.005 s.
    auto integral = [](double a) { return a < 0.02 ? 0.05 * a + 1.25 * a * a : 0.05 * 0.02 + 1.25 * 0.02 * 0.02 + 0.1 * (a - 0.02); };
    const double injected = s < 0.005 ? 0.0 : integral(s) - integral(0.005);
    EXPECT_NEAR(row[q], 0.5 * u * kW, 1e-3 * 0.5 * u * kW + 1e-15) << "t = " << s;  // U set a step earlier
    EXPECT_NEAR(row[v], kW * injected, kDx * kW + 1e-12) << "t = " << s;
  }
}

TEST(GateSchedule, BadSchedulesAreOneLineNamingTheKey) {
  TempDir dir;
  struct Row {
    std::string gate, expected;
  };
  const Row rows[] = {
      {"velocity = 0.1\nopen_at = 0.2\nopen_when = \"x\"", "key 'gate.inlet.open_when': give open_at (a time) or open_when"},
      {"velocity = 0.1\nclose_when = \"nowhere\"", "key 'gate.inlet.close_when': no [[sensor]] named 'nowhere'"},
      {"velocity = 0.1\nopen_at = 0.5\nclose_at = 0.2", "key 'gate.inlet.close_at': must be > open_at (0.5 s), got 0.2"},
      {"velocity = [[0.0, 0.1], [0.0, 0.2]]", "key 'gate.inlet.velocity': a ramp [[time, value], ...] needs times >= 0 that increase"},
      {"velocity = [[0.0, 0.0], [1.0, 0.0]]", "key 'gate.inlet.velocity': a ramp must rise above 0 somewhere"},
      {"velocity = [[0.0, 0.1]]", "key 'gate.inlet.velocity': a table needs at least 2 points, found 1"},
      {"velocity = [[0.0, -0.1], [1.0, 0.1]]", "key 'gate.inlet.velocity': a ramp's values must be >= 0; point 1 has -0.1"},
  };
  for (const Row& row : rows) {
    const auto result = run_lcmsph({"check", strip_case(dir, row.gate, "").string()});
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find(row.expected), std::string::npos) << "expected: " << row.expected << "\n got: " << result.output;
    EXPECT_NE(result.output.find("strip.toml:"), std::string::npos) << result.output;
  }
}

}  // namespace
