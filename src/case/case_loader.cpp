// load_case: read the file, parse it, apply --set overrides, validate section by section.
#include "case/case_loader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "case/case_readers.hpp"
#include "case/case_schema.hpp"
#include "case/did_you_mean.hpp"
#include "case/overrides.hpp"
#include "case/utf8.hpp"
#include "case/table_reader.hpp"
#include "case/toml_writer.hpp"

namespace lcmsph {
namespace {

using case_detail::TableReader;
using case_detail::TomlValue;

// toml11 explains a syntax error over several lines ("[error] toml::parse_array: missing array
// separator ...", then a source excerpt); the first line, without its prefixes, says what is wrong.
std::string first_message_line(const std::string& message) {
  std::string line = message.substr(0, message.find('\n'));
  if (line.starts_with("[error] ")) line.erase(0, std::string_view("[error] ").size());
  // "toml::parse_array: missing ..." names the parser function first; the user needs the rest.
  if (line.starts_with("toml::")) {
    const auto function_end = line.find(": ");
    if (function_end != std::string::npos) line.erase(0, function_end + 2);
  }
  return line.empty() ? "invalid TOML" : line;
}

// The top level holds only the documented tables; a stray key is most often a setting written
// above its table (or a misspelt table name), so the message points to where it belongs.
void reject_unknown_top_level_entries(const TableReader& root) {
  const std::vector<std::string> tables = case_detail::top_level_table_names();
  const auto unknown = root.first_unknown_key(tables);
  if (!unknown) return;
  const TomlValue& value = *root.find(*unknown);
  if (value.is_table() || value.is_array()) {
    root.fail(*unknown, "unknown table" + case_detail::did_you_mean(*unknown, tables));
  }
  for (const std::string& table : tables) {
    const auto& keys = case_detail::schema_keys(table);
    if (std::find(keys.begin(), keys.end(), *unknown) != keys.end()) {
      root.fail(*unknown, fmt::format("keys belong in a table, did you mean '{}.{}'?", table, *unknown));
    }
  }
  root.fail(*unknown, "unknown top-level key" + case_detail::did_you_mean(*unknown, tables));
}

Case read_case(const TomlValue& tree, const std::string& name) {
  const TableReader root(&tree, "", name);
  reject_unknown_top_level_entries(root);
  Case result;
  result.source_path = name;
  result.simulation = case_detail::read_simulation(root.table("simulation"));
  result.resin = case_detail::read_resin(root.table("resin"));
  result.preform = case_detail::read_preform(root.table("preform"), result.simulation.dimension);
  const bool part = result.simulation.dimension == 3;
  if (!part) result.zones = case_detail::read_zones(root, result.preform);
  result.capillary = case_detail::read_capillary(root.table("capillary"), result.resin);
  result.sph = case_detail::read_sph(root.table("sph"));
  result.darcy = case_detail::read_darcy(root.table("darcy"));
  result.air = case_detail::read_air(root.table("air"));
  if (part) {
    result.mold = case_detail::read_part_mold(root.table("mold"), name);
    auto openings = case_detail::read_part_openings(root);
    result.gates = std::move(openings.gates);
    result.vents = std::move(openings.vents);
    result.sensors = case_detail::read_sensors(root, 3);
    case_detail::check_gate_sensors(root, result.gates, result.sensors);
    case_detail::check_vent_sensors(root, result.vents, result.sensors);
    case_detail::reject_entries_not_in_3d(root);
  } else {
    case_detail::MoldSection mold = case_detail::read_mold(root.table("mold"));
    result.mold = std::move(mold.geometry);
    auto openings = case_detail::read_openings(root, mold.named_holes);
    result.gates = std::move(openings.gates);
    result.vents = std::move(openings.vents);
    result.sensors = case_detail::read_sensors(root, 2);
    case_detail::check_gate_sensors(root, result.gates, result.sensors);
    case_detail::check_vent_sensors(root, result.vents, result.sensors);
  }
  result.output = case_detail::read_output(root.table("output"));
  return result;
}

}  // namespace

namespace case_detail {

TomlValue parse_case_toml(const std::string& text, const std::string& name) {
  if (const auto bad = case_detail::first_invalid_utf8(text)) {
    const std::string_view before(text.data(), *bad);
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t line_start = before.rfind('\n') == std::string_view::npos ? 0 : before.rfind('\n') + 1;
    throw CaseError(fmt::format("{}:{}: not UTF-8: byte 0x{:02X} at column {} (a TOML file must be UTF-8)", name,
                                line, static_cast<unsigned>(static_cast<unsigned char>(text[*bad])), *bad - line_start + 1));
  }
  std::istringstream stream(text);
  try {
    return toml::parse<toml::preserve_comments>(stream, name);
  } catch (const toml::exception& error) {
    throw CaseError(case_detail::one_line(fmt::format(
        "{}:{}: TOML syntax error: {}", name, error.location().line(), first_message_line(error.what()))));
  }
}

}  // namespace case_detail

Case load_case_from_string(const std::string& text, const std::string& name,
                           const std::vector<std::string>& overrides) {
  TomlValue tree = case_detail::parse_case_toml(text, name);
  case_detail::apply_overrides(tree, overrides);
  Case result = read_case(tree, name);
  result.toml_text = case_detail::write_toml(tree);
  return result;
}

std::string read_case_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw CaseError(case_detail::one_line(fmt::format("{}: cannot open case file", path)));
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

Case load_case(const std::string& path, const std::vector<std::string>& overrides) {
  return load_case_from_string(read_case_file(path), path, overrides);
}

}  // namespace lcmsph
