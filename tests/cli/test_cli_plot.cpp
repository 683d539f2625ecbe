// `lcmsph plot` and `lcmsph compare` (issues 3 and 18): the figures of a run and the overlays of several, drawn
// by tools/lcmsph_plot.py with Debian's python3-matplotlib, and the manifest.json written beside them that says
// what each figure shows (from the arrays handed to matplotlib), held here against the run's data files;
// bad input gives one line and exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "run_command.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace lcmsph_cli_test;

namespace {

bool is_png(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG" && fs::file_size(file) > 10000;
}

json read_json(const fs::path& file) { return json::parse(read_text(file)); }

// [min, max] of a column's finite values; NaN, NaN where it has none (or there is no such column).
std::pair<double, double> finite_range(const Csv& csv, const std::string& column) {
  const std::size_t c = csv.column(column);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const std::vector<double>& row : csv.rows) {
    if (c < row.size() && std::isfinite(row[c])) {
      lo = std::min(lo, row[c]);
      hi = std::max(hi, row[c]);
    }
  }
  if (lo > hi) return {std::nan(""), std::nan("")};
  return {lo, hi};
}

// A manifest range [min, max] against the data's `expected`, drawn as `scale` times the data: null where the
// data has no finite value.
void expect_range(const json& range, std::pair<double, double> expected, double scale, const std::string& what) {
  if (std::isnan(expected.first)) {
    EXPECT_TRUE(range.is_null()) << what << ": " << range.dump();
    return;
  }
  ASSERT_TRUE(range.is_array() && range.size() == 2) << what << ": " << range.dump();
  const double lo = scale * expected.first, hi = scale * expected.second;
  EXPECT_NEAR(range[0].get<double>(), lo, 1e-9 * std::max(1.0, std::abs(lo))) << what << ", minimum";
  EXPECT_NEAR(range[1].get<double>(), hi, 1e-9 * std::max(1.0, std::abs(hi))) << what << ", maximum";
}

// A series drawn from a CSV file against that file: one sample per row, the x range that of its x column,
// the y range y_scale times that of its y column.
void expect_series_is_column(const json& series, const Csv& csv, const std::string& what) {
  const json& source = series.at("source");
  ASSERT_TRUE(source.is_object()) << what << ": " << series.dump();
  const std::string x = source.at("x").get<std::string>(), y = source.at("y").get<std::string>();
  ASSERT_LT(csv.column(y), csv.header.size()) << what << ": no column " << y;
  EXPECT_EQ(series.at("points").get<std::size_t>(), csv.rows.size()) << what;
  expect_range(series.at("x_range"), finite_range(csv, x), 1.0, what + ", " + x);
  expect_range(series.at("y_range"), finite_range(csv, y), source.at("y_scale").get<double>(), what + ", " + y);
}

// The series of a manifest figure entry drawn from column `y` of `file`, in drawing order.
std::vector<json> series_from(const json& figure, const std::string& file, const std::string& y) {
  std::vector<json> found;
  for (const json& series : figure.value("series", json::array())) {
    const json& source = series.at("source");
    if (source.is_object() && source.at("file").get<std::string>() == file && source.at("y").get<std::string>() == y)
      found.push_back(series);
  }
  return found;
}

// The markers of a manifest figure entry with this name, in drawing order.
std::vector<json> markers_named(const json& figure, const std::string& name) {
  std::vector<json> found;
  for (const json& marker : figure.value("markers", json::array()))
    if (marker.at("name").get<std::string>() == name) found.push_back(marker);
  return found;
}

// The legend entries of a manifest figure entry that name a dry spot, in legend order.
std::vector<std::string> dry_spot_labels(const json& figure) {
  std::vector<std::string> found;
  for (const json& label : figure.at("legend"))
    if (label.get<std::string>().find("dry spot") != std::string::npos) found.push_back(label.get<std::string>());
  return found;
}

