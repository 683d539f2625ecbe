#include "case/case_schema.hpp"

#include <algorithm>
#include <cstdlib>

namespace lcmsph::case_detail {
namespace {

const std::vector<TableSchema>& all_tables() {
  // Immutable data: built once on first use, never changed.
  static const std::vector<TableSchema> tables = {
      {"simulation",
       false,
       {"solver", "dimension", "end_time", "output_interval", "fill_threshold", "gravity"}},
      {"resin", false, {"viscosity", "density", "surface_tension", "contact_angle"}},
      {"preform", false, {"porosity", "permeability", "permeability_2", "angle", "forchheimer", "permeability_3", "axis_1", "axis_2"}},
      {"zone", true, {"name", "points", "hole", "porosity", "permeability", "permeability_2", "angle", "forchheimer"}},
      {"zone.hole", true, {"points"}},
      {"capillary", false, {"pressure", "method"}},
      {"sph",
       false,
       {"spacing", "smoothing_ratio", "kernel", "max_density_variation", "sound_speed", "time_step", "cfl",
        "darcy", "viscosity", "wall_layers", "shifting", "density_diffusion", "pressure_gradient", "density_filter", "density_filter_every"}},
      {"darcy", false, {"courant", "linear_solver", "tolerance", "shifting", "max_time_step"}},
      {"air", false, {"ambient_pressure", "trapped"}},
      {"mold", false, {"outline", "hole", "file", "unit"}},
      {"mold.hole", true, {"name", "centre", "center", "radius", "points"}},
      {"gate", true, {"name", "from", "to", "hole", "surface", "centre", "center", "radius", "normal", "size", "along", "port", "velocity",
                      "pressure", "open_at", "open_when", "close_at", "close_when"}},
      {"vent", true, {"name", "from", "to", "surface", "centre", "center", "radius", "normal", "size", "along", "close_at",
                      "close_when"}},
      {"sensor", true, {"name", "at"}},
      {"output", false, {"snapshots", "snapshot_interval", "checkpoint_interval", "checkpoint_wall_interval"}},
  };
  return tables;
}

}  // namespace

const TableSchema* find_table_schema(std::string_view path) {
  const auto& tables = all_tables();
  const auto found = std::find_if(tables.begin(), tables.end(),
                                  [&](const TableSchema& table) { return table.path == path; });
  return found == tables.end() ? nullptr : &*found;
}

const std::vector<std::string>& schema_keys(std::string_view path) {
  const TableSchema* table = find_table_schema(path);
  if (table == nullptr) std::abort();  // only ever called with the paths listed above
  return table->keys;
}

std::vector<std::string> top_level_table_names() {
  std::vector<std::string> names;
  for (const auto& table : all_tables()) {
    if (table.path.find('.') == std::string::npos) names.push_back(table.path);
  }
  return names;
}

std::size_t schema_rank(std::string_view table_path, std::string_view key) {
  std::vector<std::string> keys;
  if (table_path.empty()) {
    keys = top_level_table_names();
  } else if (const TableSchema* table = find_table_schema(table_path)) {
    keys = table->keys;
  }
  const auto found = std::find(keys.begin(), keys.end(), key);
  return static_cast<std::size_t>(found - keys.begin());  // keys.size() when unknown: last
}

}  // namespace lcmsph::case_detail
