#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "case/case_loader.hpp"
#include "solvers/case_checks.hpp"
#include "case/did_you_mean.hpp"

namespace lcmsph {
namespace {

// A case that sets every key to something other than its default, one section per string so
// tests can leave sections out.
constexpr std::string_view kHeader = "# lcmsph test case: a 15 cm channel\n";
constexpr std::string_view kSimulation = R"([simulation]
solver = "wcsph"
dimension = 2
end_time = 1.6
output_interval = 0.01
fill_threshold = 0.95
gravity = [0.0, -9.81]
)";
constexpr std::string_view kResin = R"(
[resin]
viscosity = 0.1   # Pa s
density = 1400
surface_tension = 0.035
contact_angle = 40
)";
constexpr std::string_view kPreform = R"(
[preform]
porosity = 0.5
permeability = 1e-9
forchheimer = 0.55
)";
constexpr std::string_view kCapillary = R"(
[capillary]
pressure = "auto"
)";
constexpr std::string_view kSph = R"(
[sph]
spacing = 1e-3
smoothing_ratio = 2.0
kernel = "wendland_c2"
max_density_variation = 0.02
sound_speed = 230.0
time_step = 1e-6
cfl = 0.3
darcy = "smoothed"
viscosity = "off"
wall_layers = 2
)";
constexpr std::string_view kMold = R"(
[mold]
outline = [[0.0, 0.0], [0.15, 0.0], [0.15, 0.004], [0.0, 0.004]]

[[mold.hole]]
centre = [0.02, 0.002]
radius = 0.001

[[mold.hole]]
points = [[0.1, 0.001], [0.11, 0.001], [0.105, 0.003]]
)";
constexpr std::string_view kGates = R"(
[[gate]]
name = "inlet"
from = [0.0, 0.0]
to = [0.0, 0.004]
velocity = 0.1

[[gate]]
name = "side-2"
from = [0.05, 0.004]
to = [0.06, 0.004]
velocity = 0.05
)";
constexpr std::string_view kVents = R"(
[[vent]]
name = "outlet"
from = [0.15, 0.0]
to = [0.15, 0.004]
)";
constexpr std::string_view kOutput = R"(
[output]
snapshots = false
snapshot_interval = 0.05
)";

const std::vector<std::string_view> kAllSections = {kHeader, kSimulation, kResin, kPreform, kCapillary,
                                                    kSph,    kMold,       kGates, kVents,   kOutput};

std::string full_case() {
  std::string text;
  for (const auto section : kAllSections) text += section;
  return text;
}

std::string case_without(std::string_view left_out) {
  std::string text;
  for (const auto section : kAllSections) {
    if (section != left_out) text += section;
  }
  return text;
}

// Only the required keys; integers where reals are expected, on purpose.
constexpr std::string_view kMinimalCase = R"([simulation]
end_time = 1
output_interval = 0.1

[resin]
viscosity = 0.2
density = 1000

[preform]
porosity = 0.6
permeability = 2e-10

[sph]
spacing = 0.002

[mold]
outline = [[0, 0], [1, 0], [1, 1]]

[[gate]]
name = "in"
from = [0, 0]
to = [0, 1]
velocity = 1
)";

// The text with a newline in front, so that the first line can be found as "\nLINE\n" too.
std::string padded(const std::string& text) {
  return "\n" + text;
}

// 1-based number of the first line that is exactly `line`; the line must be there.
int line_number_of(const std::string& text, std::string_view line) {
  const std::string lines = padded(text);
  const auto at = lines.find("\n" + std::string(line) + "\n");
  EXPECT_NE(at, std::string::npos) << "no line '" << line << "' in the test case";
  if (at == std::string::npos) return -1;
  return 1 + static_cast<int>(std::count(lines.begin(), lines.begin() + static_cast<long>(at), '\n'));
}

// `text` with its first line `line` replaced by `replacement` ("" leaves the line empty, so the
// numbers of the other lines stay).
std::string replaced(const std::string& text, std::string_view line, std::string_view replacement) {
  std::string lines = padded(text);
  const std::string needle = "\n" + std::string(line) + "\n";
  const auto at = lines.find(needle);
  EXPECT_NE(at, std::string::npos) << "no line '" << line << "' in the test case";
  if (at != std::string::npos) lines.replace(at, needle.size(), "\n" + std::string(replacement) + "\n");
  return lines.substr(1);
}

// Every field of a Case as text: equal descriptions mean equal cases (doubles written exactly).
std::string describe(const Case& c) {
  const auto point = [](Vec2 p) { return fmt::format("({}, {})", p.x, p.y); };
  const auto polygon = [&](const Polygon& p) {
    std::string text;
    for (const Vec2 v : p.points) text += point(v);
    return text;
  };
  const auto optional = [](const std::optional<double>& x) { return x ? fmt::format("{}", *x) : "none"; };
  std::string text = fmt::format(
      "simulation {} {} {} {} {} {}\nresin {} {} {} {}\npreform {} {} {}\ncapillary {} {}\n",
      solver_name(c.simulation.solver), c.simulation.dimension, c.simulation.end_time, c.simulation.output_interval,
      c.simulation.fill_threshold, point(c.simulation.gravity), c.resin.viscosity, c.resin.density,
      c.resin.surface_tension, c.resin.contact_angle_deg, c.preform.porosity, c.preform.permeability,
      c.preform.forchheimer, static_cast<int>(c.capillary.mode), c.capillary.pressure);
  text += fmt::format("sph {} {} {} {} {} {} {} {} {} {}\n", c.sph.spacing, c.sph.smoothing_ratio,
                      static_cast<int>(c.sph.kernel), c.sph.max_density_variation,
                      optional(c.sph.sound_speed), optional(c.sph.time_step), c.sph.cfl,
                      static_cast<int>(c.sph.darcy), static_cast<int>(c.sph.viscosity), c.sph.wall_layers);
  text += "outline " + polygon(c.mold.outline) + "\n";
  for (const auto& hole : c.mold.polygon_holes) text += "polygon hole " + polygon(hole) + "\n";
  for (const auto& hole : c.mold.circle_holes) {
    text += fmt::format("circle hole {} {} '{}'\n", point(hole.centre), hole.radius, hole.name);
  }
  for (const auto& g : c.gates) {
    text += fmt::format("gate {} {} {} hole {} drive {} {} {}\n", g.name, point(g.from), point(g.to), g.hole,
                        static_cast<int>(g.drive), g.velocity, g.pressure);
  }
  text += fmt::format("darcy {} {} {} {} {}\n", c.darcy.courant, static_cast<int>(c.darcy.linear_solver),
                      c.darcy.tolerance, c.darcy.shifting, optional(c.darcy.max_time_step));
  for (const auto& v : c.vents) text += fmt::format("vent {} {} {}\n", v.name, point(v.from), point(v.to));
  text += fmt::format("output {} {}\n", c.output.snapshots, c.output.snapshot_interval);
  return text;
}

