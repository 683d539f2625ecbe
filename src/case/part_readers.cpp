// Readers of a 3D case's geometric sections (simulation.dimension = 3): [mold] with its file and unit,
// and the [[gate]] and [[vent]] entries placed on the part (PartPlace of case.hpp). Whether a named
// surface exists and a primitive touches the part is geometry/part_openings' business: it needs the file.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "case/case_readers.hpp"
#include "case/case_schema.hpp"

namespace lcmsph::case_detail {
namespace {

void read_centre(const TableReader& entry, PartPlace& place) {
  if (entry.find("centre") && entry.find("center")) entry.fail("center", "give 'centre' or 'center', not both");
  place.centre = entry.point3(entry.find("center") ? "center" : "centre");
}

Vec3 read_unit_vector(const TableReader& entry, const char* key) {
  const Vec3 n = entry.point3(key);
  const double length = norm(n);
  if (!(length > 0.0)) entry.fail(key, "must not be [0, 0, 0]");
  return (1.0 / length) * n;
}

// size = [length, width] along `along` and across it, on the face facing `normal`.
void read_rectangle(const TableReader& entry, PartPlace& place) {
  if (entry.find("radius")) entry.fail("radius", "a rectangle is given by size = [length, width], not a radius");
  if (entry.find("port")) entry.fail("port", "a port is a sphere or a hemisphere, not a rectangle");
  place.shape = PartPlaceShape::rectangle;
  place.normal = read_unit_vector(entry, "normal");
  const Vec3 along = read_unit_vector(entry, "along");
  const Vec3 in_plane = along - dot(along, place.normal) * place.normal;  // along, made normal to `normal`
  if (!(norm(in_plane) > 1e-6)) entry.fail("along", "must not be parallel to normal");
  place.along = (1.0 / norm(in_plane)) * in_plane;
  const TomlValue* size = entry.find("size");
  if (size == nullptr || !size->is_array() || size->as_array().size() != 2)
    entry.fail("size", "expected [length, width] in m, along `along` and across it");
  const Vec2 sides = entry.point("size");
  if (!(sides.x > 0.0) || !(sides.y > 0.0)) entry.fail("size", "both sides must be > 0");
  place.length = sides.x;
  place.width = sides.y;
}

// surface = "NAME"; or centre and radius (a ball), with normal (a disc); gates also port = "sphere" or
// "hemisphere" with centre and radius.
PartPlace read_part_place(const TableReader& entry, bool gate) {
  for (const char* key : {"from", "to", "hole"})
    if (entry.find(key) != nullptr)
      entry.fail(key, "a gate or vent of a 3D part is given by surface = \"NAME\" (a named surface of the part's "
                      "file) or by centre and radius (the surface within it), not by from, to or hole");
  const bool named = entry.find("surface") != nullptr;
  const bool primitive = entry.find("centre") || entry.find("center") || entry.find("radius") || entry.find("size");
  if (named && primitive) entry.fail("surface", "give either surface = \"NAME\" or centre and radius, not both");
  PartPlace place;
  if (named) {
    for (const char* key : {"normal", "along", "port"})
      if (entry.find(key)) entry.fail(key, "goes with centre and radius (or size), not with surface");
    place.shape = PartPlaceShape::surface;
    place.surface = entry.string("surface");
    if (place.surface.empty()) entry.fail("surface", "give the name of a surface of the part's file");
    return place;
  }
  if (!primitive)
    entry.fail_table(fmt::format("a {} of a 3D part needs surface = \"NAME\" (a named surface of the part's file) "
                                 "or centre = [x, y, z] and radius (the part's surface within that distance; with normal, a "
                                 "disc) or centre, normal, along and size (a rectangle){}",
                                 gate ? "gate" : "vent", gate ? ", or a port: port = \"sphere\" with them" : ""));
  read_centre(entry, place);
  if (entry.find("size") || entry.find("along")) {
    read_rectangle(entry, place);
    return place;
  }
  place.radius = entry.number("radius", Interval::positive());
  place.shape = PartPlaceShape::ball;
  if (entry.find("normal")) {
    place.shape = PartPlaceShape::disc;
    place.normal = read_unit_vector(entry, "normal");
  }
  if (gate && entry.find("port")) {
    if (entry.find("normal")) entry.fail("normal", "a port is a sphere or a hemisphere: it takes no normal");
    static const std::vector<Choice<PartPlaceShape>> ports = {{"sphere", PartPlaceShape::sphere_port},
                                                              {"hemisphere", PartPlaceShape::hemisphere_port}};
    place.shape = entry.choice_or("port", ports, PartPlaceShape::sphere_port);
  }
  return place;
}

}  // namespace

MoldGeometry read_part_mold(const TableReader& mold, const std::string& case_name) {
  mold.reject_unknown_keys(schema_keys("mold"));
  for (const char* key : {"outline", "hole"})
    if (mold.find(key) != nullptr)
      mold.fail(key, "a 3D part is given by its CAD file (mold.file); outline and holes are for 2D molds");
  MoldGeometry geometry;
  geometry.file = mold.string("file");
  if (geometry.file.empty()) mold.fail("file", "give the path of the part's CAD or mesh file");
  std::filesystem::path path(geometry.file);
  if (path.is_relative()) path = std::filesystem::path(case_name).parent_path() / path;
  geometry.file_path = path.lexically_normal().string();
  static const std::vector<Choice<double>> units = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}};
  const double metres = mold.choice_or("unit", units, 1.0);
  for (const auto& u : units)
    if (u.value == metres) geometry.unit = LengthUnit{std::string(u.name), metres};
  return geometry;
}

Openings read_part_openings(const TableReader& root) {
  std::set<std::string> names_taken;
  Openings openings;
  for (const TableReader& entry : root.array_of_tables("gate")) {
    const TableReader gate = labelled_by_name(entry, "gate");
    gate.reject_unknown_keys(schema_keys("gate"));
    GateSpec spec;
    spec.name = read_unique_name(gate, names_taken);
    spec.part = read_part_place(gate, true);
    read_gate_drive(gate, spec);
    read_gate_schedule(gate, spec);
    openings.gates.push_back(std::move(spec));
  }
  if (openings.gates.empty()) root.fail("gate", "at least one [[gate]] is required");
  for (const TableReader& entry : root.array_of_tables("vent")) {
    const TableReader vent = labelled_by_name(entry, "vent");
    vent.reject_unknown_keys(schema_keys("vent"));
    for (const char* key : {"port"})
      if (vent.find(key)) vent.fail(key, "a port is a gate's: a vent lies on the part's surface");
    VentSpec spec;
    spec.name = read_unique_name(vent, names_taken);
    spec.part = read_part_place(vent, false);
    read_vent_closing(vent, spec);
    openings.vents.push_back(std::move(spec));
  }
  return openings;
}

void reject_entries_not_in_3d(const TableReader& root) {
  const std::vector<TableReader> zones = root.array_of_tables("zone");
  if (!zones.empty()) zones.front().fail_table("[[zone]] entries of a 3D part are not available yet");
}

}  // namespace lcmsph::case_detail