// The names <name> of the p_<name>_Pa columns of a CSV file (gates in timeseries.csv, sensors in sensors.csv),
// in column order.
std::vector<std::string> pressure_names(const Csv& csv) {
  const std::regex pressure("^p_(.+)_Pa$");
  std::vector<std::string> names;
  for (const std::string& column : csv.header) {
    std::smatch m;
    if (std::regex_match(column, m, pressure)) names.push_back(m[1].str());
  }
  return names;
}

// Each pressure column of `csv` drawn as one series of `figure`, named after it, in column order, in kPa.
void expect_one_series_per_pressure_column(const json& figure, const Csv& csv, const std::string& file) {
  const std::vector<std::string> names = pressure_names(csv);
  ASSERT_FALSE(names.empty()) << file << " has no p_<name>_Pa column";
  const json series = figure.value("series", json::array());
  ASSERT_EQ(series.size(), names.size()) << figure.dump(2);
  for (std::size_t k = 0; k < names.size(); ++k) {
    EXPECT_EQ(series[k].at("name").get<std::string>(), names[k]);
    EXPECT_EQ(series[k].at("source").at("file").get<std::string>(), file);
    EXPECT_EQ(series[k].at("source").at("y").get<std::string>(), "p_" + names[k] + "_Pa");
    EXPECT_DOUBLE_EQ(series[k].at("source").at("y_scale").get<double>(), 1e-3) << "drawn in kPa";
    expect_series_is_column(series[k], csv, names[k]);
  }
}

// `column` of timeseries.csv drawn once for each run compared, labelled a and b (the same run twice).
void expect_drawn_for_each_run(const json& figure, const std::string& column, const Csv& ts) {
  std::vector<std::string> labels;
  for (const json& series : series_from(figure, "timeseries.csv", column)) {
    labels.push_back(series.at("run").get<std::string>());
    expect_series_is_column(series, ts, column + ", run " + labels.back());
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"a", "b"})) << column << "\n" << figure.dump(2);
}

// The snapshots particles.pvd lists: (time, file relative to the run directory), in file order.
std::vector<std::pair<double, std::string>> pvd_snapshots(const fs::path& pvd) {
  const std::string text = read_text(pvd);
  const std::regex dataset(R"re(<DataSet[^>]*\btimestep="([^"]+)"[^>]*\bfile="([^"]+)")re");
  std::vector<std::pair<double, std::string>> snapshots;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset); it != std::sregex_iterator(); ++it)
    snapshots.emplace_back(std::stod((*it)[1].str()), (*it)[2].str());
  return snapshots;
}

// Every snapshot panel is a snapshot of the run, at its time, in time order; the last is the run's last
// snapshot, with the resin particles and filled fraction of timeseries.csv's last row (both at the end).
void expect_panels_are_snapshots(const json& figure, const fs::path& run) {
  const std::vector<std::pair<double, std::string>> snapshots = pvd_snapshots(run / "particles.pvd");
  ASSERT_FALSE(snapshots.empty());
  const json& panels = figure.at("panels");
  ASSERT_GE(panels.size(), 1u);
  ASSERT_LE(panels.size(), 5u);
  double previous = -std::numeric_limits<double>::infinity();
  for (const json& panel : panels) {
    const std::string file = panel.at("file").get<std::string>();
    const auto listed = std::find_if(snapshots.begin(), snapshots.end(),
                                     [&](const std::pair<double, std::string>& s) { return s.second == file; });
    ASSERT_NE(listed, snapshots.end()) << file << " is not in particles.pvd";
    const double t = panel.at("time_s").get<double>();
    EXPECT_NEAR(t, listed->first, 1e-12 * std::max(1.0, t)) << file;
    EXPECT_GT(t, previous) << "panels out of time order";
    previous = t;
  }
  const json& last = panels.back();
  EXPECT_EQ(last.at("file").get<std::string>(), snapshots.back().second);
  const Csv ts = read_csv(run / "timeseries.csv");
  ASSERT_FALSE(ts.rows.empty());
  const std::vector<double>& end = ts.rows.back();
  ASSERT_LT(ts.column("resin_particles"), end.size());
  EXPECT_EQ(last.at("resin_particles").get<double>(), end[ts.column("resin_particles")]);
  EXPECT_NEAR(last.at("filled_fraction").get<double>(), end[ts.column("filled_fraction")], 1e-12);
}

