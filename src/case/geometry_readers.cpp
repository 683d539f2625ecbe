// Readers of the geometric sections: [mold] with its [[mold.hole]] entries, [[gate]] and [[vent]].
// Only the form of the data is checked here; whether the shapes make sense (self-intersection,
// gates on the boundary, ...) is src/geometry's business.
#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <string>

#include "case/case_readers.hpp"
#include "case/case_schema.hpp"
#include "case/did_you_mean.hpp"

namespace lcmsph::case_detail {
namespace {

bool is_valid_name(std::string_view name) {
  const auto allowed = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  };
  return !name.empty() && std::all_of(name.begin(), name.end(), allowed);
}

std::string checked_name(const TableReader& entry) {
  std::string name = entry.string("name");
  if (!is_valid_name(name)) {
    entry.fail("name",
               fmt::format("\"{}\" is not a valid name, use only letters, digits, '_' and '-'", name));
  }
  return name;
}

// The optional name of a hole, by which a gate can run round it; "" when it has none. Holes have
// their own names: a gate "port" round the hole "port" is fine.
std::string read_hole_name(const TableReader& hole, const std::vector<NamedHole>& named) {
  if (hole.find("name") == nullptr) return {};
  std::string name = checked_name(hole);
  const auto same = [&](const NamedHole& h) { return h.name == name; };
  if (std::any_of(named.begin(), named.end(), same)) {
    hole.fail("name", fmt::format("duplicate name '{}', names must be unique among holes", name));
  }
  return name;
}

void read_hole(const TableReader& hole, MoldSection& mold) {
  hole.reject_unknown_keys(schema_keys("mold.hole"));
  MoldGeometry& geometry = mold.geometry;
  const bool has_points = hole.find("points") != nullptr;
  const bool has_circle = hole.find("centre") || hole.find("center") || hole.find("radius");
  if (has_points && has_circle) {
    hole.fail("points", "give either centre and radius (a circle) or points (a polygon), not both");
  }
  if (has_points) {
    geometry.polygon_holes.push_back(Polygon{hole.polygon("points")});
    if (std::string name = read_hole_name(hole, mold.named_holes); !name.empty()) {
      mold.named_holes.push_back({std::move(name), -1});
    }
    return;
  }
  if (!has_circle) hole.fail_table("a hole needs either centre and radius (a circle) or points (a polygon)");

  // Both spellings are accepted; giving both would leave it unclear which one is meant.
  if (hole.find("centre") && hole.find("center")) hole.fail("center", "give 'centre' or 'center', not both");
  const char* centre_key = hole.find("center") ? "center" : "centre";
  Circle circle;
  circle.centre = hole.point(centre_key);
  circle.radius = hole.number("radius", Interval::positive());
  circle.name = read_hole_name(hole, mold.named_holes);
  if (!circle.name.empty()) {
    mold.named_holes.push_back({circle.name, static_cast<int>(geometry.circle_holes.size())});
  }
  geometry.circle_holes.push_back(circle);
}

// hole = "NAME": the index of that circle hole.
int read_gate_hole(const TableReader& gate, const std::vector<NamedHole>& holes) {
  const std::string name = gate.string("hole");
  const auto found =
      std::find_if(holes.begin(), holes.end(), [&](const NamedHole& h) { return h.name == name; });
  if (found == holes.end()) {
    std::vector<std::string> names;
    for (const NamedHole& h : holes) names.push_back(h.name);
    const std::string known = names.empty() ? std::string("no [[mold.hole]] has a name")
                                            : fmt::format("holes: '{}'", fmt::join(names, "', '"));
    gate.fail("hole", fmt::format("no [[mold.hole]] named '{}'{} ({})", name, did_you_mean(name, names), known));
  }
  if (found->circle < 0) {
    gate.fail("hole", fmt::format("'{}' is a polygon hole: gates round polygon holes are not supported; use a "
                                  "circle hole",
                                  name));
  }
  return found->circle;
}

// Where the resin comes in: a segment of the outline, or the whole boundary of a circle hole.
void read_gate_place(const TableReader& gate, const std::vector<NamedHole>& holes, GateSpec& spec) {
  const bool on_outline = gate.find("from") || gate.find("to");
  const bool round_hole = gate.find("hole") != nullptr;
  if (on_outline && round_hole) {
    gate.fail("hole", "give either from and to (a segment of the outline) or hole (a circle hole), not both");
  }
  if (!round_hole) {
    if (!on_outline) {
      gate.fail_table("a gate needs either from and to (a segment of the outline) or hole = \"NAME\" (the "
                      "whole boundary of a named circle hole)");
    }
    spec.from = gate.point("from");
    spec.to = gate.point("to");
    return;
  }
  spec.hole = read_gate_hole(gate, holes);
}

// How the resin is driven in: exactly one of a constant velocity or a constant pressure.
// A drive: one number (> 0), or a ramp [[t, value], ...] (at least 2 points, times >= 0 and increasing,
// values >= 0, some > 0). Returns the number, or the ramp's largest value.
double read_drive_value(const TableReader& gate, const char* key, std::vector<Vec2>& ramp) {
  const TomlValue* value = gate.find(key);
  if (value == nullptr || !value->is_array()) return gate.number(key, Interval::positive());
  ramp = gate.points(key, 2);
  double largest = 0.0;
  for (std::size_t i = 0; i < ramp.size(); ++i) {
    if (ramp[i].x < 0.0 || (i > 0 && !(ramp[i].x > ramp[i - 1].x)))
      gate.fail(key, fmt::format("a ramp [[time, value], ...] needs times >= 0 that increase; point {} has t = {:g}",
                                 i + 1, ramp[i].x));
    if (ramp[i].y < 0.0)
      gate.fail(key, fmt::format("a ramp's values must be >= 0; point {} has {:g}", i + 1, ramp[i].y));
    largest = std::max(largest, ramp[i].y);
  }
  if (!(largest > 0.0)) gate.fail(key, "a ramp must rise above 0 somewhere");
  return largest;
}

// The keys that place a gate or vent on a 3D part, refused in 2D.
void reject_part_place_keys(const TableReader& entry) {
  for (const char* key : {"surface", "centre", "center", "radius", "normal", "size", "along", "port"})
    if (entry.find(key) != nullptr)
      entry.fail(key, "places a gate or vent on a 3D part (simulation.dimension = 3); a 2D one is given by from and "
                      "to (or hole)");
}

GateSpec read_gate(const TableReader& entry, const std::vector<NamedHole>& holes, std::set<std::string>& names_taken) {
  const TableReader gate = labelled_by_name(entry, "gate");
  gate.reject_unknown_keys(schema_keys("gate"));
  reject_part_place_keys(gate);
  GateSpec spec;
  spec.name = read_unique_name(gate, names_taken);
  read_gate_place(gate, holes, spec);
  read_gate_drive(gate, spec);
  read_gate_schedule(gate, spec);
  return spec;
}

VentSpec read_vent(const TableReader& entry, std::set<std::string>& names_taken) {
  const TableReader vent = labelled_by_name(entry, "vent");
  vent.reject_unknown_keys(schema_keys("vent"));
  reject_part_place_keys(vent);
  VentSpec spec;
  spec.name = read_unique_name(vent, names_taken);
  spec.from = vent.point("from");
  spec.to = vent.point("to");
  read_vent_closing(vent, spec);
  return spec;
}

}  // namespace

