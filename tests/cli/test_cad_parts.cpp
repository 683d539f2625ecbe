// 3D parts from CAD files (issue 21): the shipped STEP part seeds to its volume, an STL export of it to
// the same count, and broken files, an implausible unit and walls too thin for the spacing each give
// exit 2 and one line that names the case file's line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using lcmsph_cli_test::CommandResult;
using lcmsph_cli_test::read_text;
using lcmsph_cli_test::run_lcmsph;
using lcmsph_cli_test::run_shell;
using lcmsph_cli_test::shell_quoted;
using lcmsph_cli_test::split_lines;
using lcmsph_cli_test::TempDir;

const std::string kExample = std::string(LCMSPH_EXAMPLES) + "/cad/curved_panel.toml";
const std::string kStep = std::string(LCMSPH_EXAMPLES) + "/cad/curved_panel.step";

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

// The example's case with its mold file (and more --set-like edits) replaced.
fs::path case_with_file(const TempDir& dir, const std::string& file, const std::string& unit = "mm") {
  std::string text = read_text(kExample);
  text = std::regex_replace(text, std::regex("file = \"curved_panel.step\""), "file = \"" + file + "\"");
  text = std::regex_replace(text, std::regex("unit = \"mm\""), "unit = \"" + unit + "\"");
  const fs::path path = dir.path() / "part.toml";
  write_text(path, text);
  return path;
}

CommandResult convert(const std::string& input, const fs::path& output, const std::string& size = "") {
  return run_shell(shell_quoted(LCMSPH_CAD_HELPER) + " convert " + shell_quoted(input) + " " +
                   shell_quoted(output.string()) + (size.empty() ? "" : " " + size));
}

long particles(const std::string& check_output) {
  std::smatch m;
  if (!std::regex_search(check_output, m, std::regex(R"(particles +(\d+) resin when full)"))) return -1;
  return std::stol(m[1]);
}

// One line, exit 2, at `source` (the case file's line, or the --set that gave the key), naming `key` and
// holding `reason`.
void expect_refused(const CommandResult& r, const std::string& source, const std::string& key, const std::string& reason) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const auto lines = split_lines(r.output);
  ASSERT_EQ(lines.size(), 1u) << r.output;
  EXPECT_NE(lines[0].find(source), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("key '" + key + "'"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find(reason), std::string::npos) << lines[0];
}

// The same at the case file's line.
void expect_refused(const CommandResult& r, const fs::path& case_file, const std::string& key, const std::string& reason) {
  expect_refused(r, case_file.string() + ":", key, reason);
}

