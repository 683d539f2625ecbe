#include "geometry/cad_surface.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

extern char** environ;

namespace lcmsph {
namespace {

const nlohmann::json& member(const nlohmann::json& document, const char* key) {
  const auto found = document.find(key);
  if (found == document.end()) throw CadError(fmt::format("the CAD reader's answer has no \"{}\"", key));
  return *found;
}

std::vector<Vec3> read_vertices(const nlohmann::json& nodes, double metres) {
  if (!nodes.is_array() || nodes.size() % 3 != 0) throw CadError("the CAD reader's nodes are not x, y, z triples");
  std::vector<Vec3> vertices(nodes.size() / 3);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    if (!nodes[k].is_number()) throw CadError("the CAD reader's nodes are not numbers");
    const double value = nodes[k].get<double>() * metres;
    if (!std::isfinite(value)) throw CadError("a node of the surface is not finite");
    vertices[k / 3][static_cast<int>(k % 3)] = value;
  }
  return vertices;
}

std::vector<std::array<std::uint32_t, 3>> read_triangles(const nlohmann::json& list, std::size_t vertices) {
  if (!list.is_array() || list.size() % 3 != 0) throw CadError("the CAD reader's triangles are not index triples");
  std::vector<std::array<std::uint32_t, 3>> triangles(list.size() / 3);
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (!list[k].is_number_unsigned() || list[k].get<std::uint64_t>() >= vertices)
      throw CadError("a triangle of the CAD reader's surface names a node that does not exist");
    triangles[k / 3][k % 3] = static_cast<std::uint32_t>(list[k].get<std::uint64_t>());
  }
  return triangles;
}

std::vector<int> read_int_list(const nlohmann::json& list, const char* what) {
  if (!list.is_array()) throw CadError(fmt::format("the CAD reader's {} is not a list", what));
  std::vector<int> values;
  values.reserve(list.size());
  for (const auto& v : list) {
    if (!v.is_number_integer()) throw CadError(fmt::format("the CAD reader's {} holds a value that is not an integer", what));
    values.push_back(v.get<int>());
  }
  return values;
}

std::string unique_answer_path() {
  static std::atomic<unsigned> counter{0};
  return (std::filesystem::temp_directory_path() /
          fmt::format("lcmsph-surface-{}-{}.json", static_cast<long>(getpid()), counter.fetch_add(1)))
      .string();
}

