#pragma once
// One reader per section of the case file: checked TOML table -> plain settings of case.hpp.
// Each rejects keys its table does not define, then reads and range-checks every value.
// Internal to src/case.
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "case/case.hpp"
#include "case/table_reader.hpp"

namespace lcmsph::case_detail {

// settings_readers.cpp
SimulationSettings read_simulation(const TableReader& simulation);
ResinProperties read_resin(const TableReader& resin);
// `dimension` 3 reads permeability_3, axis_1 and axis_2 too (and refuses angle); 2 refuses them.
PreformProperties read_preform(const TableReader& preform, int dimension);
// A [[zone]]'s preform: the keys it gives, the rest from the bulk [preform].
PreformProperties read_zone_preform(const TableReader& zone, const PreformProperties& bulk);
// The resin is needed because "auto" derives the pressure from its surface tension.
CapillarySettings read_capillary(const TableReader& capillary, const ResinProperties& resin);
SphSettings read_sph(const TableReader& sph);
DarcySettings read_darcy(const TableReader& darcy);
AirSettings read_air(const TableReader& air);
OutputSettings read_output(const TableReader& output);

// geometry_readers.cpp

// A named [[mold.hole]] entry. Circles and polygons are stored apart in MoldGeometry, so a gate that
// names a hole needs to know which kind it is and where it went.
struct NamedHole {
  std::string name;
  int circle = -1;  // index into MoldGeometry::circle_holes; -1 for a polygon hole
};
struct MoldSection {
  MoldGeometry geometry;
  std::vector<NamedHole> named_holes;  // only the holes that have a name, in file order
};
MoldSection read_mold(const TableReader& mold);

struct Openings {
  std::vector<GateSpec> gates;
  std::vector<VentSpec> vents;
};

// What 2D and 3D gates and vents share (geometry_readers.cpp).
// A gate or vent is named "gate.NAME" in messages once it has a usable name, the same form --set takes;
// until then (no name, or a bad one) it keeps its position, "gate[N]".
TableReader labelled_by_name(const TableReader& entry, std::string_view kind);
std::string read_unique_name(const TableReader& entry, std::set<std::string>& names_taken);
void read_gate_drive(const TableReader& gate, GateSpec& spec);     // velocity or pressure, or a ramp
void read_gate_schedule(const TableReader& gate, GateSpec& spec);  // open_at/when, close_at/when
void read_vent_closing(const TableReader& vent, VentSpec& spec);   // close_at/when

// part_readers.cpp: a 3D case (simulation.dimension = 3).
// Its [mold]: the file, resolved against the directory of the case file `case_name`, and its unit. The
// outline and holes of a 2D mold are refused there.
MoldGeometry read_part_mold(const TableReader& mold, const std::string& case_name);
// Its [[gate]] (at least one) and [[vent]] entries, placed by PartPlace's keys; from, to and hole refused.
Openings read_part_openings(const TableReader& root);
// The entries a 3D case cannot have yet ([[zone]]): the first one fails.
void reject_entries_not_in_3d(const TableReader& root);

// Reads [[gate]] and [[vent]] from the top level together: their names must be unique across both.
// `holes`: the named [[mold.hole]]s, for a gate's hole = "NAME". What the solver accepts and whether a
// pressure gate beats the front's p_c are checked after loading (solvers/case_checks).
Openings read_openings(const TableReader& root, const std::vector<NamedHole>& holes);

// The [[sensor]] entries, in file order (names unique among sensors); `at` is [x, y] in 2D, [x, y, z] in 3D.
std::vector<SensorSpec> read_sensors(const TableReader& root, int dimension);
// Every open_when / close_when of a gate names a [[sensor]].
void check_gate_sensors(const TableReader& root, const std::vector<GateSpec>& gates, const std::vector<SensorSpec>& sensors);
// Every close_when of a vent is "arrival" or names a [[sensor]].
void check_vent_sensors(const TableReader& root, const std::vector<VentSpec>& vents, const std::vector<SensorSpec>& sensors);

// The [[zone]] entries (with their [[zone.hole]]s), in file order.
std::vector<ZoneSpec> read_zones(const TableReader& root, const PreformProperties& bulk);

}  // namespace lcmsph::case_detail