// The message of the CaseError that loading throws, or a note that none was thrown.
std::string load_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load_checked_case_from_string(text, "case.toml", overrides);  // the reader, then the checks after it
  } catch (const CaseError& error) {
    return error.what();
  }
  return "(no CaseError thrown)";
}

TEST(CaseLoader, FullCaseFillsEveryField) {
  const Case c = load_case_from_string(full_case(), "channel.toml");
  EXPECT_EQ(c.source_path, "channel.toml");
  EXPECT_EQ(c.simulation.solver, SolverKind::wcsph);
  EXPECT_EQ(c.simulation.dimension, 2);
  EXPECT_EQ(c.simulation.end_time, 1.6);
  EXPECT_EQ(c.simulation.output_interval, 0.01);
  EXPECT_EQ(c.simulation.fill_threshold, 0.95);
  EXPECT_EQ(c.simulation.gravity.y, -9.81);
  EXPECT_EQ(c.resin.viscosity, 0.1);
  EXPECT_EQ(c.resin.density, 1400.0);
  EXPECT_EQ(c.resin.surface_tension, 0.035);
  EXPECT_EQ(c.resin.contact_angle_deg, 40.0);
  EXPECT_EQ(c.preform.porosity, 0.5);
  EXPECT_EQ(c.preform.permeability, 1e-9);
  EXPECT_EQ(c.preform.forchheimer, 0.55);
  EXPECT_EQ(c.capillary.mode, CapillaryMode::automatic);
  EXPECT_EQ(c.sph.spacing, 1e-3);
  EXPECT_EQ(c.sph.smoothing_ratio, 2.0);
  EXPECT_EQ(c.sph.kernel, KernelType::wendland_c2);
  EXPECT_EQ(c.sph.max_density_variation, 0.02);
  EXPECT_EQ(c.sph.sound_speed, 230.0);
  EXPECT_EQ(c.sph.time_step, 1e-6);
  EXPECT_EQ(c.sph.cfl, 0.3);
  EXPECT_EQ(c.sph.darcy, DarcyForm::smoothed);
  EXPECT_EQ(c.sph.viscosity, ViscosityForm::off);
  EXPECT_EQ(c.sph.wall_layers, 2);
  ASSERT_EQ(c.mold.outline.points.size(), 4u);
  EXPECT_EQ(c.mold.outline.points[2].x, 0.15);
  EXPECT_EQ(c.mold.outline.points[2].y, 0.004);
  ASSERT_EQ(c.mold.circle_holes.size(), 1u);
  EXPECT_EQ(c.mold.circle_holes[0].centre.x, 0.02);
  EXPECT_EQ(c.mold.circle_holes[0].radius, 0.001);
  ASSERT_EQ(c.mold.polygon_holes.size(), 1u);
  EXPECT_EQ(c.mold.polygon_holes[0].points.size(), 3u);
  ASSERT_EQ(c.gates.size(), 2u);
  EXPECT_EQ(c.gates[0].name, "inlet");
  EXPECT_EQ(c.gates[0].to.y, 0.004);
  EXPECT_EQ(c.gates[0].velocity, 0.1);
  EXPECT_EQ(c.gates[1].name, "side-2");
  ASSERT_EQ(c.vents.size(), 1u);
  EXPECT_EQ(c.vents[0].name, "outlet");
  EXPECT_EQ(c.vents[0].from.x, 0.15);
  EXPECT_FALSE(c.output.snapshots);
  EXPECT_EQ(c.output.snapshot_interval, 0.05);
}

TEST(CaseLoader, MinimalCaseGetsDocumentedDefaults) {
  const Case c = load_case_from_string(std::string(kMinimalCase), "minimal.toml");
  EXPECT_EQ(c.simulation.end_time, 1.0);  // integer accepted for a real
  EXPECT_EQ(c.simulation.fill_threshold, 0.99);
  EXPECT_EQ(c.simulation.gravity.x, 0.0);
  EXPECT_EQ(c.simulation.gravity.y, 0.0);
  EXPECT_EQ(c.resin.surface_tension, 0.0);
  EXPECT_EQ(c.resin.contact_angle_deg, 0.0);
  EXPECT_EQ(c.preform.forchheimer, 0.0);
  EXPECT_EQ(c.capillary.mode, CapillaryMode::off);
  EXPECT_EQ(c.sph.smoothing_ratio, 1.5);
  EXPECT_EQ(c.sph.kernel, KernelType::quartic);
  EXPECT_EQ(c.sph.max_density_variation, 0.01);
  EXPECT_FALSE(c.sph.sound_speed.has_value());
  EXPECT_FALSE(c.sph.time_step.has_value());
  EXPECT_EQ(c.sph.cfl, 0.25);
  EXPECT_EQ(c.sph.darcy, DarcyForm::local);
  EXPECT_EQ(c.sph.viscosity, ViscosityForm::strain_rate);
  EXPECT_EQ(c.sph.wall_layers, 0);
  EXPECT_TRUE(c.mold.circle_holes.empty());
  EXPECT_TRUE(c.mold.polygon_holes.empty());
  EXPECT_TRUE(c.vents.empty());
  EXPECT_TRUE(c.output.snapshots);
  EXPECT_EQ(c.output.snapshot_interval, 0.0);
  EXPECT_EQ(c.gates.at(0).velocity, 1.0);
}