// A run and its figures, made once for all the tests of a fixture: `lcmsph run ARGUMENTS --out DIR/run`, then
// `lcmsph plot DIR/run --out DIR/figures`.
class RunFigures {
 public:
  explicit RunFigures(const std::vector<std::string>& run_arguments) {
    std::vector<std::string> arguments = {"run"};
    arguments.insert(arguments.end(), run_arguments.begin(), run_arguments.end());
    arguments.insert(arguments.end(), {"--out", run().string(), "--threads", "1"});
    run_result = run_lcmsph(arguments);
    if (run_result.exit_code == 0) plot_result = run_lcmsph({"plot", run().string(), "--out", figures().string()});
  }
  const TempDir& dir() const { return dir_; }
  fs::path run() const { return dir_.path() / "run"; }
  fs::path figures() const { return dir_.path() / "figures"; }
  json manifest() const { return read_json(figures() / "manifest.json"); }
  json figure(const std::string& name) const { return manifest().at("figures").at(name); }

  CommandResult run_result = {-1, "not run"};
  CommandResult plot_result = {-1, "not plotted"};

 private:
  TempDir dir_;
};

// Darcy case 1 to 2 s: past half filled and resin through the vents, not filled; snapshots every 0.2 s.
class PlotCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    figures_ = new RunFigures({std::string(LCMSPH_EXAMPLES) + "/darcy/case1_single_gate.toml", "--set",
                               "simulation.end_time=2.0", "--set", "output.snapshot_interval=0.2"});
  }
  static void TearDownTestSuite() {
    delete figures_;
    figures_ = nullptr;
  }
  void SetUp() override {
    ASSERT_EQ(figures_->run_result.exit_code, 0) << figures_->run_result.output;
    ASSERT_EQ(figures_->plot_result.exit_code, 0) << figures_->plot_result.output;
  }
  static fs::path run() { return figures_->run(); }
  static RunFigures* figures_;
};
RunFigures* PlotCommand::figures_ = nullptr;

TEST_F(PlotCommand, WritesEveryFigureOfARunAndItsManifest) {
  const json manifest = figures_->manifest();
  EXPECT_EQ(manifest.at("format").get<std::string>(), "lcmsph-figures");
  EXPECT_EQ(manifest.at("version").get<int>(), 1);
  EXPECT_EQ(fs::path(manifest.at("run").get<std::string>()), run());
  std::set<std::string> listed;
  for (const auto& item : manifest.at("figures").items()) listed.insert(item.key());
  // No sensors.png: the case has no sensors.
  EXPECT_EQ(listed, (std::set<std::string>{"snapshots.png", "wetted_fraction.png", "gate_pressure.png",
                                           "fill_time_map.png"}));
  for (const std::string& name : listed) EXPECT_TRUE(is_png(figures_->figures() / name)) << name;
  EXPECT_NE(figures_->plot_result.output.find("manifest.json"), std::string::npos) << figures_->plot_result.output;
}

