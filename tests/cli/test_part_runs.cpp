// Running a 3D part (issue 21): `lcmsph run` on the hemispherical port example, coarsened, writes its
// results with the 3D names (volumes in m^3, z_m in the fill-time map, three coordinates in the
// snapshots), balances its resin, and `lcmsph plot` draws its figures without a display; what a 3D run
// cannot do yet is refused with one line naming its key.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using lcmsph_cli_test::CommandResult;
using lcmsph_cli_test::read_text;
using lcmsph_cli_test::run_lcmsph;
using lcmsph_cli_test::split_lines;
using lcmsph_cli_test::TempDir;

const std::string kHemisphere = std::string(LCMSPH_EXAMPLES) + "/cad/hemisphere_radial.toml";
const std::vector<std::string> kCoarse = {"--set", "sph.spacing=3e-3", "--set", "simulation.end_time=30",
                                          "--set", "simulation.output_interval=5", "--set", "vent.top.close_at=10.0"};

std::vector<std::string> csv_header(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::size_t start = 0;
  for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
    names.push_back(line.substr(start, comma - start));
  names.push_back(line.substr(start));
  return names;
}

std::vector<std::vector<double>> csv_rows(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
      row.push_back(std::stod(line.substr(start, comma - start)));
    row.push_back(std::stod(line.substr(start)));
    rows.push_back(row);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return k;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(PartRun, TheHemisphericalPortWritesItsResultsInThreeDimensionsAndItsFiguresWithoutADisplay) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  std::vector<std::string> args = {"run", kHemisphere, "--out", out.string()};
  args.insert(args.end(), kCoarse.begin(), kCoarse.end());
  const CommandResult r = run_lcmsph(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The time series: 3D names, 2D's left out; the resin that came in is the resin there (no vent reached).
  const std::vector<std::string> header = csv_header(out / "timeseries.csv");
  for (const char* name : {"q_port_m3_s", "injected_volume_m3", "resin_volume_m3", "front_zmax_m", "resin_mass_kg"})
    EXPECT_NE(std::find(header.begin(), header.end(), name), header.end()) << name;
  EXPECT_EQ(std::find(header.begin(), header.end(), "injected_volume_m2"), header.end());
  const auto rows = csv_rows(out / "timeseries.csv");
  ASSERT_GE(rows.size(), 7u);
  const auto& last = rows.back();
  EXPECT_NEAR(last[column(header, "time_s")], 30.0, 1e-9);
  const double injected = last[column(header, "injected_volume_m3")];
  EXPECT_GT(injected, 0.0);
  EXPECT_NEAR(last[column(header, "resin_volume_m3")], injected, 1e-6 * injected);  // to the solves' tolerance
  EXPECT_NEAR(last[column(header, "p_port_Pa")], 1e5, 1e-6);
  // The top vent, clamped shut at 10 s: open in the rows before, closed after.
  EXPECT_EQ(rows.front()[column(header, "vent_top_open")], 1.0);
  EXPECT_EQ(last[column(header, "vent_top_open")], 0.0);
  // The fill-time map: z_m, and the nodes reached by the front's radius of the exact solution.
  EXPECT_EQ(csv_header(out / "fill_time.csv"), (std::vector<std::string>{"x_m", "y_m", "z_m", "fill_time_s"}));
  EXPECT_TRUE(fs::is_regular_file(out / "fill_time.vtp"));
  EXPECT_NE(read_text(out / "fill_time.vtp").find("Name=\"fill_time_s\""), std::string::npos);
  // The snapshots: a ParaView collection of frames with three coordinates per point.
  const std::string pvd = read_text(out / "particles.pvd");
  EXPECT_NE(pvd.find("particles/snapshot_00006.vtp"), std::string::npos) << pvd;
  EXPECT_NE(read_text(out / "particles" / "snapshot_00006.vtp").find("NumberOfComponents=\"3\""), std::string::npos);
  const nlohmann::json summary = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(summary["dimension"], 3);
  EXPECT_EQ(summary["status"], "end_time");
  EXPECT_EQ(summary["solver"], "darcy_cv");
  const double closed_at = summary["vents"]["top"]["closed_at_s"].get<double>();
  EXPECT_GE(closed_at, 10.0);
  EXPECT_LT(closed_at, 12.0);
  EXPECT_EQ(summary["vents"]["top"]["vented_volume_m3"].get<double>(), 0.0);
  EXPECT_EQ(read_text(out / "case.toml").empty(), false);
  // The figures, drawn on the Agg backend with no display.
  const CommandResult plot = run_lcmsph({"plot", out.string()});
  ASSERT_EQ(plot.exit_code, 0) << plot.output;
  for (const char* figure : {"surface_resin.png", "fill_time_surface.png", "wetted_fraction.png", "gate_pressure.png"})
    EXPECT_GT(fs::file_size(out / "figures" / figure), 10000u) << figure;
  const nlohmann::json manifest = nlohmann::json::parse(read_text(out / "figures" / "manifest.json"));
  const nlohmann::json& panels = manifest["figures"]["surface_resin.png"]["panels"];
  ASSERT_EQ(panels.size(), 4u);
  EXPECT_LE(panels[0]["wet_triangles"].get<int>(), panels[3]["wet_triangles"].get<int>());
  EXPECT_GT(panels[3]["wet_triangles"].get<int>(), 0);
}

TEST(PartRun, WhatAThreeDRunCannotDoYetIsRefusedWithItsKey) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  struct Refusal {
    std::vector<std::string> sets;
    std::string key, reason;
  };
  const std::vector<Refusal> refusals = {
      {{"simulation.solver=\"wcsph\""}, "simulation.solver", "does not run a 3D part yet"},
      {{"simulation.gravity=[0.0, -9.81]"}, "simulation.gravity", "gravity in a 3D part is not available yet"},
  };
  for (const Refusal& refusal : refusals) {
    std::vector<std::string> args = {"run", kHemisphere, "--out", out.string()};
    for (const std::string& s : refusal.sets) {
      args.push_back("--set");
      args.push_back(s);
    }
    const CommandResult r = run_lcmsph(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    const auto lines = split_lines(r.output);
    ASSERT_EQ(lines.size(), 1u) << r.output;
    EXPECT_NE(lines[0].find("key '" + refusal.key + "'"), std::string::npos) << lines[0];
    EXPECT_NE(lines[0].find(refusal.reason), std::string::npos) << lines[0];
    EXPECT_FALSE(fs::exists(out / "summary.json"));
  }
}

// An STL box of lo..hi millimetres.
std::string box_stl(const double lo[3], const double hi[3]) {
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  auto vertex = [&](int k) {
    return std::to_string(k & 1 ? hi[0] : lo[0]) + " " + std::to_string(k & 2 ? hi[1] : lo[1]) + " " +
           std::to_string(k & 4 ? hi[2] : lo[2]);
  };
  std::string text = "solid box\n";
  for (const auto& q : quads) {
    const int triangles[2][3] = {{q[0], q[1], q[2]}, {q[0], q[2], q[3]}};
    for (const auto& t : triangles) {
      text += "  facet normal 0 0 0\n    outer loop\n";
      for (int v : t) text += "      vertex " + vertex(v) + "\n";
      text += "    endloop\n  endfacet\n";
    }
  }
  return text + "endsolid box\n";
}

// A sensor half way along a duct (40 x 6 x 6 mm, a velocity gate on its x = 0 end, 0.01 m/s) is wet
// when the front passes its node, at 20.5 mm / U = 2.05 s; a side vent closes then, on the sensor.
TEST(PartRun, ASensorInADuctIsWetWhenTheFrontPassesItAndClosesAVent) {
  TempDir dir;
  const double lo[3] = {0, 0, 0}, hi[3] = {40, 6, 6};
  std::ofstream(dir.path() / "duct.stl") << box_stl(lo, hi);
  std::ofstream(dir.path() / "duct.toml") << R"([simulation]
dimension = 3
solver = "darcy_cv"
end_time = 3.0
output_interval = 0.5

[resin]
viscosity = 0.1
density = 1000.0

[preform]
porosity = 0.5
permeability = 1e-10

[sph]
spacing = 1e-3

[mold]
file = "duct.stl"
unit = "mm"

[[gate]]
name = "inlet"
centre = [0.0, 0.003, 0.003]
normal = [-1.0, 0.0, 0.0]
along = [0.0, 1.0, 0.0]
size = [0.0062, 0.0062]
velocity = 0.01

[[vent]]
name = "outlet"
centre = [0.04, 0.003, 0.003]
normal = [1.0, 0.0, 0.0]
along = [0.0, 1.0, 0.0]
size = [0.0062, 0.0062]

[[vent]]
name = "side"
centre = [0.035, 0.0, 0.003]
normal = [0.0, -1.0, 0.0]
radius = 0.002
close_when = "mid"

[[sensor]]
name = "mid"
at = [0.0205, 0.0025, 0.0025]
)";
  const fs::path out = dir.path() / "out";
  const CommandResult r = run_lcmsph({"run", (dir.path() / "duct.toml").string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json summary = nlohmann::json::parse(read_text(out / "summary.json"));
  const double wet = summary["sensors"]["mid"]["first_wet_s"].get<double>();
  EXPECT_NEAR(wet, 2.05, 0.01 * 2.05);
  const double closed = summary["vents"]["side"]["closed_at_s"].get<double>();
  EXPECT_GE(closed, wet);
  EXPECT_LT(closed, wet + 0.1);
  EXPECT_TRUE(summary["vents"]["outlet"]["closed_at_s"].is_null());
  EXPECT_EQ(csv_header(out / "sensors.csv"), (std::vector<std::string>{"time_s", "p_mid_Pa", "wet_mid"}));
  // Once wet, the sensor reads the linear field: eps U mu (x_f - x) / K, the front 30 mm along at 3 s.
  const double pressure = summary["sensors"]["mid"]["last_pressure_Pa"].get<double>();
  EXPECT_NEAR(pressure, 0.5 * 0.01 * 0.1 * (0.030 - 0.0205) / 1e-10, 0.05 * 0.5 * 0.01 * 0.1 * 0.0095 / 1e-10);
  // A sensor outside the part is refused, naming it.
  const CommandResult refused = run_lcmsph({"run", (dir.path() / "duct.toml").string(), "--out", (dir.path() / "o2").string(),
                                            "--set", "sensor.mid.at=[0.05, 0.003, 0.003]"});
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("key 'sensor.mid.at'"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("lies outside the part"), std::string::npos) << refused.output;
}

}  // namespace