TEST(CaseLoader, TomlTextParsesBackToTheSameCase) {
  for (const std::string& text : {full_case(), std::string(kMinimalCase)}) {
    const Case first = load_case_from_string(text, "case.toml");
    const Case second = load_case_from_string(first.toml_text, "case.toml");
    EXPECT_EQ(describe(second), describe(first)) << first.toml_text;
    EXPECT_EQ(second.toml_text, first.toml_text);  // writing is a fixed point
  }
}

TEST(CaseLoader, TomlTextIsReadableTomlWithTheUsersComments) {
  const Case c = load_case_from_string(full_case(), "case.toml");
  EXPECT_NE(c.toml_text.find("viscosity = 0.1\n"), std::string::npos) << c.toml_text;  // not 0.1000..01
  EXPECT_NE(c.toml_text.find("# Pa s\n"), std::string::npos) << c.toml_text;
  EXPECT_NE(c.toml_text.find("[[gate]]\nname = \"inlet\""), std::string::npos) << c.toml_text;
  EXPECT_NE(c.toml_text.find("[[mold.hole]]"), std::string::npos) << c.toml_text;
  // Documented order, not alphabetical: [simulation] before [resin] before [sph].
  EXPECT_LT(c.toml_text.find("[simulation]"), c.toml_text.find("[resin]"));
  EXPECT_LT(c.toml_text.find("[resin]"), c.toml_text.find("[sph]"));
}

TEST(CaseLoader, CenterSpellingIsAccepted) {
  const std::string text = replaced(full_case(), "centre = [0.02, 0.002]", "center = [0.03, 0.002]");
  const Case c = load_case_from_string(text, "case.toml");
  ASSERT_EQ(c.mold.circle_holes.size(), 1u);
  EXPECT_EQ(c.mold.circle_holes[0].centre.x, 0.03);
}

TEST(CaseLoader, CapillaryPressureNumberIsFixedMode) {
  const Case c = load_case_from_string(replaced(full_case(), "pressure = \"auto\"", "pressure = -1500"), "c");
  EXPECT_EQ(c.capillary.mode, CapillaryMode::fixed);
  EXPECT_EQ(c.capillary.pressure, -1500.0);
}

TEST(CaseLoader, OverridesReplaceValuesAndCreateTables) {
  const Case c = load_case_from_string(
      std::string(kMinimalCase), "minimal.toml",
      {"resin.viscosity=0.3", "sph.time_step=2e-6", "resin.surface_tension=0.03",
       "capillary.pressure=auto",  // bare word: no [capillary] yet
       "sph.kernel=wendland_c2", "sph.darcy=\"smoothed\"", "simulation.gravity=[0, -9.81]",
       "output.snapshots=false", "gate.in.velocity=0.25", "resin.density = 1200"});
  EXPECT_EQ(c.resin.viscosity, 0.3);
  EXPECT_EQ(c.sph.time_step, 2e-6);
  EXPECT_EQ(c.capillary.mode, CapillaryMode::automatic);
  EXPECT_EQ(c.sph.kernel, KernelType::wendland_c2);
  EXPECT_EQ(c.sph.darcy, DarcyForm::smoothed);
  EXPECT_EQ(c.simulation.gravity.y, -9.81);
  EXPECT_FALSE(c.output.snapshots);
  EXPECT_EQ(c.gates.at(0).velocity, 0.25);
  EXPECT_EQ(c.resin.density, 1200.0);
}

TEST(CaseLoader, OverridesAddressGatesAndVentsByNameAndApplyInOrder) {
  const Case c = load_case_from_string(
      full_case(), "case.toml",
      {"gate.side-2.velocity=0.5", "vent.outlet.from=[0.15, 0.001]", "gate.inlet.name=main",
       "gate.main.velocity=0.7", "resin.viscosity=0.2", "resin.viscosity=0.4"});
  EXPECT_EQ(c.gates.at(0).name, "main");
  EXPECT_EQ(c.gates.at(0).velocity, 0.7);
  EXPECT_EQ(c.gates.at(1).velocity, 0.5);
  EXPECT_EQ(c.vents.at(0).from.y, 0.001);
  EXPECT_EQ(c.resin.viscosity, 0.4);  // the later override wins
}

TEST(CaseLoader, TomlTextIsTheCaseAsRunWithOverrides) {
  const Case overridden = load_case_from_string(full_case(), "case.toml", {"resin.viscosity=0.2"});
  const Case reread = load_case_from_string(overridden.toml_text, "case.toml");
  EXPECT_EQ(reread.resin.viscosity, 0.2);
  EXPECT_EQ(describe(reread), describe(overridden));
  // The replaced value keeps its comment and says where it came from.
  EXPECT_NE(overridden.toml_text.find("# Pa s\n# set by --set resin.viscosity=0.2\nviscosity = 0.2\n"),
            std::string::npos)
      << overridden.toml_text;
}

TEST(CaseLoader, LoadsFromFileAndRecordsThePath) {
  const std::filesystem::path path = std::filesystem::path(testing::TempDir()) / "lcmsph_case_loader.toml";
  std::ofstream(path) << full_case();
  const Case c = load_case(path.string(), {"sph.cfl=0.5"});
  std::filesystem::remove(path);
  EXPECT_EQ(c.source_path, path.string());
  EXPECT_EQ(c.sph.cfl, 0.5);
  EXPECT_EQ(describe(load_case_from_string(full_case(), "x", {"sph.cfl=0.5"})), describe(c));
}

TEST(CaseLoader, MissingFileIsOneClearLine) {
  try {
    load_case("/nonexistent/lcmsph/case.toml");
    FAIL() << "no CaseError thrown";
  } catch (const CaseError& error) {
    EXPECT_STREQ(error.what(), "/nonexistent/lcmsph/case.toml: cannot open case file");
  }
}

