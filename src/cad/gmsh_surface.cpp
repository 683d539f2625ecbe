#include "cad/gmsh_surface.hpp"

#include <fmt/format.h>
#include <gmsh.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <unordered_map>

namespace lcmsph::cad {
namespace {

using DimTags = std::vector<std::pair<int, int>>;

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool is_cad_extension(const std::string& ext) {
  return ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs" || ext == ".brep";
}

// Gmsh's API throws something that is not a std::exception; its message is the logger's last error.
template <class F>
void gmsh_call(const std::string& what, F&& call) {
  try {
    call();
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: {}", what, e.what()));
  } catch (...) {
    std::string error;
    gmsh::logger::getLastError(error);
    if (error.empty()) error = "Gmsh gave no reason";
    throw std::runtime_error(fmt::format("{}: {}", what, error));
  }
}

void set_mesh_options(double mesh_size) {
  gmsh::option::setNumber("Mesh.MeshSizeMax", mesh_size);
  gmsh::option::setNumber("Mesh.MeshSizeMin", mesh_size / 50.0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 24);  // elements per turn of a curved face
  gmsh::option::setNumber("Mesh.Algorithm", 6);                // Frontal-Delaunay on the faces
}

// Each triangle of the surface entities (3-node triangles; a quadrangle is two of them).
void collect_surface_triangles(PartSurface& surface, const std::unordered_map<std::size_t, std::size_t>& index) {
  DimTags faces;
  gmsh::model::getEntities(faces, 2);
  for (const auto& [dim, tag] : faces) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> element_tags, node_tags;
    gmsh::model::mesh::getElements(types, element_tags, node_tags, dim, tag);
    for (std::size_t t = 0; t < types.size(); ++t) {
      const std::vector<std::size_t>& n = node_tags[t];
      if (types[t] == 2) {  // triangle
        for (std::size_t e = 0; e + 2 < n.size(); e += 3)
          surface.triangles.push_back({index.at(n[e]), index.at(n[e + 1]), index.at(n[e + 2])});
      } else if (types[t] == 3) {  // quadrangle
        for (std::size_t e = 0; e + 3 < n.size(); e += 4) {
          surface.triangles.push_back({index.at(n[e]), index.at(n[e + 1]), index.at(n[e + 2])});
          surface.triangles.push_back({index.at(n[e]), index.at(n[e + 2]), index.at(n[e + 3])});
        }
      } else {
        continue;
      }
      surface.face_of_triangle.resize(surface.triangles.size(), tag);
    }
  }
}

// A volume mesh without its boundary triangles: the faces of its tetrahedra that only one of them has.
void collect_tetrahedron_boundary(PartSurface& surface, const std::unordered_map<std::size_t, std::size_t>& index) {
  std::vector<std::size_t> element_tags, n;
  gmsh::model::mesh::getElementsByType(4, element_tags, n);
  std::map<std::array<std::size_t, 3>, std::pair<int, std::array<std::size_t, 3>>> faces;
  static constexpr int kFace[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};  // outward for a positive tet
  for (std::size_t e = 0; e + 3 < n.size(); e += 4) {
    for (const auto& f : kFace) {
      std::array<std::size_t, 3> tri{index.at(n[e + f[0]]), index.at(n[e + f[1]]), index.at(n[e + f[2]])};
      std::array<std::size_t, 3> key = tri;
      std::sort(key.begin(), key.end());
      auto [it, fresh] = faces.try_emplace(key, 0, tri);
      ++it->second.first;
    }
  }
  for (const auto& [key, count_and_triangle] : faces) {
    if (count_and_triangle.first != 1) continue;
    surface.triangles.push_back(count_and_triangle.second);
    surface.face_of_triangle.push_back(0);
  }
}

void collect_named_surfaces(PartSurface& surface) {
  DimTags groups;
  gmsh::model::getPhysicalGroups(groups, 2);
  for (const auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    if (name.empty()) name = fmt::format("surface_{}", tag);
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    auto& list = surface.named_surfaces[name];
    list.insert(list.end(), entities.begin(), entities.end());
  }
}

void collect_mesh(PartSurface& surface) {
  std::vector<std::size_t> tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(tags, coords, parametric, -1, -1, true, false);
  std::unordered_map<std::size_t, std::size_t> index;
  index.reserve(tags.size());
  surface.nodes.reserve(tags.size());
  for (std::size_t k = 0; k < tags.size(); ++k) {
    index.emplace(tags[k], k);
    surface.nodes.push_back({coords[3 * k], coords[3 * k + 1], coords[3 * k + 2]});
  }
  collect_surface_triangles(surface, index);
  if (surface.triangles.empty()) collect_tetrahedron_boundary(surface, index);
  collect_named_surfaces(surface);
}

void check_extent(double min_extent, double max_extent) {
  double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
  gmsh_call("cannot measure it", [&] { gmsh::model::getBoundingBox(-1, -1, x0, y0, z0, x1, y1, z1); });
  const std::array<double, 3> extent{x1 - x0, y1 - y0, z1 - z0};
  const double largest = std::max({extent[0], extent[1], extent[2]});
  if (!(largest >= min_extent && largest <= max_extent)) throw ImplausibleExtent(extent);
}

void read_cad(PartSurface& surface, const std::string& path, double mesh_size, double min_extent, double max_extent) {
  DimTags imported;
  gmsh_call("cannot read it", [&] { gmsh::model::occ::importShapes(path, imported, true); });
  gmsh_call("cannot read it", [] { gmsh::model::occ::synchronize(); });
  DimTags volumes, faces;
  gmsh::model::getEntities(volumes, 3);
  gmsh::model::getEntities(faces, 2);
  if (volumes.empty()) {
    throw std::runtime_error(
        faces.empty() ? "not a solid: it holds no volume and no surface"
                      : fmt::format("not a solid: it holds {} surface(s) and no closed volume (an open shell, or "
                                    "faces that were never sewn into a solid)",
                                    faces.size()));
  }
  if (volumes.size() > 1) {
    throw std::runtime_error(fmt::format("it holds {} solids; the cavity must be one (fuse them in the CAD tool)",
                                         volumes.size()));
  }
  check_extent(min_extent, max_extent);
  surface.solids = 1;
  double volume = 0.0;
  gmsh_call("cannot measure its volume", [&] { gmsh::model::occ::getMass(3, volumes.front().second, volume); });
  surface.cad_volume = volume;
  set_mesh_options(mesh_size);
  gmsh_call("meshing its surface failed", [] { gmsh::model::mesh::generate(2); });
  surface.kind = "cad";
  collect_mesh(surface);
}

}  // namespace

