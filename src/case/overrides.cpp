#include "case/overrides.hpp"

#include "case/utf8.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <sstream>

#include "case/case_loader.hpp"
#include "case/case_schema.hpp"
#include "case/did_you_mean.hpp"
#include "case/table_reader.hpp"
#include "case/toml_writer.hpp"

namespace lcmsph::case_detail {
namespace {

struct Override {
  std::string text;                    // as given: "resin.viscosity=0.2"
  std::string key;                     // "resin.viscosity"
  std::vector<std::string> key_parts;  // {"resin", "viscosity"}
  std::string value_text;              // "0.2"
};

[[noreturn]] void fail_override(const std::string& text, std::string_view what) {
  throw CaseError(one_line(fmt::format("{}: {}", override_source_name(text), what)));
}

std::string trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

std::vector<std::string> split_dotted(const std::string& key) {
  std::vector<std::string> parts;
  std::istringstream stream(key);
  for (std::string part; std::getline(stream, part, '.');) parts.push_back(trimmed(part));
  if (!key.empty() && key.back() == '.') parts.emplace_back();  // getline drops a trailing empty part
  return parts;
}

Override parse_override(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos) fail_override(text, "expected KEY=VALUE, e.g. --set resin.viscosity=0.2");
  Override parsed{text, trimmed(text.substr(0, equals)), {}, trimmed(text.substr(equals + 1))};
  parsed.key_parts = split_dotted(parsed.key);
  const bool has_empty_part = std::any_of(parsed.key_parts.begin(), parsed.key_parts.end(),
                                          [](const std::string& part) { return part.empty(); });
  if (parsed.key.empty() || has_empty_part) {
    fail_override(text, fmt::format("'{}' is not a dotted key such as resin.viscosity", parsed.key));
  }
  return parsed;
}

std::optional<TomlValue> parse_as_toml_value(const std::string& value_text, const std::string& source) {
  std::istringstream stream("value = " + value_text);
  try {
    const TomlValue document = toml::parse<toml::preserve_comments>(stream, source);
    const TomlTable& entries = document.as_table();
    // More than one entry means VALUE smuggled in a second line: not a single TOML value.
    if (entries.size() == 1 && entries.count("value") == 1) return entries.at("value");
  } catch (const toml::exception&) {
    // not TOML: handled by the caller
  }
  return std::nullopt;
}

// The value is parsed as a one-line TOML document named after the override, so it carries that
// name as its source location.
TomlValue parse_override_value(const Override& override_) {
  // TOML is UTF-8 (and toml11 misreads some other bytes: see utf8.hpp).
  if (first_invalid_utf8(override_.value_text)) fail_override(override_.text, "the value is not UTF-8 text");
  const std::string source = override_source_name(override_.text);
  if (auto value = parse_as_toml_value(override_.value_text, source)) return *value;
  // A bare word such as `auto` stands for the string "auto": spares quoting through the shell.
  if (auto word = parse_as_toml_value(quote_toml_string(override_.value_text), source)) return *word;
  fail_override(override_.text, "the value is neither a TOML value nor a plain word");
}

std::vector<const TomlValue*> entries_of_kind(const TomlValue& root, const std::string& kind) {
  std::vector<const TomlValue*> entries;
  const auto found = root.as_table().find(kind);
  if (found == root.as_table().end() || !found->second.is_array()) return entries;
  for (const auto& element : found->second.as_array()) {
    if (element.is_table()) entries.push_back(&element);
  }
  return entries;
}

std::optional<std::string> name_of(const TomlValue& entry) {
  const auto found = entry.as_table().find("name");
  if (found == entry.as_table().end() || !found->second.is_string()) return std::nullopt;
  return found->second.as_string().str;
}

std::vector<std::string> entry_names(const TomlValue& root, const std::string& kind) {
  std::vector<std::string> names;
  for (const TomlValue* entry : entries_of_kind(root, kind)) {
    if (auto name = name_of(*entry)) names.push_back(*name);
  }
  return names;
}

// Every key an override may name in this case, for "did you mean": TABLE.KEY for the plain tables,
// KIND.NAME.KEY for each named gate and vent.
std::vector<std::string> settable_keys(const TomlValue& root) {
  std::vector<std::string> keys;
  for (const std::string& table : top_level_table_names()) {
    const TableSchema& schema = *find_table_schema(table);
    const std::vector<std::string> prefixes =
        schema.array_of_tables ? entry_names(root, table) : std::vector<std::string>{""};
    for (const std::string& name : prefixes) {
      const std::string prefix = name.empty() ? table : table + "." + name;
      for (const std::string& key : schema.keys) keys.push_back(prefix + "." + key);
    }
  }
  return keys;
}

[[noreturn]] void fail_unknown_key(const TomlValue& root, const Override& override_) {
  fail_override(override_.text, fmt::format("unknown key '{}'{}", override_.key,
                                            did_you_mean(override_.key, settable_keys(root))));
}

// Replaces (or adds) `key` of `table`. The replaced value's comments (units, sources) are kept and
// the override is noted, so the case as run says what was changed on the command line.
void assign(TomlValue& table, const std::string& key, TomlValue value, const std::string& override_text) {
  TomlTable& entries = table.as_table();
  if (const auto existing = entries.find(key); existing != entries.end()) {
    value.comments() = existing->second.comments();
  }
  std::string note = " set by " + override_source_name(override_text);
  std::replace_if(
      note.begin(), note.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  value.comments().push_back(note);
  entries[key] = std::move(value);
}

void set_in_plain_table(TomlValue& root, const Override& override_, const TableSchema& schema,
                        TomlValue value) {
  const auto& parts = override_.key_parts;
  if (parts.size() == 1) {
    fail_override(override_.text, fmt::format("'{0}' is a table, set one of its keys, e.g. {0}.{1}=...",
                                              schema.path, schema.keys.front()));
  }
  const std::string nested = parts[0] + "." + parts[1];
  if (parts.size() > 2 && find_table_schema(nested) != nullptr) {
    fail_override(override_.text,
                  fmt::format("unknown key '{0}': [[{1}]] entries have no names, set the whole list, "
                              "e.g. {1}=[{{centre=[0.02, 0.04], radius=0.006}}]",
                              override_.key, nested));
  }
  const bool known = std::find(schema.keys.begin(), schema.keys.end(), parts[1]) != schema.keys.end();
  if (parts.size() != 2 || !known) fail_unknown_key(root, override_);

  TomlTable& top_level = root.as_table();
  // A table the file lacks is created: "sph.time_step=2e-6" works on a case without [sph].
  TomlValue& table = top_level.try_emplace(schema.path, TomlValue(TomlTable{})).first->second;
  if (!table.is_table()) {
    fail_override(override_.text, fmt::format("'{}' in the case file is not a table", schema.path));
  }
  assign(table, parts[1], std::move(value), override_.text);
}

TomlValue* find_named_entry(TomlValue& root, const std::string& kind, const std::string& name) {
  const auto found = root.as_table().find(kind);
  if (found == root.as_table().end() || !found->second.is_array()) return nullptr;
  for (TomlValue& element : found->second.as_array()) {
    if (element.is_table() && name_of(element) == name) return &element;
  }
  return nullptr;
}

void set_in_named_entry(TomlValue& root, const Override& override_, const TableSchema& schema,
                        TomlValue value) {
  const auto& parts = override_.key_parts;
  const std::string& kind = schema.path;
  if (parts.size() != 3) {
    fail_override(override_.text, fmt::format("expected {0}.NAME.KEY=VALUE, e.g. --set {0}.NAME.{1}=...",
                                              kind, schema.keys[1]));
  }
  const std::string& name = parts[1];
  const std::string& key = parts[2];
  if (std::find(schema.keys.begin(), schema.keys.end(), key) == schema.keys.end()) {
    fail_unknown_key(root, override_);
  }
  TomlValue* entry = find_named_entry(root, kind, name);
  if (entry == nullptr) {
    const std::vector<std::string> names = entry_names(root, kind);
    const std::string known = names.empty() ? fmt::format("the case has no named [[{}]]", kind)
                                            : fmt::format("{}s: '{}'", kind, fmt::join(names, "', '"));
    fail_override(override_.text,
                  fmt::format("no [[{}]] named '{}'{} ({})", kind, name, did_you_mean(name, names), known));
  }
  assign(*entry, key, std::move(value), override_.text);
}

void apply_override(TomlValue& root, const std::string& text) {
  const Override override_ = parse_override(text);
  TomlValue value = parse_override_value(override_);
  const TableSchema* schema = find_table_schema(override_.key_parts.front());
  if (schema == nullptr) fail_unknown_key(root, override_);
  if (schema->array_of_tables) {
    set_in_named_entry(root, override_, *schema, std::move(value));
  } else {
    set_in_plain_table(root, override_, *schema, std::move(value));
  }
}

}  // namespace

void apply_overrides(TomlValue& root, const std::vector<std::string>& overrides) {
  for (const std::string& text : overrides) apply_override(root, text);
}

}  // namespace lcmsph::case_detail