// One line of the full case replaced by a malformed one. In `expected`, "{}" stands for the line
// number of `anchor` in the full case (the replaced line itself when anchor is empty), so the tests
// check that the message points at the right line.
struct MalformedLine {
  std::string_view line;
  std::string_view replacement;
  std::string_view expected;
  std::string_view anchor = {};
};

const std::vector<MalformedLine> kMalformedLines = {
    // unknown keys and tables
    {"viscosity = 0.1   # Pa s", "viscositty = 0.1",
     "case.toml:{}: key 'resin.viscositty': unknown key, did you mean 'viscosity'?"},
    {"cfl = 0.3", "visc = 0.3", "case.toml:{}: key 'sph.visc': unknown key, did you mean 'viscosity'?"},
    {"cfl = 0.3", "flux = 0.3", "case.toml:{}: key 'sph.flux': unknown key"},
    {"[output]", "[outptu]", "case.toml:{}: key 'outptu': unknown table, did you mean 'output'?"},
    {"# lcmsph test case: a 15 cm channel", "end_time = 1.6",
     "case.toml:{}: key 'end_time': keys belong in a table, did you mean 'simulation.end_time'?"},
    {"velocity = 0.1", "velocty = 0.1",
     "case.toml:{}: key 'gate.inlet.velocty': unknown key, did you mean 'velocity'?"},
    {"radius = 0.001", "raduis = 0.001",
     "case.toml:{}: key 'mold.hole[1].raduis': unknown key, did you mean 'radius'?"},
    // missing required keys: reported at the table that should hold them
    {"density = 1400", "", "case.toml:{}: key 'resin.density': required key is missing", "[resin]"},
    {"end_time = 1.6", "", "case.toml:{}: key 'simulation.end_time': required key is missing",
     "[simulation]"},
    {"velocity = 0.1", "", "case.toml:{}: key 'gate.inlet.velocity': required key is missing", "[[gate]]"},
    {"name = \"inlet\"", "", "case.toml:{}: key 'gate[1].name': required key is missing", "[[gate]]"},
    {"radius = 0.001", "", "case.toml:{}: key 'mold.hole[1].radius': required key is missing",
     "[[mold.hole]]"},
    // wrong types
    {"viscosity = 0.1   # Pa s", "viscosity = \"thick\"",
     "case.toml:{}: key 'resin.viscosity': expected a number, found a string (\"thick\")"},
    {"wall_layers = 2", "wall_layers = 2.5",
     "case.toml:{}: key 'sph.wall_layers': expected an integer, found a floating-point number (2.5)"},
    {"snapshots = false", "snapshots = \"no\"",
     "case.toml:{}: key 'output.snapshots': expected true or false, found a string (\"no\")"},
    {"gravity = [0.0, -9.81]", "gravity = -9.81",
     "case.toml:{}: key 'simulation.gravity': expected a point [x, y], found a floating-point number "
     "(-9.81)"},
    {"[[vent]]", "[vent]", "case.toml:{}: key 'vent': expected an array of tables [[vent]], found a table"},
    {"permeability = 1e-9", "permeability = [[1e-9, 0.0], [0.0, 1e-9]]",
     "case.toml:{}: key 'preform.permeability': give K1 in m^2 as one number, and K2 and the angle of K1 as "
     "permeability_2 and angle (degrees from x)"},
    // points and polygons
    {"from = [0.0, 0.0]", "from = [0.0, 0.0, 0.0]",
     "case.toml:{}: key 'gate.inlet.from': expected a point [x, y], found an array of 3 elements"},
    {"to = [0.0, 0.004]", "to = [0.0, \"top\"]",
     "case.toml:{}: key 'gate.inlet.to': expected a point [x, y] of two finite numbers, but y is a string "
     "(\"top\")"},
    {"outline = [[0.0, 0.0], [0.15, 0.0], [0.15, 0.004], [0.0, 0.004]]",
     "outline = [[0.0, 0.0], [0.15, 0.0]]",
     "case.toml:{}: key 'mold.outline': a polygon needs at least 3 points, found 2"},
    {"outline = [[0.0, 0.0], [0.15, 0.0], [0.15, 0.004], [0.0, 0.004]]",
     "outline = [[0.0, 0.0], [0.15, 0.0], [0.15], [0.0, 0.004]]",
     "case.toml:{}: key 'mold.outline[3]': expected a point [x, y], found an array of 1 element"},
    // non-physical values
    {"porosity = 0.5", "porosity = 1.5", "case.toml:{}: key 'preform.porosity': must be in (0, 1], got 1.5"},
    {"porosity = 0.5", "porosity = 0", "case.toml:{}: key 'preform.porosity': must be in (0, 1], got 0"},
    {"permeability = 1e-9", "permeability = -1e-9",
     "case.toml:{}: key 'preform.permeability': must be > 0, got -1e-09"},
    {"viscosity = 0.1   # Pa s", "viscosity = 0", "case.toml:{}: key 'resin.viscosity': must be > 0, got 0"},
    {"contact_angle = 40", "contact_angle = 200",
     "case.toml:{}: key 'resin.contact_angle': must be in [0, 180], got 200"},
    {"surface_tension = 0.035", "surface_tension = -0.01",
     "case.toml:{}: key 'resin.surface_tension': must be >= 0"},
    {"end_time = 1.6", "end_time = inf",
     "case.toml:{}: key 'simulation.end_time': expected a finite number, found inf"},
    {"output_interval = 0.01", "output_interval = 2",
     "case.toml:{}: key 'simulation.output_interval': must be <= simulation.end_time (1.6), got 2"},
    {"smoothing_ratio = 2.0", "smoothing_ratio = 0.5",
     "case.toml:{}: key 'sph.smoothing_ratio': must be in [1, 3], got 0.5"},
    {"max_density_variation = 0.02", "max_density_variation = 0.2",
     "case.toml:{}: key 'sph.max_density_variation': must be in (0, 0.1], got 0.2"},
    {"sound_speed = 230.0", "sound_speed = 0", "case.toml:{}: key 'sph.sound_speed': must be > 0, got 0"},
    {"wall_layers = 2", "wall_layers = -1", "case.toml:{}: key 'sph.wall_layers': must be >= 0, got -1"},
    {"velocity = 0.05", "velocity = -0.05",
     "case.toml:{}: key 'gate.side-2.velocity': must be > 0, got -0.05"},
    {"snapshot_interval = 0.05", "snapshot_interval = -1",
     "case.toml:{}: key 'output.snapshot_interval': must be >= 0"},
    // enumerations
    {"solver = \"wcsph\"", "solver = \"isph\"",
     "case.toml:{}: key 'simulation.solver': unknown value \"isph\", accepted values: \"wcsph\", \"darcy\", \"darcy_cv\""},
    {"solver = \"wcsph\"", "solver = \"darcey\"",
     "case.toml:{}: key 'simulation.solver': unknown value \"darcey\", accepted values: \"wcsph\", \"darcy\", "
     "\"darcy_cv\", did you mean 'darcy'?"},
    // what the weakly compressible solver cannot do
    {"velocity = 0.1", "pressure = 1e5",
     "case.toml:{}: key 'gate.inlet.pressure': pressure-driven gates need simulation.solver = \"darcy\" or "
     "\"darcy_cv\" (the weakly compressible solver has constant-velocity gates on the outline only)"},
    {"dimension = 2", "dimension = 4",
     "case.toml:{}: key 'simulation.dimension': must be 2 or 3, got 4"},
    // a 2D mold's outline in a 3D case
    {"dimension = 2", "dimension = 3",
     "case.toml:{}: key 'mold.outline': a 3D part is given by its CAD file (mold.file); outline and holes are for "
     "2D molds",
     "outline = [[0.0, 0.0], [0.15, 0.0], [0.15, 0.004], [0.0, 0.004]]"},
    {"kernel = \"wendland_c2\"", "kernel = \"quartc\"",
     "case.toml:{}: key 'sph.kernel': unknown value \"quartc\", "
     "accepted values: \"quartic\", \"wendland_c2\", did you mean 'quartic'?"},
    {"pressure = \"auto\"", "pressure = \"sometimes\"",
     "case.toml:{}: key 'capillary.pressure': unknown value \"sometimes\", "
     "accepted values: \"off\", \"auto\" or a pressure in Pa"},
    {"surface_tension = 0.035", "surface_tension = 0",
     "case.toml:{}: key 'capillary.pressure': \"auto\" requires resin.surface_tension > 0",
     "pressure = \"auto\""},
    // holes
    {"radius = 0.001", "points = [[0.0, 0.0], [0.01, 0.0], [0.0, 0.01]]",
     "case.toml:{}: key 'mold.hole[1].points': give either centre and radius (a circle) or points (a "
     "polygon), not both"},
    {"radius = 0.001", "center = [0.02, 0.002]",
     "case.toml:{}: key 'mold.hole[1].center': give 'centre' or 'center', not both"},
    // names of gates and vents
    {"name = \"outlet\"", "name = \"inlet\"",
     "case.toml:{}: key 'vent.inlet.name': duplicate name 'inlet', names must be unique among gates and "
     "vents"},
    {"name = \"side-2\"", "name = \"inlet\"", "case.toml:{}: key 'gate.inlet.name': duplicate name 'inlet'"},
    {"name = \"inlet\"", "name = \"in let\"",
     "case.toml:{}: key 'gate[1].name': \"in let\" is not a valid name, use only letters, digits, '_' and "
     "'-'"},
    // TOML syntax
    {"viscosity = 0.1   # Pa s", "viscosity = ", "case.toml:{}: TOML syntax error: missing value"},
    {"density = 1400", "viscosity = 0.2",
     "case.toml:{}: TOML syntax error: value (\"viscosity\") already exists."},
};