PartSurface read_part_surface(const std::string& path, double mesh_size, double min_extent, double max_extent) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("no such file");
  const std::string ext = lower_extension(path);
  PartSurface surface;
  gmsh::model::add("part");
  if (is_cad_extension(ext)) {
    read_cad(surface, path, mesh_size, min_extent, max_extent);
  } else if (ext == ".stl" || ext == ".msh") {
    gmsh_call("cannot read it", [&] { gmsh::merge(path); });
    surface.kind = "mesh";
    collect_mesh(surface);
    if (surface.triangles.empty()) throw std::runtime_error("it holds no surface triangles");
    check_extent(min_extent, max_extent);
    return surface;
  } else {
    throw std::runtime_error(
        fmt::format("unknown kind of file '{}': give .step, .stp, .iges, .igs, .brep, .stl or .msh", ext));
  }
  if (surface.triangles.empty()) throw std::runtime_error("it holds no surface triangles");
  return surface;
}

std::string surface_json(const PartSurface& surface) {
  nlohmann::json nodes = nlohmann::json::array(), triangles = nlohmann::json::array();
  for (const auto& n : surface.nodes) nodes.insert(nodes.end(), {n[0], n[1], n[2]});
  for (const auto& t : surface.triangles) triangles.insert(triangles.end(), {t[0], t[1], t[2]});
  nlohmann::json named = nlohmann::json::object();
  for (const auto& [name, entities] : surface.named_surfaces) named[name] = entities;
  nlohmann::json document = {{"format", "lcmsph-surface"},
                             {"version", 1},
                             {"kind", surface.kind},
                             {"solids", surface.solids},
                             {"nodes", std::move(nodes)},
                             {"triangles", std::move(triangles)},
                             {"face_of_triangle", surface.face_of_triangle},
                             {"named_surfaces", std::move(named)}};
  document["cad_volume"] = surface.cad_volume ? nlohmann::json(*surface.cad_volume) : nlohmann::json(nullptr);
  return document.dump();
}

void convert_file(const std::string& input, const std::string& output, std::optional<double> mesh_size) {
  if (!std::filesystem::is_regular_file(input)) throw std::runtime_error(fmt::format("{}: no such file", input));
  gmsh_call(fmt::format("cannot read {}", input), [&] { gmsh::open(input); });
  const std::string ext = lower_extension(output);
  if (ext == ".stl" || ext == ".msh") {
    if (mesh_size) set_mesh_options(*mesh_size);
    gmsh_call(fmt::format("meshing {} failed", input), [] { gmsh::model::mesh::generate(2); });
  }
  gmsh_call(fmt::format("cannot write {}", output), [&] { gmsh::write(output); });
}

}  // namespace lcmsph::cad