TEST_F(PlotCommand, TheWettedFractionIsTheTimeSeriesWithItsMarks) {
  const json figure = figures_->figure("wetted_fraction.png");
  const Csv ts = read_csv(run() / "timeseries.csv");
  const std::vector<json> drawn = series_from(figure, "timeseries.csv", "filled_fraction");
  ASSERT_EQ(drawn.size(), 1u) << figure.dump(2);
  EXPECT_DOUBLE_EQ(drawn[0].at("source").at("y_scale").get<double>(), 100.0) << "drawn in per cent";
  expect_series_is_column(drawn[0], ts, "filled_fraction");

  // A mark at each fraction summary.json says was reached, at its time.
  const json summary = read_json(run() / "summary.json");
  std::vector<std::pair<double, double>> reached;  // (fraction, time)
  for (const auto& item : summary.at("time_to_fraction_s").items())
    if (item.value().is_number()) reached.emplace_back(std::stod(item.key()), item.value().get<double>());
  ASSERT_FALSE(reached.empty()) << "the run should reach 50 %";
  const std::vector<json> marks = markers_named(figure, "time_to_fraction");
  ASSERT_EQ(marks.size(), reached.size()) << figure.dump(2);
  for (const json& mark : marks) {
    const double fraction = mark.at("fraction").get<double>();
    const auto entry = std::find_if(reached.begin(), reached.end(), [&](const std::pair<double, double>& r) {
      return std::abs(r.first - fraction) < 1e-12;
    });
    ASSERT_NE(entry, reached.end()) << "no time to " << fraction << " in summary.json";
    EXPECT_DOUBLE_EQ(mark.at("x").get<double>(), entry->second);
    EXPECT_DOUBLE_EQ(mark.at("y").get<double>(), 100 * fraction);
  }

  // The first vent contact: the first row with resin vented.
  const std::size_t vented = ts.column("vented_volume_m2");
  ASSERT_LT(vented, ts.header.size());
  const auto first = std::find_if(ts.rows.begin(), ts.rows.end(), [&](const std::vector<double>& row) {
    return row[vented] > 0;
  });
  ASSERT_NE(first, ts.rows.end()) << "resin should reach a vent by 2 s";
  const std::vector<json> contact = markers_named(figure, "first_vent_contact");
  ASSERT_EQ(contact.size(), 1u) << figure.dump(2);
  EXPECT_DOUBLE_EQ(contact[0].at("x").get<double>(), (*first)[ts.column("time_s")]);
}

TEST_F(PlotCommand, OneGatePressureSeriesPerGate) {
  expect_one_series_per_pressure_column(figures_->figure("gate_pressure.png"), read_csv(run() / "timeseries.csv"),
                                        "timeseries.csv");
}

TEST_F(PlotCommand, TheFillTimeMapHasEveryNode) {
  const json figure = figures_->figure("fill_time_map.png");
  const Csv nodes = read_csv(run() / "fill_time.csv");
  const std::size_t t = nodes.column("fill_time_s");
  ASSERT_LT(t, nodes.header.size());
  const auto wetted = static_cast<std::size_t>(std::count_if(
      nodes.rows.begin(), nodes.rows.end(), [&](const std::vector<double>& row) { return std::isfinite(row[t]); }));
  EXPECT_EQ(figure.at("drawn_as").get<std::string>(), "lattice");
  EXPECT_EQ(figure.at("nodes").get<std::size_t>(), nodes.rows.size());
  EXPECT_EQ(figure.at("wetted_nodes").get<std::size_t>(), wetted);
  EXPECT_EQ(figure.at("dry_nodes").get<std::size_t>(), nodes.rows.size() - wetted);
  EXPECT_GT(figure.at("dry_nodes").get<std::size_t>(), 0u) << "not filled by the end";
  expect_range(figure.at("fill_time_range_s"), finite_range(nodes, "fill_time_s"), 1.0, "fill time");
  EXPECT_TRUE(figure.at("dry_spots").at("outlined").empty());
  EXPECT_TRUE(figure.at("dry_spots").at("marked").empty());
  EXPECT_TRUE(dry_spot_labels(figure).empty()) << "summary.json lists none\n" << figure.dump(2);
}

TEST_F(PlotCommand, TheSnapshotPanelsAreSnapshotsOfTheRun) {
  const json figure = figures_->figure("snapshots.png");
  expect_panels_are_snapshots(figure, run());
  EXPECT_EQ(figure.at("panels").size(), 5u) << "ten snapshots with resin (0.2 to 2 s): five panels";
}

