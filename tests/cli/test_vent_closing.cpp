// Vents that close (issue 19): a vent clamped shut at a time or when resin reaches it is a wall from
// then on, in both solvers, through the real binary, against what the closing implies physically.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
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

nlohmann::json summary_of(const fs::path& out) { return nlohmann::json::parse(read_text(out / "summary.json")); }

double at_time(const Csv& csv, const std::string& column, double t) {
  const std::size_t time = csv.column("time_s"), c = csv.column(column);
  for (std::size_t r = 1; r < csv.rows.size(); ++r)
    if (csv.rows[r][time] >= t) {
      const double a = csv.rows[r - 1][time], b = csv.rows[r][time];
      return csv.rows[r - 1][c] + (csv.rows[r][c] - csv.rows[r - 1][c]) * (t - a) / (b - a);
    }
  return csv.rows.back()[c];
}

// A strip fed at P = 1e5 Pa with its far end closed and a side vent by the far end that closes at
// 0.4 s: the air ahead of the front is trapped then, and compressed isothermally by the resin until its
// pressure is P: p_a (L - x0) = (p_a + P) (L - x_f), so the front stops at x0 + (L - x0) P / (p_a + P).
TEST(VentClosing, DarcySideVentClosedAtATimeTrapsTheAirAndTheFrontStopsAtBoylesLaw) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const auto r = run_lcmsph({"run", std::string(LCMSPH_TEST_DATA) + "/strip_side_vent_closes.toml", "--out", out.string(),
                             "--threads", "1", "--set", "output.snapshots=false"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = summary_of(out);
  const double closed = s.at("vents").at("side").at("closed_at_s").get<double>();
  EXPECT_GE(closed, 0.4);
  EXPECT_LT(closed, 0.4 + 0.02);  // the step that passes 0.4 s (the Darcy step is ~0.01 s here)
  EXPECT_EQ(s.at("vents").at("side").at("vented_volume_m2").get<double>(), 0.0);  // only air left through it
  const Csv csv = read_csv(out / "timeseries.csv");
  const double L = 0.1, P = 1e5, p_a = 101325.0, dx = 1e-3;
  const double x0 = at_time(csv, "front_xmax_m", closed);
  const double expected = x0 + (L - x0) * P / (p_a + P);
  const double front = csv.rows.back()[csv.column("front_xmax_m")];
  std::printf("[ vent closing ] front at closing %.2f mm, at 3 s %.2f mm, Boyle's law %.2f mm\n", 1e3 * x0, 1e3 * front,
              1e3 * expected);
  EXPECT_NEAR(front, expected, 0.02 * (L - x0) + dx);
  const std::size_t open = csv.column("vent_side_open"), time = csv.column("time_s"), x = csv.column("front_xmax_m");
  for (const std::vector<double>& row : csv.rows) {
    EXPECT_LE(row[x], expected + dx) << "t = " << row[time];  // it approaches the rest position, never passes it
    EXPECT_EQ(row[open], row[time] <= closed ? 1.0 : 0.0) << "t = " << row[time];  // the row at the closing precedes it
  }
}

// A strip whose only vent, at the far end, closes when resin reaches it: the strip fills, and at most a
// row of resin (w dx) has left, in either solver.
// `file`: a strip fed at 0.1 m/s, full at `full_at` s, whose vent "outlet" is its far end.
void expect_fills_venting_at_most_a_row(const std::string& solver, const fs::path& file, double full_at) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const auto r = run_lcmsph({"run", file.string(), "--out", out.string(), "--threads", "1", "--set",
                             "simulation.solver=\"" + solver + "\"", "--set", "vent.outlet.close_when=\"arrival\"", "--set",
                             "output.snapshots=false", "--set", "simulation.fill_threshold=1.0", "--set",
                             "simulation.end_time=" + std::to_string(1.15 * full_at)});
  const double dx = 1e-3;
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 5) << r.output;
  const nlohmann::json s = summary_of(out);
  EXPECT_TRUE(s.at("status") == "filled" || s.at("status") == "sealed") << s.at("status");
  const double w = 0.004, vented = s.at("vents").at("outlet").at("vented_volume_m2").get<double>();
  const Csv csv = read_csv(out / "timeseries.csv");
  std::printf("[ vent closing ] %s strip: %s at %.4f s, filled %.4f, vented %.3g m^2 (a row: %.3g)\n", solver.c_str(),
              s.at("status").get<std::string>().c_str(), csv.rows.back()[csv.column("time_s")],
              csv.rows.back()[csv.column("filled_fraction")], vented, w * dx);
  EXPECT_LE(vented, w * dx * (1.0 + 1e-9));
  EXPECT_GE(csv.rows.back()[csv.column("filled_fraction")], 0.99);
}

TEST(VentClosing, DarcyStripWhoseOnlyVentClosesOnArrivalFillsAndVentsAtMostARow) {
  expect_fills_venting_at_most_a_row("darcy", fs::path(LCMSPH_EXAMPLES) / "validation/strip_1d_u01.toml", 1.5);
}

TEST(VentClosing, WcsphStripWhoseOnlyVentClosesOnArrivalFillsAndVentsAtMostARow) {
  expect_fills_venting_at_most_a_row("wcsph", fs::path(LCMSPH_TEST_DATA) / "strip_short.toml", 0.3);
}

