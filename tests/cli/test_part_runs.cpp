// Running a 3D part (issue 21): `lcmsph run` on the hemispherical port example, coarsened, writes its
// results with the 3D names (volumes in m^3, z_m in the fill-time map, three coordinates in the
// snapshots), balances its resin, and `lcmsph plot` draws its figures without a display; what a 3D run
// cannot do yet is refused with one line naming its key.
#include <gtest/gtest.h>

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
                                          "--set", "simulation.output_interval=5"};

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
      {{"vent.top.close_at=5.0"}, "vent.top.close_at", "closing a 3D part's vent is not available yet"},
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

}  // namespace