// tools/lcmsph_plot.py cost (the cost figure of docs/performance.md): a run's cost per particle-step is
// its wall time over its particle-steps, against its mean particles per step.
TEST_F(PlotCommand, CostIsTheWallTimeOverTheParticleSteps) {
  const fs::path figures = figures_->dir().path() / "cost";
  const CommandResult r = run_shell("/usr/bin/python3 " + shell_quoted(std::string(LCMSPH_TOOLS_DIR) + "/lcmsph_plot.py") +
                                    " cost " + shell_quoted(run().string()) + " " + shell_quoted(run().string()) +
                                    " --out " + shell_quoted(figures.string()) + " --labels " + shell_quoted("strip a,strip b"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(is_png(figures / "cost_per_particle_step.png")) << r.output;
  const json summary = read_json(run() / "summary.json");
  const json rows = read_json(figures / "cost.json");
  ASSERT_EQ(rows.size(), 2u);
  const double wall = summary.at("wall_s").get<double>(), particle_steps = summary.at("particle_steps").get<double>();
  const double steps = summary.at("steps").get<double>();
  for (const json& row : rows) {
    EXPECT_NEAR(row.at("us_per_particle_step").get<double>(), 1e6 * wall / particle_steps, 1e-9 * 1e6 * wall / particle_steps);
    EXPECT_NEAR(row.at("mean_particles").get<double>(), particle_steps / steps, 1e-9 * particle_steps / steps);
    EXPECT_LE(row.at("mean_particles").get<double>(), summary.at("particles_max").get<double>());
  }
  EXPECT_EQ(rows[1].at("label").get<std::string>(), "strip b");
  // A directory without a run: one line, exit 2.
  const CommandResult bad = run_shell("/usr/bin/python3 " + shell_quoted(std::string(LCMSPH_TOOLS_DIR) + "/lcmsph_plot.py") +
                                      " cost " + shell_quoted(figures.string()) + " --out " + shell_quoted(figures.string()));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

TEST_F(PlotCommand, ComparesRunsAndSaysWhatItDrew) {
  const fs::path figures = figures_->dir().path() / "compare";
  const CommandResult r =
      run_lcmsph({"compare", run().string(), run().string(), "--out", figures.string(), "--labels", "a,b"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"gate_pressure_compare.png", "wetted_fraction_compare.png", "front_shapes_compare.png"})
    EXPECT_TRUE(is_png(figures / name)) << name << "\n" << r.output;
  EXPECT_TRUE(fs::is_regular_file(figures / "compare.json"));

  const json manifest = read_json(figures / "manifest.json");
  EXPECT_EQ(manifest.at("format").get<std::string>(), "lcmsph-figures");
  ASSERT_EQ(manifest.at("runs").size(), 2u);
  EXPECT_EQ(manifest.at("runs")[0].at("label").get<std::string>(), "a");
  EXPECT_EQ(manifest.at("runs")[1].at("label").get<std::string>(), "b");
  const Csv ts = read_csv(run() / "timeseries.csv");
  const json& drawn = manifest.at("figures");
  const std::vector<std::string> gates = pressure_names(ts);
  EXPECT_EQ(drawn.at("gate_pressure_compare.png").at("series").size(), 2 * gates.size());
  for (const std::string& gate : gates)
    expect_drawn_for_each_run(drawn.at("gate_pressure_compare.png"), "p_" + gate + "_Pa", ts);
  expect_drawn_for_each_run(drawn.at("wetted_fraction_compare.png"), "filled_fraction", ts);
  // The same run twice: the same front at the same time.
  const json& fronts = drawn.at("front_shapes_compare.png").at("fronts");
  ASSERT_EQ(fronts.size(), 2u);
  EXPECT_DOUBLE_EQ(fronts[0].at("t_star_s").get<double>(), fronts[1].at("t_star_s").get<double>());
}

// Darcy case 1 to its fill (99 %, about 4.3 s): the corners where the vents meet are still unwetted when it
// stops, and no air is trapped there (summary.json lists no dry spot), so the fill-time map calls none a dry spot.
class FilledRunPlot : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    figures_ = new RunFigures({std::string(LCMSPH_EXAMPLES) + "/darcy/case1_single_gate.toml"});
  }
  static void TearDownTestSuite() {
    delete figures_;
    figures_ = nullptr;
  }
  void SetUp() override {
    ASSERT_EQ(figures_->run_result.exit_code, 0) << figures_->run_result.output;
    ASSERT_EQ(figures_->plot_result.exit_code, 0) << figures_->plot_result.output;
  }
  static RunFigures* figures_;
};
RunFigures* FilledRunPlot::figures_ = nullptr;

TEST_F(FilledRunPlot, NodesNotWettedWithoutTrappedAirAreNotCalledADrySpot) {
  const json summary = read_json(figures_->run() / "summary.json");
  ASSERT_EQ(summary.at("status").get<std::string>(), "filled");
  ASSERT_TRUE(summary.at("dry_spots").empty()) << summary.at("dry_spots").dump(2);
  const json map = figures_->figure("fill_time_map.png");
  ASSERT_GT(map.at("dry_nodes").get<std::size_t>(), 0u) << "the vent corners are not wetted at 99 %";
  EXPECT_EQ(map.at("legend").back().get<std::string>(), "not wetted when the run stopped") << map.dump(2);
  EXPECT_TRUE(dry_spot_labels(map).empty()) << map.dump(2);
}

// The plate closed all round, filled from both ends at 1 bar, to 1 s: the air in the middle is trapped in a
// dry spot that lasts; a sensor near the left gate is wetted, one in the middle never.
class TrappedAirPlot : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const fs::path file = dir_->path() / "closed_plate_sensors.toml";
    std::ofstream(file) << read_text(fs::path(LCMSPH_EXAMPLES) / "air/closed_plate.toml")
                        << "\n[[sensor]]\nname = \"near_left\"\nat = [0.02, 0.02]\n"
                        << "\n[[sensor]]\nname = \"middle\"\nat = [0.05, 0.02]\n";
    figures_ = new RunFigures({file.string(), "--set", "simulation.end_time=1.0", "--set",
                               "output.snapshot_interval=0.25"});
  }
  static void TearDownTestSuite() {
    delete figures_;
    figures_ = nullptr;
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override {
    ASSERT_EQ(figures_->run_result.exit_code, 0) << figures_->run_result.output;
    ASSERT_EQ(figures_->plot_result.exit_code, 0) << figures_->plot_result.output;
  }
  static fs::path run() { return figures_->run(); }
  static TempDir* dir_;
  static RunFigures* figures_;
};
TempDir* TrappedAirPlot::dir_ = nullptr;
RunFigures* TrappedAirPlot::figures_ = nullptr;

