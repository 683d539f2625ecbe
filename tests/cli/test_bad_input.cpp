// Bad input (issue 2): a table of malformed case files, each a copy of tests/data/strip_short.toml
// with one defect (tests/data/bad/*.toml), plus bad --set overrides and a missing file. For each,
// the real binary must
//   - exit with status 2, from `lcmsph run` and from `lcmsph check` alike;
//   - print exactly one line (stdout and stderr together) that names the case file, the line of the
//     defect where the file has one ("FILE:LINE:"), and the key at fault;
//   - write nothing: the --out directory must not exist afterwards.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using lcmsph_cli_test::CommandResult;
using lcmsph_cli_test::read_text;
using lcmsph_cli_test::run_lcmsph;
using lcmsph_cli_test::split_lines;
using lcmsph_cli_test::TempDir;

struct BadInput {
  std::string name;                  // test name
  std::string file;                  // relative to tests/data
  std::vector<std::string> sets;     // --set overrides (KEY=VALUE)
  std::string key;                   // the key the message must name ("" where none is known)
  // The message must point at "FILE:LINE:" with LINE one of the lines of the file (comments left
  // out) that contain one of these texts; empty where no line is known (nothing in the file is at
  // fault, or the fault is an absence at the top level).
  std::vector<std::string> line_markers;
  std::vector<std::string> also_contains;  // further texts the message must hold
  // False for --set errors: they are reported at the override ("--set KEY=VALUE: ..."), which
  // also_contains then checks, not at the case file.
  bool names_file = true;
};

std::ostream& operator<<(std::ostream& os, const BadInput& input) { return os << input.name; }