// Runs `argv` with stdin, stdout and stderr on /dev/null; returns its wait status, or kills it after
// `time_limit_s`.
int run_helper(const std::vector<std::string>& args, double time_limit_s) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  for (int fd = 0; fd <= 2; ++fd) posix_spawn_file_actions_addopen(&actions, fd, "/dev/null", fd == 0 ? O_RDONLY : O_WRONLY, 0);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t child = 0;
  const int spawned = posix_spawn(&child, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw CadError(fmt::format("cannot run the CAD reader {}: {}", args[0], std::strerror(spawned)));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(time_limit_s);
  int status = 0;
  while (true) {
    const pid_t done = waitpid(child, &status, WNOHANG);
    if (done == child) return status;
    if (done < 0 && errno != EINTR) throw CadError(fmt::format("lost the CAD reader: {}", std::strerror(errno)));
    if (std::chrono::steady_clock::now() > deadline) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      throw CadError(fmt::format("the CAD reader gave no answer within {:.0f} s", time_limit_s));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

std::string in_unit(Vec3 p, const LengthUnit& unit) {
  const Vec3 q = (1.0 / unit.metres) * p;
  return fmt::format("({:.4g}, {:.4g}, {:.4g}) {}", q.x, q.y, q.z, unit.name);
}

Box3 triangle_box(const SurfaceMesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  Box3 box{mesh.vertices[tri[0]], mesh.vertices[tri[0]]};
  for (int v = 1; v < 3; ++v)
    for (int a = 0; a < 3; ++a) {
      box.low[a] = std::min(box.low[a], mesh.vertices[tri[v]][a]);
      box.high[a] = std::max(box.high[a], mesh.vertices[tri[v]][a]);
    }
  return box;
}

Vec3 SurfaceMesh::lower() const {
  Vec3 low{INFINITY, INFINITY, INFINITY};
  for (const Vec3& v : vertices)
    for (int a = 0; a < 3; ++a) low[a] = std::min(low[a], v[a]);
  return low;
}

Vec3 SurfaceMesh::upper() const {
  Vec3 high{-INFINITY, -INFINITY, -INFINITY};
  for (const Vec3& v : vertices)
    for (int a = 0; a < 3; ++a) high[a] = std::max(high[a], v[a]);
  return high;
}

SurfaceMesh parse_surface_document(std::string_view json, const LengthUnit& unit) {
  const nlohmann::json document = nlohmann::json::parse(json, nullptr, false);
  if (document.is_discarded() || !document.is_object()) throw CadError("the CAD reader's answer is not a JSON object");
  if (const auto extent = document.find("implausible_extent"); extent != document.end()) {
    const std::vector<Vec3> sizes = extent->is_array() && extent->size() == 3 ? read_vertices(*extent, unit.metres)
                                                                              : std::vector<Vec3>{};
    if (sizes.empty()) throw CadError("the CAD reader's implausible_extent is not x, y, z");
    throw CadExtentError(sizes.front());
  }
  if (const auto error = document.find("error"); error != document.end())
    throw CadError(error->is_string() ? error->get<std::string>() : std::string("the CAD reader failed"));
  if (member(document, "format") != "lcmsph-surface" || member(document, "version") != 1)
    throw CadError("the CAD reader's answer is not an lcmsph-surface document of version 1");
  SurfaceMesh mesh;
  mesh.vertices = read_vertices(member(document, "nodes"), unit.metres);
  mesh.triangles = read_triangles(member(document, "triangles"), mesh.vertices.size());
  mesh.face_of_triangle = read_int_list(member(document, "face_of_triangle"), "face_of_triangle");
  if (mesh.face_of_triangle.size() != mesh.triangles.size())
    throw CadError("the CAD reader's face_of_triangle does not have one entry per triangle");
  const nlohmann::json& named = member(document, "named_surfaces");
  if (!named.is_object()) throw CadError("the CAD reader's named_surfaces is not an object");
  for (const auto& [name, entities] : named.items()) mesh.named_surfaces[name] = read_int_list(entities, "named surface");
  const nlohmann::json& volume = member(document, "cad_volume");
  if (volume.is_number()) mesh.cad_volume = volume.get<double>() * unit.metres * unit.metres * unit.metres;
  const nlohmann::json& kind = member(document, "kind");
  mesh.kind = kind.is_string() ? kind.get<std::string>() : std::string();
  if (mesh.triangles.empty()) throw CadError("the surface has no triangles");
  return mesh;
}

std::string cad_helper_path() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path beside = self.parent_path() / "lcmsph-cad";
    if (std::filesystem::is_regular_file(beside, error)) return beside.string();
  }
#ifdef LCMSPH_CAD_HELPER
  return LCMSPH_CAD_HELPER;
#else
  return "lcmsph-cad";
#endif
}

SurfaceMesh read_cad_surface(const std::string& file, const LengthUnit& unit, double mesh_size, double time_limit_s) {
  if (!std::filesystem::is_regular_file(file)) throw CadError("no such file");
  const std::string answer = unique_answer_path();
  const std::string helper = cad_helper_path();
  const auto in_file_unit = [&](double metres) { return fmt::format("{:.17g}", metres / unit.metres); };
  const int status = run_helper({helper, "surface", file, answer, in_file_unit(mesh_size), in_file_unit(kMinPartSize),
                                 in_file_unit(kMaxPartSize)},
                                time_limit_s);
  std::ifstream in(answer, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  in.close();
  std::error_code ignored;
  std::filesystem::remove(answer, ignored);
  if (WIFSIGNALED(status))
    throw CadError(fmt::format("the CAD reader crashed on it (signal {}, {}): the file may be damaged",
                               WTERMSIG(status), strsignal(WTERMSIG(status))));
  if (text.str().empty())
    throw CadError(fmt::format("the CAD reader {} gave no answer (exit status {})", helper,
                               WIFEXITED(status) ? WEXITSTATUS(status) : -1));
  return parse_surface_document(text.str(), unit);
}

}  // namespace lcmsph