TEST_F(TrappedAirPlot, OneGatePressureSeriesPerGate) {
  expect_one_series_per_pressure_column(figures_->figure("gate_pressure.png"), read_csv(run() / "timeseries.csv"),
                                        "timeseries.csv");
}

TEST_F(TrappedAirPlot, TheSensorsAreSensorsCsvWithTheirFirstWetting) {
  const json figure = figures_->figure("sensors.png");
  expect_one_series_per_pressure_column(figure, read_csv(run() / "sensors.csv"), "sensors.csv");
  const json sensors = read_json(run() / "summary.json").at("sensors");
  std::size_t wetted = 0;
  for (const auto& item : sensors.items()) {
    const json& first_wet = item.value().at("first_wet_s");
    std::vector<json> marks;
    for (const json& mark : markers_named(figure, "first_wet"))
      if (mark.at("sensor").get<std::string>() == item.key()) marks.push_back(mark);
    if (first_wet.is_null()) {
      EXPECT_TRUE(marks.empty()) << item.key() << " is never wetted";
      continue;
    }
    ++wetted;
    ASSERT_EQ(marks.size(), 1u) << item.key() << "\n" << figure.dump(2);
    EXPECT_DOUBLE_EQ(marks[0].at("x").get<double>(), first_wet.get<double>()) << item.key();
  }
  EXPECT_EQ(wetted, 1u) << "near_left wetted, middle not";
  EXPECT_EQ(markers_named(figure, "first_wet").size(), wetted);
}