const std::vector<BadInput>& bad_inputs() {
  static const std::vector<BadInput> table = {
      // --- keys, types and values (the TOML loader) ---------------------------------------------
      {"unknown_key_typo", "bad/unknown_key_typo.toml", {}, "resin.viscosty", {"viscosty ="},
       {"unknown key", "did you mean 'viscosity'"}},
      {"unknown_table_typo", "bad/unknown_table_typo.toml", {}, "presform", {"[presform]"},
       {"did you mean 'preform'"}},
      {"key_above_its_table", "bad/key_above_its_table.toml", {}, "end_time", {"end_time ="},
       {"did you mean 'simulation.end_time'"}},
      {"missing_required_key", "bad/missing_required_key.toml", {}, "resin.density", {"[resin]"},
       {"missing"}},
      {"wrong_type", "bad/wrong_type.toml", {}, "preform.porosity", {"porosity ="}, {"expected a number"}},
      {"porosity_above_one", "bad/porosity_above_one.toml", {}, "preform.porosity", {"porosity ="},
       {"(0, 1]", "1.5"}},
      {"negative_permeability", "bad/negative_permeability.toml", {}, "preform.permeability",
       {"permeability ="}, {"> 0"}},
      {"zero_viscosity", "bad/zero_viscosity.toml", {}, "resin.viscosity", {"viscosity ="}, {"> 0"}},
      {"unknown_solver", "bad/unknown_solver.toml", {}, "simulation.solver", {"solver ="},
       {"did you mean 'wcsph'"}},
      {"unknown_kernel", "bad/unknown_kernel.toml", {}, "sph.kernel", {"kernel ="}, {"quartic"}},
      {"capillary_unknown_mode", "bad/capillary_unknown_mode.toml", {}, "capillary.pressure",
       {"pressure = \"automatic\""}, {"\"auto\""}},
      {"output_interval_too_long", "bad/output_interval_too_long.toml", {}, "simulation.output_interval",
       {"output_interval ="}, {"simulation.end_time"}},
      {"point_with_three_coordinates", "bad/point_with_three_coordinates.toml", {}, "gate.inlet.to",
       {"to = [0.0, 0.004, 0.0]"}, {"[x, y]"}},
      {"duplicate_name", "bad/duplicate_name.toml", {}, "name", {"name = \"inlet\""}, {"duplicate"}},
      {"no_gate", "bad/no_gate.toml", {}, "gate", {}, {"at least one [[gate]]"}},
      // gates: how they drive (velocity or pressure) and where they are (outline or hole)
      {"gate_velocity_and_pressure", "bad/gate_velocity_and_pressure.toml", {}, "gate.inlet.pressure",
       {"pressure = 1e5"}, {"not both"}},
      {"gate_without_drive", "bad/gate_without_drive.toml", {}, "gate.inlet.velocity", {"[[gate]]"},
       {"velocity", "pressure"}},
      {"gate_hole_unknown", "bad/gate_hole_unknown.toml", {}, "gate.inlet.hole", {"hole = \"port\""},
       {"no [[mold.hole]] named 'port'"}},
      {"gate_hole_polygon", "bad/gate_hole_polygon.toml", {}, "gate.inlet.hole", {"hole = \"insert\""},
       {"gates round polygon holes are not supported; use a circle hole"}},
      {"pressure_gate_with_wcsph", "bad/pressure_gate_with_wcsph.toml", {}, "gate.inlet.pressure",
       {"pressure = 1e5"}, {"simulation.solver = \"darcy\""}},
      // [darcy]
      {"darcy_courant_out_of_range", "bad/darcy_courant_out_of_range.toml", {}, "darcy.courant",
       {"courant = 1.5"}, {"(0, 1]", "1.5"}},
      {"darcy_unknown_key", "bad/darcy_unknown_key.toml", {}, "darcy.courrant", {"courrant ="},
       {"unknown key", "did you mean 'courant'"}},
      {"density_diffusion_out_of_range", "bad/density_diffusion_out_of_range.toml", {}, "sph.density_diffusion",
       {"density_diffusion = 2.0"}, {"2"}},
      // [air]
      {"air_ambient_negative", "bad/air_ambient_negative.toml", {}, "air.ambient_pressure",
       {"ambient_pressure = -1000.0"}, {"-1000"}},
      {"air_trapped_unknown", "bad/air_trapped_unknown.toml", {}, "air.trapped", {"trapped ="},
       {"compressed", "isothermal", "escapes"}},
      // The parser's message names no key; the line is what the user needs.
      {"toml_syntax_error", "bad/toml_syntax_error.toml", {}, "", {"outline ="}, {"syntax error"}},
      // --- geometry (checked after loading) -------------------------------------------------------
      {"spacing_too_coarse", "bad/spacing_too_coarse.toml", {}, "sph.spacing",
       {"spacing =", "[[gate]]", "from = [0.0, 0.0]", "to = [0.0, 0.004]"}, {}},
      {"self_intersecting_outline", "bad/self_intersecting_outline.toml", {}, "mold.outline",
       {"outline ="}, {"intersects itself"}},
      {"gate_off_boundary", "bad/gate_off_boundary.toml", {}, "gate.inlet",
       {"[[gate]]", "from = [-0.005", "to = [-0.005"}, {"edge"}},
      {"gate_too_narrow", "bad/gate_too_narrow.toml", {}, "gate.inlet",
       {"[[gate]]", "from = [0.0, 0.001]", "to = [0.0, 0.0025]"}, {"sph.spacing"}},
      {"vent_overlaps_gate", "bad/vent_overlaps_gate.toml", {}, "vent.outlet",
       {"[[vent]]", "from = [0.0, 0.001]", "to = [0.0, 0.003]"}, {"overlaps gate 'inlet'"}},
      {"hole_gate_too_small", "bad/hole_gate_too_small.toml", {}, "gate.inlet", {"hole = \"port\""},
       {"less than 2 particle spacings", "sph.spacing"}},
      // --- the command line -----------------------------------------------------------------------
      {"bad_set_key", "strip_short.toml", {"resin.viscocity=0.2"}, "resin.viscocity", {},
       {"--set resin.viscocity=0.2", "did you mean 'resin.viscosity'"}, false},
      {"bad_set_value", "strip_short.toml", {"resin.viscosity=-1"}, "resin.viscosity", {},
       {"--set resin.viscosity=-1", "> 0"}, false},
      {"bad_set_gate_name", "strip_short.toml", {"gate.inlt.velocity=0.2"}, "inlt", {},
       {"--set gate.inlt.velocity=0.2", "did you mean 'inlet'"}, false},
      {"missing_file", "bad/does_not_exist.toml", {}, "", {}, {"cannot open"}},
      // --- absurd sizes (issue 5): refused up front with the estimated cost, at the override that set
      // the size (as every error in a --set value is) ---------------------------------------------
      {"absurd_particle_count", "strip_short.toml", {"sph.spacing=1e-7"}, "sph.spacing", {},
       {"--set sph.spacing=1e-7: key 'sph.spacing'", "1.2e+10 particles", "of memory", "this machine has", "--force"},
       false},
      {"absurd_spacing_in_the_file", "bad/absurd_spacing.toml", {}, "sph.spacing", {"spacing ="},
       {"1.2e+10 particles", "of memory", "this machine has", "--force"}},
      {"absurd_time_step", "strip_short.toml", {"sph.time_step=1e-30"}, "sph.time_step", {},
       {"--set sph.time_step=1e-30: key 'sph.time_step'", "3.2e+29 steps", "years on 2 cores", "--force"}, false},
      {"absurd_end_time", "strip_short.toml", {"simulation.end_time=1e30"}, "simulation.end_time", {},
       {"--set simulation.end_time=1e30: key 'simulation.end_time'", "times the fill-time estimate",
        "years on 2 cores", "--force"},
       false},
  };
  return table;
}