TEST(CadPart, TheShippedStepPartSeedsToItsVolume) {
  for (const std::string spacing : {"1.3e-3", "1e-3"}) {
    const CommandResult r = run_lcmsph({"check", kExample, "--set", "sph.spacing=" + spacing});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(\(([-+][0-9.]+) % of the solid's\))"))) << r.output;
    EXPECT_LT(std::abs(std::stod(m[1])), 1.0) << "dx = " << spacing << ": " << r.output;
    EXPECT_NE(r.output.find("at least 3 particles through every wall"), std::string::npos) << r.output;
  }
}

TEST(CadPart, TheShippedPartsGateAndVentCoverTheirFaces) {
  const CommandResult r = run_lcmsph({"check", kExample});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::smatch m;
  // The inlet: the end face within 8 mm of the shell's middle under the rib, 86.99 mm^2 of the shell's
  // and the rib's cross-section (integrated on a 2001 x 2001 grid); the vent: the far end face,
  // span / 2 (504^2 - 500^2) mm^2 of the shell and 20 x 4 mm^2 of the rib, 1084 mm^2.
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(gate 'inlet' .*: ([0-9.e+-]+) m\^2, (\d+) buffer nodes)"))) << r.output;
  EXPECT_NEAR(std::stod(m[1]) / 86.99e-6, 1.0, 5e-3);
  EXPECT_GT(std::stol(m[2]), 0);
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(vent 'far_end' .*: ([0-9.e+-]+) m\^2, (\d+) ambient nodes)"))) << r.output;
  EXPECT_NEAR(std::stod(m[1]) / 1084e-6, 1.0, 1e-3);
}

TEST(CadPart, TheNamedSurfacesOfAMshFileAreItsGatesAndVents) {
  TempDir dir;
  write_text(dir.path() / "box.geo", "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 60, 20, 6};\n"
                                     "Physical Surface(\"inlet\") = {1};\nPhysical Surface(\"outlet\") = {2};\n"
                                     "Physical Surface(\"walls\") = {3, 4, 5, 6};\nPhysical Volume(\"part\") = {1};\n");
  ASSERT_EQ(convert((dir.path() / "box.geo").string(), dir.path() / "box.msh", "3").exit_code, 0);
  std::string text = read_text(kExample);
  text = text.substr(0, text.find("[[gate]]"));
  text = std::regex_replace(text, std::regex("file = \"curved_panel.step\""), "file = \"box.msh\"");
  text = std::regex_replace(text, std::regex("spacing = 1.3e-3"), "spacing = 1e-3");
  text += "[[gate]]\nname = \"in\"\nsurface = \"inlet\"\nvelocity = 0.01\n\n[[vent]]\nname = \"out\"\nsurface = \"outlet\"\n";
  const fs::path case_file = dir.path() / "box.toml";
  write_text(case_file, text);
  CommandResult r = run_lcmsph({"check", case_file.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The x = 0 face, 20 x 6 mm, and the nodes straight behind it: 20 x 6 lines, 3 deep.
  EXPECT_NE(r.output.find("the surface 'inlet': 0.00012 m^2, 360 buffer nodes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the surface 'outlet': 0.00012 m^2, 360 ambient nodes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("particles          7200 resin when full"), std::string::npos) << r.output;
  r = run_lcmsph({"check", case_file.string(), "--set", "gate.in.surface=inlte"});
  expect_refused(r, std::string("--set gate.in.surface=inlte"), "gate.in.surface",
                 "the part's file has no surface named 'inlte' (it names 'inlet', 'outlet', 'walls')");
}

TEST(CadPart, AnStlExportOfThePartGivesTheSameCountWithinOnePercent) {
  TempDir dir;
  const fs::path stl = dir.path() / "part.stl";
  const CommandResult exported = convert(kStep, stl, "5");  // its own triangles, 5 mm at most
  ASSERT_EQ(exported.exit_code, 0) << exported.output;
  const CommandResult from_step = run_lcmsph({"check", kExample});
  const CommandResult from_stl = run_lcmsph({"check", case_with_file(dir, stl.string()).string()});
  ASSERT_EQ(from_step.exit_code, 0) << from_step.output;
  ASSERT_EQ(from_stl.exit_code, 0) << from_stl.output;
  EXPECT_NE(from_stl.output.find("a surface mesh"), std::string::npos) << from_stl.output;
  const long a = particles(from_step.output), b = particles(from_stl.output);
  ASSERT_GT(a, 0);
  EXPECT_LT(std::abs(static_cast<double>(b - a)) / static_cast<double>(a), 0.01) << a << " against " << b;
}

TEST(CadPart, BrokenFilesGetOneLineAndExitTwo) {
  TempDir dir;
  const std::string step = read_text(kStep);
  write_text(dir.path() / "truncated.step", step.substr(0, step.size() * 6 / 10));
  write_text(dir.path() / "garbage.stl", "solid nothing\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0\nend\n");
  write_text(dir.path() / "shape.obj", "v 0 0 0\n");
  // An open shell: one face, no volume.
  write_text(dir.path() / "face.geo", "SetFactory(\"OpenCASCADE\");\nRectangle(1) = {0, 0, 0, 100, 50};\n");
  ASSERT_EQ(convert((dir.path() / "face.geo").string(), dir.path() / "face.step").exit_code, 0);
  // An STL with one facet taken out: a gap.
  ASSERT_EQ(convert(kStep, dir.path() / "whole.stl", "8").exit_code, 0);
  std::string stl = read_text(dir.path() / "whole.stl");
  const auto facet = stl.find("facet");
  stl.erase(facet, stl.find("endfacet", facet) + 9 - facet);  // with its line break: Gmsh reads no empty line
  write_text(dir.path() / "gap.stl", stl);

  const struct {
    std::string file, reason;
  } broken[] = {
      {"truncated.step", "cannot read it"},
      {"garbage.stl", "it holds no surface triangles"},
      {"shape.obj", "unknown kind of file '.obj'"},
      {"face.step", "not a solid: it holds 1 surface(s) and no closed volume"},
      {"gap.stl", "the surface is not closed: 3 edge(s) belong to one triangle only"},
      {"missing.step", "no such file"},
  };
  for (const auto& b : broken) {
    const fs::path case_file = case_with_file(dir, (dir.path() / b.file).string());
    expect_refused(run_lcmsph({"check", case_file.string()}), case_file, "mold.file", b.reason);
  }
}

TEST(CadPart, AUnitThatMakesThePartImplausibleIsNamed) {
  TempDir dir;
  const fs::path case_file = case_with_file(dir, kStep, "m");
  expect_refused(run_lcmsph({"check", case_file.string()}), case_file, "mold.unit",
                 "the part measures 241.6 x 200 x 69.41 m (241.6 m across), not a plausible part");
}

TEST(CadPart, AWallThinnerThanThreeSpacingsGivesItsThicknessAndTheSpacingThatResolvesIt) {
  const CommandResult r = run_lcmsph({"check", kExample, "--set", "sph.spacing=1.5e-3"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  ASSERT_EQ(split_lines(r.output).size(), 1u) << r.output;
  EXPECT_NE(r.output.find("--set sph.spacing=1.5e-3: key 'sph.spacing'"), std::string::npos) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(a wall only ([0-9.]+) mm thick at \()"))) << r.output;
  // The shell's and the rib's 4 mm, between faces meshed with triangles of up to 4 dx = 6 mm: each
  // curved face off by up to (6 mm)^2 / (8 x 500 mm) = 0.009 mm, Gmsh's sizes being approximate.
  EXPECT_NEAR(std::stod(m[1]), 4.0, 0.03) << r.output;
  EXPECT_NE(r.output.find("sph.spacing = 0.00133 m or less resolves it"), std::string::npos) << r.output;
}

TEST(CadPart, CheckWritesTheSeedingForParaViewOnlyForA3DPart) {
  TempDir dir;
  CommandResult r = run_lcmsph({"check", kExample, "--write-seeding", (dir.path() / "seeding").string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"seeding.vtp", "surface.vtp"}) {
    const std::string text = read_text(dir.path() / "seeding" / file);
    EXPECT_EQ(text.rfind("<?xml", 0), 0u) << file;
    EXPECT_NE(text.find("</VTKFile>"), std::string::npos) << file;
  }
  EXPECT_NE(read_text(dir.path() / "seeding" / "seeding.vtp").find("NumberOfPoints=\""), std::string::npos);
  r = run_lcmsph({"check", std::string(LCMSPH_TEST_DATA) + "/strip_short.toml", "--write-seeding",
                  (dir.path() / "flat").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("only for a 3D part"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "flat"));
}

TEST(CadPart, TwoDAndThreeDKeepTheirOwnMoldKeys) {
  TempDir dir;
  const std::string strip = std::string(LCMSPH_TEST_DATA) + "/strip_short.toml";
  CommandResult r = run_lcmsph({"check", strip, "--set", "mold.file=part.step"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("a part from a CAD file is 3D (simulation.dimension = 3)"), std::string::npos) << r.output;
  r = run_lcmsph({"check", kExample, "--set", "mold.unit=furlong"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("accepted values: \"m\", \"cm\", \"mm\", \"in\""), std::string::npos) << r.output;
  write_text(dir.path() / "segment.toml",
             read_text(kExample) + "\n[[gate]]\nname = \"g\"\nfrom = [0, 0]\nto = [1, 0]\nvelocity = 0.1\n");
  r = run_lcmsph({"check", (dir.path() / "segment.toml").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("key 'gate.g.from': a gate or vent of a 3D part is given by surface"), std::string::npos)
      << r.output;
  write_text(dir.path() / "zoned.toml",
             read_text(kExample) + "\n[[zone]]\nname = \"z\"\npoints = [[0, 0], [1, 0], [1, 1]]\nporosity = 0.4\n");
  r = run_lcmsph({"check", (dir.path() / "zoned.toml").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("[[zone]] entries of a 3D part are not available yet"), std::string::npos) << r.output;
  r = run_lcmsph({"check", kExample, "--set", "vent.far_end.size=[0.2, 0.05]", "--set", "vent.far_end.along=[0, 1, 0]"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("a rectangle is given by size = [length, width], not a radius"), std::string::npos) << r.output;
  r = run_lcmsph({"check", strip, "--set", "gate.inlet.surface=top"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("places a gate or vent on a 3D part"), std::string::npos) << r.output;
}

}  // namespace