TEST(CaseLoader, MalformedLinesAreReportedWithFileLineAndKey) {
  for (const MalformedLine& row : kMalformedLines) {
    const std::string text = replaced(full_case(), row.line, row.replacement);
    const std::string_view anchor = row.anchor.empty() ? row.line : row.anchor;
    const std::string expected = fmt::format(fmt::runtime(row.expected), line_number_of(full_case(), anchor));
    const std::string message = load_error(text);
    EXPECT_NE(message.find(expected), std::string::npos)
        << "replacing '" << row.line << "' by '" << row.replacement << "'\n  expected: " << expected
        << "\n  got:      " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
  }
}

// ---------------------------------------------------------------------------------------------
// The Darcy solver's case: [darcy], named holes, a pressure gate round a circle hole.

// Holes: an unnamed circle, a named polygon, then the named circle "port", which is circle hole 1.
constexpr std::string_view kDarcyCase = R"([simulation]
solver = "darcy"
end_time = 10
output_interval = 0.5

[resin]
viscosity = 0.1
density = 1100

[preform]
porosity = 0.5
permeability = 1e-10

[sph]
spacing = 0.001

[darcy]
courant = 0.4
linear_solver = "amg"
tolerance = 1e-6
shifting = 1.5
max_time_step = 0.01

[mold]
outline = [[0.0, 0.0], [0.1, 0.0], [0.1, 0.06], [0.0, 0.06]]

[[mold.hole]]
centre = [0.02, 0.03]
radius = 0.003

[[mold.hole]]
name = "insert"
points = [[0.08, 0.01], [0.09, 0.01], [0.085, 0.02]]

[[mold.hole]]
name = "port"
centre = [0.05, 0.03]
radius = 0.004

[[gate]]
name = "centre"
hole = "port"
pressure = 2e5

[[gate]]
name = "edge"
from = [0.0, 0.0]
to = [0.0, 0.02]
velocity = 0.01

[[vent]]
name = "out"
from = [0.1, 0.0]
to = [0.1, 0.06]
)";