TEST_F(TrappedAirPlot, TheDrySpotsAreOnTheMapAndOnTheSnapshots) {
  const json spots = read_json(run() / "summary.json").at("dry_spots");
  std::vector<int> lasting, filled;  // numbered from 1, as on the figures
  for (std::size_t k = 0; k < spots.size(); ++k)
    (spots[k].at("filled_s").is_null() ? lasting : filled).push_back(static_cast<int>(k) + 1);
  ASSERT_FALSE(lasting.empty()) << "the trapped air should last to the end: " << spots.dump(2);

  const json map = figures_->figure("fill_time_map.png");
  EXPECT_EQ(map.at("dry_spots").at("outlined").get<std::vector<int>>(), lasting);
  EXPECT_EQ(map.at("dry_spots").at("marked").get<std::vector<int>>(), filled);
  const Csv nodes = read_csv(run() / "fill_time.csv");
  const std::size_t t = nodes.column("fill_time_s");
  ASSERT_LT(t, nodes.header.size());
  const auto dry = static_cast<std::size_t>(std::count_if(
      nodes.rows.begin(), nodes.rows.end(), [&](const std::vector<double>& row) { return !std::isfinite(row[t]); }));
  EXPECT_EQ(map.at("dry_nodes").get<std::size_t>(), dry);
  EXPECT_EQ(map.at("nodes").get<std::size_t>(), nodes.rows.size());
  std::vector<std::string> labels = {"dry spot at the end (area, air pressure)"};
  if (!filled.empty()) labels.push_back("dry spot filled before the end (where it was trapped)");
  EXPECT_EQ(dry_spot_labels(map), labels) << map.dump(2);

  // On each snapshot, the spots there at its time: formed, and not yet filled.
  const json snapshots = figures_->figure("snapshots.png");
  expect_panels_are_snapshots(snapshots, run());
  for (const json& panel : snapshots.at("panels")) {
    const double time = panel.at("time_s").get<double>();
    std::vector<int> there;
    for (std::size_t k = 0; k < spots.size(); ++k) {
      const json& filled_at = spots[k].at("filled_s");
      if (spots[k].at("formed_s").get<double>() <= time && (filled_at.is_null() || filled_at.get<double>() > time))
        there.push_back(static_cast<int>(k) + 1);
    }
    EXPECT_EQ(panel.at("dry_spots").get<std::vector<int>>(), there) << "t = " << time;
  }
}

TEST(PlotCommandErrors, AMissingRunDirectoryIsOneLineAndExitTwo) {
  TempDir dir;
  const CommandResult r = run_lcmsph({"plot", (dir.path() / "no_such_run").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "more than one line:\n" << r.output;
}

TEST(PlotCommandErrors, ADirectoryWithoutResultsIsOneLineAndExitTwo) {
  TempDir dir;
  const CommandResult r = run_lcmsph({"plot", dir.path().string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("timeseries.csv"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "more than one line:\n" << r.output;
}

// A run directory from an lcmsph that did not write geometry.json: the tools do not read the case file.
TEST(PlotCommandErrors, ARunWithoutGeometryJsonIsOneLineAndExitTwo) {
  TempDir dir;
  std::ofstream(dir.path() / "timeseries.csv") << "time_s,filled_fraction\n0,0\n0.1,0.5\n";
  std::ofstream(dir.path() / "case.toml") << "[simulation]\nend_time = 0.1\n";
  const std::string run = dir.path().string();
  for (const std::vector<std::string>& arguments :
       {std::vector<std::string>{"plot", run},
        std::vector<std::string>{"compare", run, run, "--out", (dir.path() / "compare").string()}}) {
    const CommandResult r = run_lcmsph(arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments[0] << ": " << r.output;
    EXPECT_NE(r.output.find("no geometry.json"), std::string::npos) << arguments[0] << ": " << r.output;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << arguments[0] << ": more than one line:\n" << r.output;
  }
}

}  // namespace
