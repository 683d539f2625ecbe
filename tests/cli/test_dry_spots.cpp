// Dry spots (issue 6): regions the resin has not reached that no longer touch a vent, in summary.json,
// with their air's pressure (physics/trapped_air.hpp). A well-vented mold (case 1: vents on three
// sides) reports none; two fronts that close round the air after the only vent is covered report
// exactly one, formed when the vent is covered, between the fronts; two fronts closing on the air of a
// mold with no vent report one whose final area and pressure are the isothermal balance.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <string>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using lcmsph_cli_test::read_text;
using lcmsph_cli_test::run_lcmsph;
using lcmsph_cli_test::TempDir;

nlohmann::json run_summary(const TempDir& dir, const fs::path& file, const std::vector<std::string>& sets) {
  const fs::path out = dir.path() / "run";
  std::vector<std::string> arguments = {"run", file.string(), "--out", out.string(), "--set", "output.snapshots=false"};
  for (const std::string& s : sets) arguments.insert(arguments.end(), {"--set", s});
  const auto result = run_lcmsph(arguments);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return nlohmann::json::parse(read_text(out / "summary.json"));
}

TEST(DrySpots, AWellVentedMoldHasNone) {
  TempDir dir;
  const nlohmann::json s = run_summary(dir, fs::path(LCMSPH_EXAMPLES) / "darcy/case1_single_gate.toml", {});
  ASSERT_TRUE(s.contains("dry_spots")) << s.dump(2);
  EXPECT_TRUE(s.at("dry_spots").empty()) << s.at("dry_spots").dump(2);
  EXPECT_EQ(s.at("status"), "filled");
}

// A 10 x 4 cm plate filled from both ends at 0.05 m/s, vented only over the first centimetre of its
// top edge: the left front covers the vent at about 0.2 s, and the air between the fronts is trapped.
constexpr const char* kMergingFronts = R"([simulation]
solver = "darcy"
end_time = 1.2
output_interval = 0.05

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
outline = [[0.0, 0.0], [0.1, 0.0], [0.1, 0.04], [0.0, 0.04]]

[[gate]]
name = "left"
from = [0.0, 0.0]
to = [0.0, 0.04]
velocity = 0.05

[[gate]]
name = "right"
from = [0.1, 0.0]
to = [0.1, 0.04]
velocity = 0.05

[[vent]]
name = "corner"
from = [0.0, 0.04]
to = [0.01, 0.04]
)";

TEST(DrySpots, MergingFrontsTrapExactlyOne) {
  TempDir dir;
  const fs::path file = dir.path() / "merging.toml";
  std::ofstream(file) << kMergingFronts;
  const nlohmann::json s = run_summary(dir, file, {});
  const nlohmann::json& spots = s.at("dry_spots");
  ASSERT_EQ(spots.size(), 1u) << spots.dump(2);
  const nlohmann::json& spot = spots[0];
  const double formed = spot.at("formed_s").get<double>(), max_area = spot.at("max_area_m2").get<double>();
  std::printf("[ dry spots ] one, formed at %.3f s at (%.2f, %.2f) cm, largest %.3g m^2 (A - 2 U w t then: %.3g "
              "m^2), filled at %s s\n",
              formed, 100 * spot.at("centroid_m")[0].get<double>(), 100 * spot.at("centroid_m")[1].get<double>(), max_area,
              0.1 * 0.04 - 2 * 0.05 * 0.04 * formed, spot.at("filled_s").dump().c_str());
  // The left front passes the vent's far end (1 cm) at 0.2 s, but the resin draining through the vent
  // holds the front on it back (the last node under the vent is wetted at about 0.38 s); the fronts
  // meet at 1 s. The trapped area is what the two gates have not filled, A - 2 U w t, less what vented.
  EXPECT_GT(formed, 0.2);
  EXPECT_LT(formed, 0.5);
  EXPECT_NEAR(spot.at("centroid_m")[0].get<double>(), 0.05, 0.005);
  EXPECT_NEAR(spot.at("centroid_m")[1].get<double>(), 0.02, 0.005);
  const double unfilled = 0.1 * 0.04 - 2 * 0.05 * 0.04 * formed;
  EXPECT_NEAR(max_area, unfilled, 0.1 * unfilled);
  // Its air is compressed (the fronts go on at 0.05 m/s), until the air reaches the resin draining
  // through the vent a centimetre away: air on a vent's line leaves, and the resin fills the spot.
  double highest = 0.0;
  for (const auto& row : spot.at("pressure_history")) highest = std::max(highest, row[1].get<double>());
  std::printf("[ dry spots ] its air reached %.0f Pa before it vented; area at the end %.3g m^2\n", highest,
              spot.at("area_m2").get<double>());
  EXPECT_GT(highest, 1000.0);
  ASSERT_EQ(s.at("trapped_air").size(), 1u) << s.at("trapped_air").dump(2);
  EXPECT_FALSE(s.at("trapped_air")[0].at("ended_s").is_null());
  EXPECT_LT(spot.at("area_m2").get<double>(), 0.25 * max_area);
  EXPECT_GT(spot.at("area_history").size(), 3u);
}