std::string data_path(const std::string& relative) { return std::string(LCMSPH_TEST_DATA) + "/" + relative; }

// 1-based numbers of the lines of `file` that are not comments and contain one of `markers`.
std::set<int> marked_lines(const std::string& file, const std::vector<std::string>& markers) {
  std::set<int> lines;
  const std::vector<std::string> text = split_lines(read_text(file));
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i].starts_with("#")) continue;
    for (const std::string& marker : markers) {
      if (text[i].find(marker) != std::string::npos) lines.insert(static_cast<int>(i) + 1);
    }
  }
  return lines;
}

std::vector<std::string> arguments(const std::string& command, const BadInput& input) {
  std::vector<std::string> args = {command, data_path(input.file)};
  for (const std::string& set : input.sets) {
    args.push_back("--set");
    args.push_back(set);
  }
  return args;
}

// The message checks shared by `run` and `check`.
void expect_one_clear_line(const BadInput& input, const CommandResult& r) {
  const std::string path = data_path(input.file);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::vector<std::string> lines = split_lines(r.output);
  ASSERT_EQ(lines.size(), 1u) << "expected exactly one line, got:\n" << r.output;
  const std::string& message = lines.front();
  EXPECT_FALSE(message.empty());
  if (input.names_file) { EXPECT_NE(message.find(path), std::string::npos) << "no file name in: " << message; }
  if (!input.key.empty()) { EXPECT_NE(message.find(input.key), std::string::npos) << "no key in: " << message; }
  for (const std::string& text : input.also_contains) {
    EXPECT_NE(message.find(text), std::string::npos) << "no '" << text << "' in: " << message;
  }
  if (!input.line_markers.empty()) {
    const std::set<int> expected = marked_lines(path, input.line_markers);
    ASSERT_FALSE(expected.empty()) << "test table: no line of " << path << " holds the markers";
    bool points_at_line = false;
    std::string accepted;
    for (const int line : expected) {
      points_at_line |= message.find(path + ":" + std::to_string(line) + ":") != std::string::npos;
      accepted += (accepted.empty() ? "" : ", ") + std::to_string(line);
    }
    EXPECT_TRUE(points_at_line) << "expected FILE:LINE: with LINE one of " << accepted << " in: " << message;
  }
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, RunExitsTwoWithOneLineAndWritesNothing) {
  const BadInput& input = GetParam();
  // Every case file of the table but the missing one must exist, or the test tests nothing.
  if (input.name != "missing_file") { ASSERT_TRUE(fs::exists(data_path(input.file))) << data_path(input.file); }
  TempDir tmp;
  const fs::path out = tmp.path() / "out";
  std::vector<std::string> args = arguments("run", input);
  args.insert(args.end(), {"--out", out.string()});
  const CommandResult r = run_lcmsph(args);
  expect_one_clear_line(input, r);
  EXPECT_FALSE(fs::exists(out)) << "bad input must write nothing, but " << out << " exists";
}