TEST(CaseLoader, DarcyCaseFillsEveryField) {
  const Case c = load_case_from_string(std::string(kDarcyCase), "darcy.toml");
  EXPECT_EQ(c.simulation.solver, SolverKind::darcy);
  EXPECT_EQ(c.darcy.courant, 0.4);
  EXPECT_EQ(c.darcy.linear_solver, LinearSolverKind::amg);
  EXPECT_EQ(c.darcy.tolerance, 1e-6);
  EXPECT_EQ(c.darcy.shifting, 1.5);
  EXPECT_EQ(c.darcy.max_time_step, 0.01);
  ASSERT_EQ(c.mold.circle_holes.size(), 2u);
  EXPECT_EQ(c.mold.circle_holes[0].name, "");
  EXPECT_EQ(c.mold.circle_holes[1].name, "port");
  EXPECT_EQ(c.mold.polygon_holes.size(), 1u);
  ASSERT_EQ(c.gates.size(), 2u);
  EXPECT_EQ(c.gates[0].hole, 1);  // the second circle, though the third hole
  EXPECT_EQ(c.gates[0].drive, GateDrive::pressure);
  EXPECT_EQ(c.gates[0].pressure, 2e5);
  EXPECT_EQ(c.gates[1].hole, -1);
  EXPECT_EQ(c.gates[1].drive, GateDrive::velocity);
  EXPECT_EQ(c.gates[1].velocity, 0.01);
  EXPECT_EQ(c.gates[1].to.y, 0.02);
}

TEST(CaseLoader, DarcyTableDefaults) {
  const Case c = load_case_from_string(std::string(kMinimalCase), "minimal.toml", {"simulation.solver=darcy"});
  EXPECT_EQ(c.simulation.solver, SolverKind::darcy);
  EXPECT_EQ(c.darcy.courant, 0.25);
  EXPECT_EQ(c.darcy.linear_solver, LinearSolverKind::automatic);
  EXPECT_EQ(c.darcy.tolerance, 1e-6);
  EXPECT_EQ(c.darcy.shifting, 2.0);
  EXPECT_FALSE(c.darcy.max_time_step.has_value());
  EXPECT_EQ(c.gates.at(0).drive, GateDrive::velocity);
  EXPECT_EQ(c.gates.at(0).hole, -1);
  // [darcy] is read whatever the solver, so that a case can switch with --set simulation.solver.
  const Case w = load_case_from_string(std::string(kMinimalCase) + "\n[darcy]\ncourant = 0.5\n", "w.toml");
  EXPECT_EQ(w.darcy.courant, 0.5);
}

TEST(CaseLoader, DarcyCaseWritesBackToTheSameCase) {
  const Case first = load_case_from_string(std::string(kDarcyCase), "case.toml");
  const Case second = load_case_from_string(first.toml_text, "case.toml");
  EXPECT_EQ(describe(second), describe(first)) << first.toml_text;
  EXPECT_EQ(second.toml_text, first.toml_text);
  // Documented order: [darcy] after [sph], before [mold].
  EXPECT_LT(first.toml_text.find("[sph]"), first.toml_text.find("[darcy]"));
  EXPECT_LT(first.toml_text.find("[darcy]"), first.toml_text.find("[mold]"));
  EXPECT_NE(first.toml_text.find("hole = \"port\""), std::string::npos) << first.toml_text;
}

TEST(CaseLoader, OverridesSetDarcyKeysAndGateDrives) {
  const Case c = load_case_from_string(
      std::string(kDarcyCase), "darcy.toml",
      {"darcy.courant=0.1", "darcy.linear_solver=cg", "darcy.max_time_step=1e-3", "gate.centre.pressure=3e5"});
  EXPECT_EQ(c.darcy.courant, 0.1);
  EXPECT_EQ(c.darcy.linear_solver, LinearSolverKind::cg);
  EXPECT_EQ(c.darcy.max_time_step, 1e-3);
  EXPECT_EQ(c.gates.at(0).pressure, 3e5);
  // A table the file lacks is created, as for the others.
  const Case m = load_case_from_string(std::string(kMinimalCase), "minimal.toml", {"darcy.tolerance=1e-4"});
  EXPECT_EQ(m.darcy.tolerance, 1e-4);
}

