// Dry spots (issue 6, first part: detection): regions the resin has not reached that no longer touch a
// vent, in summary.json. A well-vented mold (case 1: vents on three sides) reports none; two fronts
// that close round the air after the only vent is covered report exactly one, formed when the vent is
// covered, between the fronts. (The trapped air's pressure is not modelled yet: the spot then fills.)
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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
  // No air pressure yet: the resin fills it (the run ends at 99 % full with the last of it).
  EXPECT_LT(spot.at("area_m2").get<double>(), 0.25 * max_area);
  EXPECT_GT(spot.at("area_history").size(), 3u);
}

}  // namespace
