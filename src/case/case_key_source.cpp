#include "case/case_key_source.hpp"

#include <fmt/format.h>

#include "case/overrides.hpp"
#include "case/table_reader.hpp"

namespace lcmsph {

namespace {

using case_detail::TomlValue;

const TomlValue* member(const TomlValue& table, const std::string& key) {
  return table.is_table() && table.contains(key) ? &table.at(key) : nullptr;
}

// The [[KIND]] entry named `name`, or null.
const TomlValue* named_entry(const TomlValue& root, const std::string& kind, const std::string& name) {
  const TomlValue* entries = member(root, kind);
  if (entries == nullptr || !entries->is_array()) return nullptr;
  for (const TomlValue& entry : entries->as_array()) {
    const TomlValue* entry_name = member(entry, "name");
    if (entry_name != nullptr && entry_name->is_string() && entry_name->as_string().str == name) return &entry;
  }
  return nullptr;
}

const TomlValue* find_key(const TomlValue& root, const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return member(root, key);
  const std::string head = key.substr(0, dot), tail = key.substr(dot + 1);
  if (head == "gate" || head == "vent" || head == "zone" || head == "sensor") {
    const auto second = tail.find('.');
    const TomlValue* entry = named_entry(root, head, tail.substr(0, second));
    if (entry == nullptr) return nullptr;
    if (second != std::string::npos) return member(*entry, tail.substr(second + 1));
    for (const char* where : {"from", "points", "at", "hole"})
      if (const TomlValue* value = member(*entry, where)) return value;
    return entry;
  }
  const TomlValue* table = member(root, head);
  return table == nullptr ? nullptr : member(*table, tail);
}

}  // namespace

std::string case_key_source(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                            const std::string& dotted_key) {
  try {
    TomlValue tree = case_detail::parse_case_toml(text, name);
    case_detail::apply_overrides(tree, overrides);
    return case_detail::source_of(find_key(tree, dotted_key), name);
  } catch (const std::exception&) {
    return name;  // the case loaded, so this does not happen; the message stands without its line
  }
}

CaseError case_key_error(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                         const std::string& dotted_key, const std::string& message) {
  return CaseError(case_detail::one_line(
      fmt::format("{}: key '{}': {}", case_key_source(text, name, overrides, dotted_key), dotted_key, message)));
}

}  // namespace lcmsph