// As kMalformedLines, on the Darcy case; "{}" is the line of `anchor` in the text as changed (the
// replacement's first line when anchor is empty), since some replacements add lines.
const std::vector<MalformedLine> kMalformedDarcyLines = {
    // the drive: exactly one of velocity and pressure
    {"velocity = 0.01", "velocity = 0.01\npressure = 1e5",
     "case.toml:{}: key 'gate.edge.pressure': give either velocity (a constant-velocity gate) or pressure (a "
     "constant-pressure gate), not both",
     "pressure = 1e5"},
    {"pressure = 2e5", "",
     "case.toml:{}: key 'gate.centre.velocity': required key is missing: give velocity (m/s, a constant-velocity "
     "gate) or pressure (Pa relative to ambient, a constant-pressure gate)",
     "[[gate]]"},
    {"pressure = 2e5", "pressure = -1", "case.toml:{}: key 'gate.centre.pressure': must be > 0, got -1"},
    {"pressure = 2e5", "pressure = 0", "case.toml:{}: key 'gate.centre.pressure': must be > 0, got 0"},
    {"pressure = 2e5", "pressure = nan",
     "case.toml:{}: key 'gate.centre.pressure': expected a finite number, found nan"},
    {"pressure = 2e5", "pressure = \"high\"",
     "case.toml:{}: key 'gate.centre.pressure': expected a number, found a string (\"high\")"},
    // the place: exactly one of from + to and hole
    {"hole = \"port\"", "hole = \"port\"\nfrom = [0.0, 0.04]",
     "case.toml:{}: key 'gate.centre.hole': give either from and to (a segment of the outline) or hole (a circle "
     "hole), not both",
     "hole = \"port\""},
    {"hole = \"port\"", "",
     "case.toml:{}: key 'gate.centre': a gate needs either from and to (a segment of the outline) or hole = "
     "\"NAME\" (the whole boundary of a named circle hole)",
     "[[gate]]"},
    {"hole = \"port\"", "hole = \"prot\"",
     "case.toml:{}: key 'gate.centre.hole': no [[mold.hole]] named 'prot', did you mean 'port'? (holes: "
     "'insert', 'port')"},
    {"hole = \"port\"", "hole = \"insert\"",
     "case.toml:{}: key 'gate.centre.hole': 'insert' is a polygon hole: gates round polygon holes are not "
     "supported; use a circle hole"},
    {"hole = \"port\"", "hole = 2", "case.toml:{}: key 'gate.centre.hole': expected a string, found an integer (2)"},
    // what the weakly compressible solver cannot do: the hole is reported first
    {"solver = \"darcy\"", "solver = \"wcsph\"",
     "case.toml:{}: key 'gate.centre.hole': gates round a hole need simulation.solver = \"darcy\" or \"darcy_cv\" (the weakly "
     "compressible solver has constant-velocity gates on the outline only)",
     "hole = \"port\""},
    // hole names
    {"name = \"port\"", "name = \"insert\"  # again",
     "case.toml:{}: key 'mold.hole[3].name': duplicate name 'insert', names must be unique among holes"},
    {"name = \"port\"", "name = \"the port\"",
     "case.toml:{}: key 'mold.hole[3].name': \"the port\" is not a valid name, use only letters, digits, '_' and "
     "'-'"},
    {"name = \"port\"", "name = 7", "case.toml:{}: key 'mold.hole[3].name': expected a string, found an integer (7)"},
    {"name = \"port\"", "nmae = \"port\"",
     "case.toml:{}: key 'mold.hole[3].nmae': unknown key, did you mean 'name'?"},
    // [darcy]
    {"courant = 0.4", "courant = 1.5", "case.toml:{}: key 'darcy.courant': must be in (0, 1], got 1.5"},
    {"courant = 0.4", "courant = 0", "case.toml:{}: key 'darcy.courant': must be in (0, 1], got 0"},
    {"courant = 0.4", "courrant = 0.4", "case.toml:{}: key 'darcy.courrant': unknown key, did you mean 'courant'?"},
    {"linear_solver = \"amg\"", "linear_solver = \"gmres\"",
     "case.toml:{}: key 'darcy.linear_solver': unknown value \"gmres\", accepted values: \"auto\", \"cg\", \"amg\""},
    {"linear_solver = \"amg\"", "linear_solver = \"automatic\"",
     "case.toml:{}: key 'darcy.linear_solver': unknown value \"automatic\""},
    {"tolerance = 1e-6", "tolerance = 0.1", "case.toml:{}: key 'darcy.tolerance': must be in (0, 0.01], got 0.1"},
    {"tolerance = 1e-6", "tolerance = 0", "case.toml:{}: key 'darcy.tolerance': must be in (0, 0.01], got 0"},
    {"shifting = 1.5", "shifting = -1", "case.toml:{}: key 'darcy.shifting': must be in [0, 10], got -1"},
    {"shifting = 1.5", "shifting = 11", "case.toml:{}: key 'darcy.shifting': must be in [0, 10], got 11"},
    {"max_time_step = 0.01", "max_time_step = 0", "case.toml:{}: key 'darcy.max_time_step': must be > 0, got 0"},
    {"[darcy]", "[dracy]", "case.toml:{}: key 'dracy': unknown table, did you mean 'darcy'?"},
};

TEST(CaseLoader, MalformedDarcyLinesAreReportedWithFileLineAndKey) {
  const std::string base(kDarcyCase);
  for (const MalformedLine& row : kMalformedDarcyLines) {
    const std::string text = replaced(base, row.line, row.replacement);
    const std::string_view first_line = row.replacement.substr(0, row.replacement.find('\n'));
    const std::string_view anchor = row.anchor.empty() ? first_line : row.anchor;
    const std::string expected = fmt::format(fmt::runtime(row.expected), line_number_of(text, anchor));
    const std::string message = load_error(text);
    EXPECT_NE(message.find(expected), std::string::npos)
        << "replacing '" << row.line << "' by '" << row.replacement << "'\n  expected: " << expected
        << "\n  got:      " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
  }
}

TEST(CaseLoader, HoleGateNamingNoHoleWhenNoHoleHasAName) {
  const std::string text = replaced(replaced(std::string(kDarcyCase), "name = \"insert\"", ""), "name = \"port\"", "");
  EXPECT_NE(load_error(text).find("key 'gate.centre.hole': no [[mold.hole]] named 'port' (no [[mold.hole]] has a "
                                  "name)"),
            std::string::npos)
      << load_error(text);
}

TEST(CaseLoader, PressureGateMustExceedTheCapillaryPressure) {
  const int line = line_number_of(std::string(kDarcyCase), "pressure = 2e5");
  EXPECT_EQ(load_error(std::string(kDarcyCase), {"capillary.pressure=2e5"}),
            fmt::format("case.toml:{}: key 'gate.centre.pressure': must be > the capillary pressure at the front, "
                        "p_c = 200000 Pa, got 200000: the resin would not come in",
                        line));
  // A wetting resin (p_c < 0) only helps.
  EXPECT_EQ(load_error(std::string(kDarcyCase), {"capillary.pressure=-5e4"}), "(no CaseError thrown)");
  // "auto" with a contact angle above 90 degrees gives p_c > 0: 2 * 0.05 * cos(60 deg) / sqrt(8e-10 / 0.5)
  // = 1250 Pa, above a 1 kPa gate.
  EXPECT_NE(load_error(std::string(kDarcyCase), {"resin.surface_tension=0.05", "resin.contact_angle=120",
                                                 "capillary.pressure=auto", "gate.centre.pressure=1000"})
                .find("p_c = 1250"),
            std::string::npos);
}

TEST(CaseLoader, BadDarcyOverridesAreReportedWithTheOverride) {
  EXPECT_EQ(load_error(std::string(kDarcyCase), {"darcy.courrant=0.3"}),
            "--set darcy.courrant=0.3: unknown key 'darcy.courrant', did you mean 'darcy.courant'?");
  EXPECT_EQ(load_error(std::string(kDarcyCase), {"darcy.courant=2"}),
            "--set darcy.courant=2: key 'darcy.courant': must be in (0, 1], got 2");
  EXPECT_EQ(load_error(std::string(kDarcyCase), {"gate.edge.pressure=1e5"}),
            "--set gate.edge.pressure=1e5: key 'gate.edge.pressure': give either velocity (a constant-velocity "
            "gate) or pressure (a constant-pressure gate), not both");
}