TEST_P(BadInputTest, CheckExitsTwoWithOneLine) {
  const BadInput& input = GetParam();
  const CommandResult r = run_lcmsph(arguments("check", input));
  expect_one_clear_line(input, r);
}

INSTANTIATE_TEST_SUITE_P(Table, BadInputTest, ::testing::ValuesIn(bad_inputs()),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

// The base of the table is itself valid: every failure above comes from its one defect.
TEST(BadInputBase, StripShortIsValid) {
  const CommandResult r = run_lcmsph({"check", data_path("strip_short.toml")});
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// Every file under tests/data/bad is in the table (a file added there without a row tests nothing).
TEST(BadInputBase, EveryBadFileIsInTheTable) {
  std::set<std::string> listed;
  for (const BadInput& input : bad_inputs()) listed.insert(input.file);
  for (const auto& entry : fs::directory_iterator(data_path("bad"))) {
    if (entry.path().extension() != ".toml") continue;
    const std::string relative = "bad/" + entry.path().filename().string();
    EXPECT_TRUE(listed.count(relative)) << relative << " has no row in the bad-input table";
  }
}

// Mistakes on the command line itself (CLI11's parser): exit 2 and nothing written.
TEST(BadCommandLine, ExitsTwoAndWritesNothing) {
  TempDir tmp;
  const fs::path out = tmp.path() / "out";
  const std::string strip = data_path("strip_short.toml");
  const std::vector<std::vector<std::string>> command_lines = {
      {"run"},                                                  // no case file
      {"run", strip, "--out", out.string(), "--threads", "0"},  // threads must be positive
      {"run", strip, "--out", out.string(), "--bogus"},         // unknown option
      {"run", strip, "--out", out.string(), "--set"},           // --set without its value
      {"frobnicate", strip},                                    // unknown subcommand
      {"run", data_path("bad"), "--out", out.string()},         // a directory, not a case file
  };
  for (const auto& args : command_lines) {
    const CommandResult r = run_lcmsph(args);
    std::string shown;
    for (const auto& a : args) shown += " " + a;
    EXPECT_EQ(r.exit_code, 2) << "lcmsph" << shown << "\n" << r.output;
    EXPECT_FALSE(r.output.empty()) << "lcmsph" << shown << " said nothing";
    EXPECT_FALSE(fs::exists(out)) << "lcmsph" << shown << " created " << out;
  }
}

// --force turns the refusal of an absurd case into a warning; every shipped example passes check
// without one.
TEST(CostRefusal, ForceTurnsTheRefusalIntoAWarning) {
  const auto r = run_lcmsph({"check", data_path("strip_short.toml"), "--set", "simulation.end_time=1e30", "--force"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--force: running anyway"), std::string::npos) << r.output;
}

TEST(CostRefusal, NoShippedExampleIsRefused) {
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(LCMSPH_EXAMPLES)) {
    if (entry.path().extension() != ".toml") continue;
    const auto r = run_lcmsph({"check", entry.path().string()});
    EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.output;
    EXPECT_EQ(r.output.find("warning"), std::string::npos) << entry.path() << "\n" << r.output;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