// A 10 x 4 cm mold with no vent, gates at 1 bar gauge on its left edge and over the middle half of its
// right edge: the two fronts close on the air, which ends at the isothermal balance, its trapped area
// A0 (the cavity less the gates' first rows) times p_a / (p_a + P), at the gates' pressure.
TEST(DrySpots, TheAirOfAClosedMoldEndsAtTheIsothermalBalance) {
  TempDir dir;
  const fs::path file = dir.path() / "closed.toml";
  std::string text = kMergingFronts;
  text = text.substr(0, text.find("[[gate]]"));
  text += "[[gate]]\nname = \"left\"\nfrom = [0.0, 0.0]\nto = [0.0, 0.04]\npressure = 1e5\n"
          "[[gate]]\nname = \"right\"\nfrom = [0.1, 0.01]\nto = [0.1, 0.03]\npressure = 1e5\n";
  std::ofstream(file) << text;
  const nlohmann::json s = run_summary(dir, file, {"simulation.end_time=2.0"});
  EXPECT_EQ(s.at("status"), "end_time");  // never full: a fifth of it stays air
  const nlohmann::json& spots = s.at("dry_spots");
  ASSERT_EQ(spots.size(), 1u) << spots.dump(2);
  const nlohmann::json& spot = spots[0];
  const auto series = lcmsph_cli_test::read_csv(dir.path() / "run" / "timeseries.csv");
  ASSERT_FALSE(series.rows.empty());
  const double trapped = 0.1 * 0.04 * (1.0 - series.rows.front().at(series.column("filled_fraction")));
  const double balance = trapped * 101325.0 / (101325.0 + 1e5);
  const double area = spot.at("area_m2").get<double>(), pressure = spot.at("pressure_pa").get<double>();
  std::printf("[ dry spots ] closed mold: formed at %.3g s, final area %.2f cm^2 (balance %.2f cm^2, %+.2f %%), "
              "air at %.0f Pa (%+.2f %% of P)\n", spot.at("formed_s").get<double>(), 1e4 * area, 1e4 * balance,
              100.0 * (area / balance - 1.0), pressure, 100.0 * (pressure / 1e5 - 1.0));
  EXPECT_EQ(spot.at("formed_s").get<double>(), 0.0);
  EXPECT_NEAR(area / balance, 1.0, 0.10);
  EXPECT_NEAR(pressure / 1e5, 1.0, 0.02);
  EXPECT_TRUE(spot.at("filled_s").is_null());
  EXPECT_EQ(spot.at("pressure_history").size(), spot.at("area_history").size());
  ASSERT_EQ(s.at("trapped_air").size(), 1u) << s.at("trapped_air").dump(2);
  EXPECT_NEAR(s.at("trapped_air")[0].at("trapped_area_m2").get<double>() / trapped, 1.0, 0.02);
}

}  // namespace