// A gate or vent is named "gate.NAME" in messages once it has a usable name, the same form --set
// takes; until then (no name, or a bad one) it keeps its position, "gate[N]".
TableReader labelled_by_name(const TableReader& entry, std::string_view kind) {
  const TomlValue* name = entry.find("name");
  if (name && name->is_string() && is_valid_name(name->as_string().str)) {
    return entry.relabelled(fmt::format("{}.{}", kind, name->as_string().str));
  }
  return entry;
}

std::string read_unique_name(const TableReader& entry, std::set<std::string>& names_taken) {
  std::string name = checked_name(entry);
  if (!names_taken.insert(name).second) {
    entry.fail("name", fmt::format("duplicate name '{}', names must be unique among gates and vents", name));
  }
  return name;
}

// When the gate opens and closes: at a time or when a sensor is first wetted, not both.
void read_gate_schedule(const TableReader& gate, GateSpec& spec) {
  for (const char* event : {"open", "close"}) {
    const std::string at = std::string(event) + "_at", when = std::string(event) + "_when";
    if (gate.find(at) && gate.find(when))
      gate.fail(when, fmt::format("give {} (a time) or {} (a sensor's name), not both", at, when));
    std::optional<double>& time = event[0] == 'o' ? spec.open_at : spec.close_at;
    std::string& sensor = event[0] == 'o' ? spec.open_when : spec.close_when;
    time = gate.optional_number(at, Interval::non_negative());
    if (gate.find(when)) sensor = gate.string(when);
  }
  if (spec.open_at && spec.close_at && !(*spec.close_at > *spec.open_at))
    gate.fail("close_at", fmt::format("must be > open_at ({:g} s), got {:g}", *spec.open_at, *spec.close_at));
}

void read_gate_drive(const TableReader& gate, GateSpec& spec) {
  const bool has_velocity = gate.find("velocity") != nullptr;
  const bool has_pressure = gate.find("pressure") != nullptr;
  if (has_velocity && has_pressure) {
    gate.fail("pressure", "give either velocity (a constant-velocity gate) or pressure (a constant-pressure "
                          "gate), not both");
  }
  if (!has_pressure) {
    if (!has_velocity) {
      gate.fail("velocity", "required key is missing: give velocity (m/s, a constant-velocity gate) or "
                            "pressure (Pa relative to ambient, a constant-pressure gate)");
    }
    spec.drive = GateDrive::velocity;
    spec.velocity = read_drive_value(gate, "velocity", spec.ramp);
    return;
  }
  spec.drive = GateDrive::pressure;
  spec.pressure = read_drive_value(gate, "pressure", spec.ramp);
}