// Case 1 with its bottom vent closing when resin reaches it: it closes at the arrival, almost nothing
// leaves through it, and the lower corners then fill through the side vents.
TEST(VentClosing, DarcyCase1BottomVentClosingOnArrivalLetsTheLowerCornersFill) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const auto r = run_lcmsph({"run", std::string(LCMSPH_EXAMPLES) + "/darcy/case1_single_gate.toml", "--out",
                             out.string(), "--threads", "1", "--set", "vent.bottom.close_when=\"arrival\"", "--set",
                             "output.snapshots=false", "--set", "sph.spacing=2e-3"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json bottom = summary_of(out).at("vents").at("bottom");
  EXPECT_EQ(bottom.at("closed_at_s").get<double>(), bottom.at("arrival_s").get<double>());
  EXPECT_LE(bottom.at("vented_volume_m2").get<double>(), 0.08 * 2e-3);  // at most a row along it
  // The bottom row of the fill-time map: every node wetted, corners included.
  const Csv fill = read_csv(out / "fill_time.csv");
  const std::size_t y = fill.column("y_m"), t = fill.column("fill_time_s");
  int bottom_nodes = 0;
  for (const std::vector<double>& row : fill.rows) {
    if (row[y] > 2e-3) continue;
    ++bottom_nodes;
    EXPECT_FALSE(std::isnan(row[t])) << "bottom node at x = " << row[fill.column("x_m")] << " not wetted";
  }
  EXPECT_EQ(bottom_nodes, 40);
}

// A velocity gate feeding a strip whose only vent closed early: the air trapped ahead of the front is
// squeezed until it takes no more, and the run ends "sealed" (exit status 5, one line naming the vent
// and the gate), never "diverged". Before the end the trapped air holds the gate up by Boyle's law.
void expect_sealed(const std::string& solver) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const double L = 0.03, closed = 0.2, p_ambient = 101325.0;
  const auto r = run_lcmsph({"run", (fs::path(LCMSPH_TEST_DATA) / "strip_short.toml").string(), "--out", out.string(),
                             "--threads", "1", "--set", "simulation.solver=\"" + solver + "\"", "--set",
                             "vent.outlet.close_at=" + std::to_string(closed), "--set", "simulation.fill_threshold=1.0",
                             "--set", "simulation.end_time=0.6", "--set", "output.snapshots=false"});
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_EQ(r.output.find("diverged"), std::string::npos) << r.output;
  const nlohmann::json s = summary_of(out);
  ASSERT_EQ(s.at("status"), "sealed") << r.output;
  const std::string message = s.at("message").get<std::string>();
  EXPECT_NE(message.find("every vent is closed (the last, 'outlet', at 0.2"), std::string::npos) << message;
  EXPECT_NE(message.find("gate 'inlet' still feeds 0.1 m/s"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  const Csv csv = read_csv(out / "timeseries.csv");
  const double x0 = at_time(csv, "front_xmax_m", closed);
  const std::size_t time = csv.column("time_s"), x = csv.column("front_xmax_m"), p = csv.column("p_inlet_Pa");
  const std::vector<double>& last = csv.rows.back();
  std::printf("[ vent closing ] %s sealed at %.4f s, front %.2f mm (closed with it at %.2f mm), gate %.3g Pa\n",
              solver.c_str(), last[time], 1e3 * last[x], 1e3 * x0, last[p]);
  EXPECT_GT(last[time], closed);
  for (const std::vector<double>& row : csv.rows) {
    if (std::isnan(row[x])) continue;  // no resin yet
    EXPECT_LE(row[x], L + 1e-3) << "t = " << row[time];
    if (row[time] <= closed + 0.02 || !(row[x] < L - 2e-3)) continue;
    // The air of the strip beyond the front, compressed isothermally from L - x0: the gate carries at
    // least its gauge pressure (plus the Darcy drop over the resin). Not in the last 2 mm, where the
    // air is thinner than the kernel's support and the solvers no longer resolve it.
    const double boyle = p_ambient * ((L - x0) / (L - row[x]) - 1.0);
    EXPECT_GE(row[p], 0.9 * boyle) << "t = " << row[time] << ", front " << row[x];
  }
}

TEST(VentClosing, WcsphVelocityGateIntoAStripWhoseOnlyVentClosedEndsSealed) { expect_sealed("wcsph"); }

TEST(VentClosing, DarcyVelocityGateIntoAStripWhoseOnlyVentClosedEndsSealed) { expect_sealed("darcy"); }

// Bad closing keys: one line naming the file, line and key, exit status 2.
TEST(VentClosing, BadClosingKeysAreOneLineNamingTheKey) {
  TempDir dir;
  struct Row {
    std::string vent_lines, sensors, expected;
  };
  const Row rows[] = {
      {"close_at = 0.2\nclose_when = \"arrival\"", "", "key 'vent.outlet.close_when': give close_at (a time) or close_when"},
      {"close_at = -1.0", "", "key 'vent.outlet.close_at'"},
      {"close_when = \"arival\"", "", "key 'vent.outlet.close_when': neither \"arrival\" nor a [[sensor]]'s name: 'arival'"},
      {"close_when = \"arrival\"", "\n[[sensor]]\nname = \"arrival\"\nat = [0.01, 0.002]\n",
       "key 'vent.outlet.close_when': \"arrival\" is ambiguous"},
  };
  for (const Row& row : rows) {
    std::string text = read_text(fs::path(LCMSPH_EXAMPLES) / "validation/strip_1d_u01.toml");
    const std::string vent_end = "to = [0.15, 0.004]\n";
    const auto at = text.rfind(vent_end);
    ASSERT_NE(at, std::string::npos);
    text.insert(at + vent_end.size(), row.vent_lines + "\n");
    text += row.sensors;
    const fs::path file = dir.path() / "strip.toml";
    std::ofstream(file) << text;
    const auto result = run_lcmsph({"check", file.string()});
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find(row.expected), std::string::npos) << "expected: " << row.expected << "\n got: " << result.output;
    EXPECT_NE(result.output.find("strip.toml:"), std::string::npos) << result.output;
    EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
  }
}

}  // namespace
