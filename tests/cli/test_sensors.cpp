// Sensors (issue 6): named points that record when resin first reaches them and their pressure, in
// sensors.csv and summary.json, checked on the 1D strip by the Darcy solver against the analytic fill:
// the front is at U t, so a sensor at x is first wet at x / U, and behind the front the pressure is
// linear, p(x) = eps U mu (x_f - x) / K.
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

constexpr double kU = 0.1, kEps = 0.5, kMu = 0.1, kK = 1e-9, kDx = 1e-3;  // the shipped strip's
const double kSensorX[] = {0.0375, 0.075, 0.1125, 0.14};                    // the last stays dry

fs::path write_strip_with_sensors(const TempDir& dir) {
  std::string text = read_text(fs::path(LCMSPH_EXAMPLES) / "validation/strip_1d_u01.toml");
  const char* names[] = {"quarter", "half", "three_quarters", "far"};
  for (int s = 0; s < 4; ++s)
    text += "\n[[sensor]]\nname = \"" + std::string(names[s]) + "\"\nat = [" + std::to_string(kSensorX[s]) + ", 0.002]\n";
  const fs::path file = dir.path() / "strip_sensors.toml";
  std::ofstream(file) << text;
  return file;
}

TEST(Sensors, FirstWetTimesAndPressuresOnTheStrip) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const auto result = run_lcmsph({"run", write_strip_with_sensors(dir).string(), "--out", out.string(), "--set",
                                  "simulation.solver=\"darcy\"", "--set", "simulation.end_time=1.2", "--set",
                                  "output.snapshots=false"});
  ASSERT_EQ(result.exit_code, 0) << result.output;

  const nlohmann::json summary = nlohmann::json::parse(read_text(out / "summary.json"));
  ASSERT_TRUE(summary.contains("sensors")) << summary.dump(2);
  const nlohmann::json& sensors = summary["sensors"];
  const char* names[] = {"quarter", "half", "three_quarters"};
  for (int s = 0; s < 3; ++s) {
    const nlohmann::json& entry = sensors.at(names[s]);
    ASSERT_TRUE(entry.at("first_wet_s").is_number()) << names[s];
    const double wet = entry.at("first_wet_s").get<double>(), expected = kSensorX[s] / kU;
    std::printf("[ sensors ] %s at %.4f m: first wet at %.4f s (x / U %.4f s, %+.2f %%)\n", names[s], kSensorX[s], wet,
                expected, 100 * (wet / expected - 1));
    EXPECT_NEAR(wet, expected, 0.01 * expected + 0.5 * kDx / kU) << names[s];
    EXPECT_DOUBLE_EQ(entry.at("x_m").get<double>(), kSensorX[s]);
  }
  EXPECT_TRUE(sensors.at("far").at("first_wet_s").is_null());
  EXPECT_TRUE(sensors.at("far").at("last_pressure_Pa").is_null());

  // The last row: pressures behind the front against the linear Darcy field.
  const Csv csv = read_csv(out / "sensors.csv");
  ASSERT_FALSE(csv.rows.empty());
  ASSERT_EQ(csv.header.size(), 9u);
  EXPECT_EQ(csv.header[1], "p_quarter_Pa");
  EXPECT_EQ(csv.header[8], "wet_far");
  const std::vector<double>& last = csv.rows.back();
  const double front = kU * last[0], scale = kEps * kU * kMu * front / kK;
  for (int s = 0; s < 3; ++s) {
    const double p = last[1 + static_cast<std::size_t>(s)], expected = kEps * kU * kMu * (front - kSensorX[s]) / kK;
    std::printf("[ sensors ] %s at t = %.3f s: %.0f Pa (eps U mu (U t - x) / K %.0f Pa, %+.2f %% of the gate's)\n", names[s],
                last[0], p, expected, 100 * (p - expected) / scale);
    EXPECT_NEAR(p, expected, 0.02 * scale) << names[s];
    EXPECT_EQ(last[5 + static_cast<std::size_t>(s)], 1.0);
  }
  EXPECT_TRUE(std::isnan(last[4]));
  EXPECT_EQ(last[8], 0.0);
  // A sensor's pressure is NaN until it is wet, then a number at every row.
  const std::size_t half = csv.column("p_half_Pa"), half_wet = csv.column("wet_half");
  const double half_wet_at = sensors.at("half").at("first_wet_s").get<double>();
  for (const std::vector<double>& row : csv.rows) {
    EXPECT_EQ(std::isnan(row[half]), row[0] < half_wet_at) << "t = " << row[0];
    EXPECT_EQ(row[half_wet], row[0] < half_wet_at ? 0.0 : 1.0) << "t = " << row[0];
  }
}

TEST(Sensors, ASensorOutsideTheCavityIsOneLineNamingIt) {
  TempDir dir;
  std::string text = read_text(fs::path(LCMSPH_EXAMPLES) / "validation/strip_1d_u01.toml");
  text += "\n[[sensor]]\nname = \"lost\"\nat = [0.2, 0.002]\n";
  const fs::path file = dir.path() / "bad.toml";
  std::ofstream(file) << text;
  const auto result = run_lcmsph({"check", file.string()});
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("key 'sensor.lost': sensor 'lost' at (0.2, 0.002) is not inside the mold's cavity"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("bad.toml:"), std::string::npos) << result.output;
}

}  // namespace
