// lcmsph-cad: the helper process that reads a part's CAD or mesh file through Gmsh for lcmsph
// (geometry/cad_surface.cpp runs it) and converts between the formats Gmsh knows.
//   lcmsph-cad surface INPUT OUTPUT MESH_SIZE MIN_EXTENT MAX_EXTENT
//       the closed surface as JSON in OUTPUT, or {"error": "..."}, or {"implausible_extent": [x, y, z]}
//       when the part's largest extent is outside [MIN_EXTENT, MAX_EXTENT] (checked before meshing)
//   lcmsph-cad convert INPUT OUTPUT [MESH_SIZE]  e.g. a .geo script to .step, or a .step to .stl
// Lengths are in the file's unit. Gmsh's and OpenCASCADE's messages go nowhere (OpenCASCADE
// prints to stdout whatever Gmsh's options say): `surface` answers in OUTPUT only, `convert` with one
// line on stderr and exit 2 when it fails.
#include <fcntl.h>
#include <fmt/format.h>
#include <gmsh.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <optional>
#include <string>

#include "cad/gmsh_surface.hpp"

namespace {

// Writes OUTPUT.tmp and renames it: lcmsph never reads half an answer.
bool write_answer(const std::string& output, const std::string& text) {
  const std::string temporary = output + ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file << text;
    if (!file.flush()) return false;
  }
  std::error_code error;
  std::filesystem::rename(temporary, output, error);
  return !error;
}

double parse_size(const char* text) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(value > 0.0)) throw std::runtime_error(fmt::format("bad mesh size '{}'", text));
  return value;
}

// Sends stdout and stderr to /dev/null; returns a copy of the old stderr for this program's own message.
int silence_output() {
  const int saved_stderr = dup(2);
  const int null = open("/dev/null", O_WRONLY);
  if (null >= 0) {
    dup2(null, 1);
    dup2(null, 2);
    close(null);
  }
  return saved_stderr;
}

void start_gmsh() {
  gmsh::initialize(0, nullptr, false);  // no user configuration files: the same answer everywhere
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 0);
  gmsh::option::setNumber("General.NumThreads", 1);
}

}  // namespace

// Gmsh and OpenCASCADE keep memory to the end by design; under the sanitizer build that is no leak of ours.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (!((mode == "surface" && argc == 7) || (mode == "convert" && (argc == 4 || argc == 5)))) {
    std::fputs("usage: lcmsph-cad surface INPUT OUTPUT MESH_SIZE MIN_EXTENT MAX_EXTENT | lcmsph-cad convert INPUT OUTPUT [MESH_SIZE]\n",
               stderr);
    return 2;
  }
  const std::string input = argv[2], output = argv[3];
  const int saved_stderr = silence_output();
  try {
    start_gmsh();
    if (mode == "surface") {
      const lcmsph::cad::PartSurface surface =
          lcmsph::cad::read_part_surface(input, parse_size(argv[4]), parse_size(argv[5]), parse_size(argv[6]));
      if (!write_answer(output, lcmsph::cad::surface_json(surface))) return 3;
    } else {
      lcmsph::cad::convert_file(input, output, argc == 5 ? std::optional<double>(parse_size(argv[4])) : std::nullopt);
    }
    gmsh::finalize();
    return 0;
  } catch (const lcmsph::cad::ImplausibleExtent& e) {
    if (!write_answer(output, nlohmann::json{{"implausible_extent", e.extent}}.dump())) return 3;
    return 2;
  } catch (const std::exception& e) {
    if (mode == "surface") {
      if (!write_answer(output, nlohmann::json{{"error", e.what()}}.dump())) return 3;
    } else {
      const std::string line = fmt::format("error: {}\n", e.what());
      if (saved_stderr >= 0 && write(saved_stderr, line.data(), line.size()) < 0) return 3;
    }
    return 2;
  }
}