void read_vent_closing(const TableReader& vent, VentSpec& spec) {
  if (vent.find("close_at") && vent.find("close_when"))
    vent.fail("close_when", "give close_at (a time) or close_when (\"arrival\" or a sensor's name), not both");
  spec.close_at = vent.optional_number("close_at", Interval::non_negative());
  if (vent.find("close_when")) spec.close_when = vent.string("close_when");
}

MoldSection read_mold(const TableReader& mold) {
  mold.reject_unknown_keys(schema_keys("mold"));
  for (const char* key : {"file", "unit"})
    if (mold.find(key) != nullptr)
      mold.fail(key, "a 2D mold is its outline; a part from a CAD file is 3D (simulation.dimension = 3)");
  MoldSection section;
  section.geometry.outline.points = mold.polygon("outline");
  for (const TableReader& hole : mold.array_of_tables("hole")) read_hole(hole, section);
  return section;
}

Openings read_openings(const TableReader& root, const std::vector<NamedHole>& holes) {
  std::set<std::string> names_taken;
  Openings openings;
  for (const TableReader& entry : root.array_of_tables("gate")) {
    openings.gates.push_back(read_gate(entry, holes, names_taken));
  }
  if (openings.gates.empty()) root.fail("gate", "at least one [[gate]] is required");
  for (const TableReader& entry : root.array_of_tables("vent")) {
    openings.vents.push_back(read_vent(entry, names_taken));
  }
  return openings;
}

namespace {

// An entry of [[zone]] or [[sensor]]: labelled "KIND.NAME" in messages, its keys checked, its name
// valid and unique among those of its kind.
TableReader named_entry(const TableReader& entry, const std::string& kind, std::set<std::string>& names_taken,
                        std::string& name) {
  const TableReader table = labelled_by_name(entry, kind);
  table.reject_unknown_keys(schema_keys(kind));
  name = checked_name(table);
  if (!names_taken.insert(name).second)
    table.fail("name", fmt::format("duplicate name '{}', names must be unique among {}s", name, kind));
  return table;
}

}  // namespace

std::vector<SensorSpec> read_sensors(const TableReader& root, int dimension) {
  std::vector<SensorSpec> sensors;
  std::set<std::string> names_taken;
  for (const TableReader& entry : root.array_of_tables("sensor")) {
    SensorSpec spec;
    const TableReader sensor = named_entry(entry, "sensor", names_taken, spec.name);
    if (dimension == 3) spec.at_3d = sensor.point3("at");
    else spec.at = sensor.point("at");
    sensors.push_back(std::move(spec));
  }
  return sensors;
}

void check_gate_sensors(const TableReader& root, const std::vector<GateSpec>& gates, const std::vector<SensorSpec>& sensors) {
  std::vector<std::string> names;
  for (const SensorSpec& s : sensors) names.push_back(s.name);
  const std::vector<TableReader> entries = root.array_of_tables("gate");
  for (std::size_t g = 0; g < gates.size() && g < entries.size(); ++g) {
    const TableReader gate = labelled_by_name(entries[g], "gate");
    for (const char* key : {"open_when", "close_when"}) {
      const std::string& name = key[0] == 'o' ? gates[g].open_when : gates[g].close_when;
      if (name.empty() || std::find(names.begin(), names.end(), name) != names.end()) continue;
      gate.fail(key, fmt::format("no [[sensor]] named '{}'{}", name, did_you_mean(name, names)));
    }
  }
}

void check_vent_sensors(const TableReader& root, const std::vector<VentSpec>& vents, const std::vector<SensorSpec>& sensors) {
  std::vector<std::string> names;
  for (const SensorSpec& s : sensors) names.push_back(s.name);
  const std::vector<TableReader> entries = root.array_of_tables("vent");
  for (std::size_t v = 0; v < vents.size() && v < entries.size(); ++v) {
    const std::string& name = vents[v].close_when;
    const bool sensor = std::find(names.begin(), names.end(), name) != names.end();
    if (name == kVentArrival && sensor)
      labelled_by_name(entries[v], "vent")
          .fail("close_when", "\"arrival\" is ambiguous: a [[sensor]] has that name too; rename the sensor");
    if (name.empty() || name == kVentArrival || sensor) continue;
    names.insert(names.begin(), kVentArrival);
    labelled_by_name(entries[v], "vent")
        .fail("close_when", fmt::format("neither \"arrival\" nor a [[sensor]]'s name: '{}'{}", name, did_you_mean(name, names)));
  }
}

std::vector<ZoneSpec> read_zones(const TableReader& root, const PreformProperties& bulk) {
  std::vector<ZoneSpec> zones;
  std::set<std::string> names_taken;
  for (const TableReader& entry : root.array_of_tables("zone")) {
    ZoneSpec spec;
    const TableReader zone = named_entry(entry, "zone", names_taken, spec.name);
    spec.outline.points = zone.polygon("points");
    for (const TableReader& hole : zone.array_of_tables("hole")) {
      hole.reject_unknown_keys(schema_keys("zone.hole"));
      spec.holes.push_back(Polygon{hole.polygon("points")});
    }
    spec.preform = read_zone_preform(zone, bulk);
    zones.push_back(std::move(spec));
  }
  return zones;
}

}  // namespace lcmsph::case_detail