TEST(CaseLoader, FarFetchedKeyGetsNoSuggestion) {
  const std::string message = load_error(replaced(full_case(), "cfl = 0.3", "flux = 0.3"));
  EXPECT_EQ(message.find("did you mean"), std::string::npos) << message;
}

TEST(CaseLoader, FirstUnknownKeyInFileOrderIsReported) {
  const std::string text =
      replaced(replaced(full_case(), "cfl = 0.3", "aaa = 1"), "darcy = \"smoothed\"", "zzz = 1");
  const std::string message = load_error(text);
  EXPECT_NE(message.find("key 'sph.aaa'"), std::string::npos) << message;
}

TEST(CaseLoader, MissingTablesAndGatesAreReportedWithoutALine) {
  EXPECT_EQ(load_error(case_without(kGates)), "case.toml: key 'gate': at least one [[gate]] is required");
  EXPECT_EQ(load_error(case_without(kResin)), "case.toml: key 'resin.viscosity': required key is missing");
  EXPECT_EQ(load_error(case_without(kMold)), "case.toml: key 'mold.outline': required key is missing");
}

TEST(CaseLoader, ValueWhereATableBelongs) {
  EXPECT_EQ(load_error("output = 3\n" + case_without(kOutput)),
            "case.toml:1: key 'output': expected a table [output], found an integer (3)");
}

// Overrides on the full case, with the message each must give (a substring, or all of it).
struct BadOverride {
  std::vector<std::string> overrides;
  std::string_view expected;
};

const std::vector<BadOverride> kBadOverrides = {
    {{"resin.viscositty=0.2"},
     "--set resin.viscositty=0.2: unknown key 'resin.viscositty', did you mean 'resin.viscosity'?"},
    {{"resn.viscosity=0.2"},
     "--set resn.viscosity=0.2: unknown key 'resn.viscosity', did you mean 'resin.viscosity'?"},
    {{"gate.inlet.velocty=1"},
     "--set gate.inlet.velocty=1: unknown key 'gate.inlet.velocty', did you mean 'gate.inlet.velocity'?"},
    {{"gate.inlt.velocity=1"},
     "--set gate.inlt.velocity=1: no [[gate]] named 'inlt', did you mean 'inlet'? (gates: 'inlet', "
     "'side-2')"},
    {{"vent.out.from=[0, 0]"}, "--set vent.out.from=[0, 0]: no [[vent]] named 'out'"},
    {{"gate.velocity=1"}, "--set gate.velocity=1: expected gate.NAME.KEY=VALUE"},
    {{"resin.viscosity"}, "--set resin.viscosity: expected KEY=VALUE, e.g. --set resin.viscosity=0.2"},
    {{"=0.2"}, "--set =0.2: '' is not a dotted key such as resin.viscosity"},
    {{"resin..viscosity=0.2"}, "--set resin..viscosity=0.2: 'resin..viscosity' is not a dotted key"},
    {{"resin=3"}, "--set resin=3: 'resin' is a table, set one of its keys"},
    {{"mold.hole.radius=1"},
     "--set mold.hole.radius=1: unknown key 'mold.hole.radius': [[mold.hole]] entries have no names"},
    // values set by an override are validated like the file's, and errors name the override
    {{"resin.viscosity=-1"}, "--set resin.viscosity=-1: key 'resin.viscosity': must be > 0, got -1"},
    {{"sph.kernel=cubic"}, "--set sph.kernel=cubic: key 'sph.kernel': unknown value \"cubic\""},
    {{"gate.inlet.from=[0]"}, "--set gate.inlet.from=[0]: key 'gate.inlet.from': expected a point [x, y]"},
    {{"resin.surface_tension=0"}, "key 'capillary.pressure': \"auto\" requires resin.surface_tension > 0"},
    // a line break in an override must not break the one-line message
    {{"resin.viscosity=a\nb"},
     "--set resin.viscosity=a\\nb: key 'resin.viscosity': expected a number, found a string (\"a\\nb\")"},
    {{"gate.side-2.name=inlet"},
     "--set gate.side-2.name=inlet: key 'gate.inlet.name': duplicate name 'inlet'"},
};

TEST(CaseLoader, BadOverridesAreReportedWithTheOverride) {
  for (const BadOverride& row : kBadOverrides) {
    const std::string message = load_error(full_case(), row.overrides);
    EXPECT_NE(message.find(row.expected), std::string::npos)
        << "--set " << row.overrides.front() << "\n  expected: " << row.expected
        << "\n  got:      " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
  }
}

TEST(CaseLoader, TableCreatedByOverrideHasNoLine) {
  EXPECT_EQ(load_error(case_without(kSph), {"sph.time_step=2e-6"}),
            "case.toml: key 'sph.spacing': required key is missing");
}

TEST(CaseLoader, EditDistanceCountsASwapAsOneEdit) {
  EXPECT_EQ(case_detail::edit_distance("viscosity", "viscosity"), 0u);
  EXPECT_EQ(case_detail::edit_distance("viscositty", "viscosity"), 1u);
  EXPECT_EQ(case_detail::edit_distance("viscoisty", "viscosity"), 1u);
  EXPECT_EQ(case_detail::edit_distance("kernel", "spacing"), 7u);
  EXPECT_EQ(case_detail::edit_distance("", "cfl"), 3u);
}

TEST(CaseLoader, ClosestMatchPrefersFewEditsThenAbbreviations) {
  const std::vector<std::string> keys = {"viscosity", "density", "surface_tension", "contact_angle"};
  EXPECT_EQ(case_detail::closest_match("densty", keys), "density");
  EXPECT_EQ(case_detail::closest_match("surf", keys), "surface_tension");
  EXPECT_EQ(case_detail::closest_match("colour", keys), std::nullopt);
  EXPECT_EQ(case_detail::closest_match("de", keys), std::nullopt);  // too short to mean anything
}

}  // namespace
}  // namespace lcmsph
