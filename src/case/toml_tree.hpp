#pragma once
// The parsed case file as toml11 gives it, before validation. Internal to src/case.
// Comments are kept so that the case as run (Case::toml_text) still carries the user's notes (units,
// sources).
#include <string>
#include <string_view>
#include <toml.hpp>

namespace lcmsph::case_detail {

using TomlValue = toml::basic_value<toml::preserve_comments>;
using TomlTable = TomlValue::table_type;
using TomlArray = TomlValue::array_type;

// Values given by --set are parsed as TOML "files" named after the override, so that every value in
// the tree knows where it came from and messages can point at the override instead of a file line.
inline std::string override_source_name(std::string_view override_text) {
  return "--set " + std::string(override_text);
}
inline bool is_override_source(std::string_view source_name) {
  return source_name.starts_with("--set ");
}

// The TOML text of a case file, parsed (case_loader.cpp). Throws CaseError, one line, for text that is
// not UTF-8 or not TOML.
TomlValue parse_case_toml(const std::string& text, const std::string& name);

}  // namespace lcmsph::case_detail
