#include "case/table_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "case/case_loader.hpp"
#include "case/did_you_mean.hpp"
#include "case/toml_writer.hpp"

namespace lcmsph::case_detail {
namespace {

std::string format_number(double x) {
  return fmt::format("{}", x);
}  // shortest exact form

// Integers are accepted wherever a real number is expected: `density = 1400` means 1400.0.
std::optional<double> as_double(const TomlValue& value) {
  if (value.is_integer()) return static_cast<double>(value.as_integer());
  if (value.is_floating()) return value.as_floating();
  return std::nullopt;
}

double to_number(const TomlValue& value, std::string_view key, const std::string& case_name,
                 const Interval& allowed) {
  const std::optional<double> x = as_double(value);
  if (!x) fail_at(&value, case_name, key, "expected a number, found " + describe_value(value));
  if (!std::isfinite(*x))
    fail_at(&value, case_name, key, "expected a finite number, found " + format_number(*x));
  if (!allowed.contains(*x)) {
    fail_at(&value, case_name, key, fmt::format("must be {}, got {}", allowed.describe(), format_number(*x)));
  }
  return *x;
}

// The coordinates of a point [x, y] (dimension 2) or [x, y, z] (3), all finite.
std::array<double, 3> to_coordinates(const TomlValue& value, std::string_view key, const std::string& case_name,
                                     std::size_t dimension) {
  const char* form = dimension == 2 ? "[x, y]" : "[x, y, z]";
  if (!value.is_array() || value.as_array().size() != dimension) {
    fail_at(&value, case_name, key, fmt::format("expected a point {}, found {}", form, describe_value(value)));
  }
  std::array<double, 3> coordinates{};
  for (std::size_t a = 0; a < dimension; ++a) {
    const TomlValue& coordinate = value.as_array()[a];
    const std::optional<double> number = as_double(coordinate);
    if (!number || !std::isfinite(*number)) {
      fail_at(&coordinate, case_name, key,
              fmt::format("expected a point {} of {} finite numbers, but {} is {}", form,
                          dimension == 2 ? "two" : "three", "xyz"[a], describe_value(coordinate)));
    }
    coordinates[a] = *number;
  }
  return coordinates;
}

Vec2 to_point(const TomlValue& value, std::string_view key, const std::string& case_name) {
  const auto c = to_coordinates(value, key, case_name, 2);
  return {c[0], c[1]};
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "\"" : ", \"") + name + "\"";
  return list;
}

}  // namespace

bool Interval::contains(double x) const {
  const bool above_low = low_included ? x >= low : x > low;
  const bool below_high = high_included ? x <= high : x < high;
  return above_low && below_high;
}

std::string Interval::describe() const {
  const bool has_low = std::isfinite(low);
  const bool has_high = std::isfinite(high);
  if (has_low && has_high) {
    return fmt::format("in {}{}, {}{}", low_included ? '[' : '(', format_number(low), format_number(high),
                       high_included ? ']' : ')');
  }
  if (has_low) return fmt::format("{} {}", low_included ? ">=" : ">", format_number(low));
  if (has_high) return fmt::format("{} {}", high_included ? "<=" : "<", format_number(high));
  return "a number";
}

std::string one_line(std::string_view text) {
  std::string line;
  for (const char c : text) {
    if (c == '\n') {
      line += "\\n";
    } else if (c == '\r') {
      line += "\\r";
    } else {
      line += c;
    }
  }
  return line;
}

std::string source_of(const TomlValue* value, const std::string& case_name) {
  if (value == nullptr) return case_name;
  const toml::source_location location = value->location();
  if (location.file_name() == case_name) return fmt::format("{}:{}", case_name, location.line());
  if (is_override_source(location.file_name())) return location.file_name();
  return case_name;
}

void fail_at(const TomlValue* value, const std::string& case_name, std::string_view dotted_key,
             std::string_view what) {
  throw CaseError(one_line(fmt::format("{}: key '{}': {}", source_of(value, case_name), dotted_key, what)));
}

std::string describe_value(const TomlValue& value) {
  switch (value.type()) {
    case toml::value_t::boolean:
      return fmt::format("a boolean ({})", value.as_boolean());
    case toml::value_t::integer:
      return fmt::format("an integer ({})", value.as_integer());
    case toml::value_t::floating:
      return fmt::format("a floating-point number ({})", value.as_floating());
    case toml::value_t::string:
      return fmt::format("a string ({})", quote_toml_string(value.as_string().str));
    case toml::value_t::array: {
      const std::size_t size = value.as_array().size();
      if (size == 0) return "an empty array";
      return fmt::format("an array of {} element{}", size, size == 1 ? "" : "s");
    }
    case toml::value_t::table:
      return "a table";
    case toml::value_t::empty:
      return "nothing";
    default:
      return "a date/time";
  }
}

TableReader::TableReader(const TomlValue* table, std::string label, std::string case_name)
    : table_(table), label_(std::move(label)), case_name_(std::move(case_name)) {}

std::string TableReader::dotted(std::string_view key) const {
  return label_.empty() ? std::string(key) : fmt::format("{}.{}", label_, key);
}

const TomlValue* TableReader::find(std::string_view key) const {
  if (table_ == nullptr) return nullptr;
  const TomlTable& entries = table_->as_table();
  const auto found = entries.find(std::string(key));
  return found == entries.end() ? nullptr : &found->second;
}

TableReader TableReader::relabelled(std::string label) const {
  return TableReader(table_, std::move(label), case_name_);
}

void TableReader::fail(std::string_view key, std::string_view what) const {
  // A missing key is reported at the table that should hold it; the top level has no line of its own.
  const TomlValue* value = find(key);
  const TomlValue* where = value ? value : (label_.empty() ? nullptr : table_);
  fail_at(where, case_name_, dotted(key), what);
}

void TableReader::fail_table(std::string_view what) const {
  fail_at(label_.empty() ? nullptr : table_, case_name_, label_, what);
}

std::optional<std::string> TableReader::first_unknown_key(const std::vector<std::string>& known) const {
  if (table_ == nullptr) return std::nullopt;
  // File order, not hash order, so that the same file always gives the same message.
  const TomlTable::value_type* first = nullptr;
  for (const auto& entry : table_->as_table()) {
    if (std::find(known.begin(), known.end(), entry.first) != known.end()) continue;
    if (first == nullptr || entry.second.location().line() < first->second.location().line()) {
      first = &entry;
    }
  }
  return first ? std::optional<std::string>(first->first) : std::nullopt;
}

void TableReader::reject_unknown_keys(const std::vector<std::string>& known) const {
  if (const auto unknown = first_unknown_key(known)) {
    fail(*unknown, "unknown key" + did_you_mean(*unknown, known));
  }
}

TableReader TableReader::table(std::string_view key) const {
  const TomlValue* value = find(key);
  if (value != nullptr && !value->is_table()) {
    fail(key, fmt::format("expected a table [{}], found {}", dotted(key), describe_value(*value)));
  }
  return TableReader(value, dotted(key), case_name_);
}

std::vector<TableReader> TableReader::array_of_tables(std::string_view key) const {
  const TomlValue* value = find(key);
  if (value == nullptr) return {};
  if (!value->is_array()) {
    fail(key,
         fmt::format("expected an array of tables [[{}]], found {}", dotted(key), describe_value(*value)));
  }
  std::vector<TableReader> entries;
  const TomlArray& elements = value->as_array();
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const std::string label = fmt::format("{}[{}]", dotted(key), i + 1);
    if (!elements[i].is_table()) {
      fail_at(&elements[i], case_name_, label, "expected a table, found " + describe_value(elements[i]));
    }
    entries.emplace_back(&elements[i], label, case_name_);
  }
  return entries;
}

const TomlValue& TableReader::require(std::string_view key) const {
  const TomlValue* value = find(key);
  if (value == nullptr) fail(key, "required key is missing");
  return *value;
}

double TableReader::number(std::string_view key, const Interval& allowed) const {
  return to_number(require(key), dotted(key), case_name_, allowed);
}

double TableReader::number_or(std::string_view key, double fallback, const Interval& allowed) const {
  return find(key) ? number(key, allowed) : fallback;
}

std::optional<double> TableReader::optional_number(std::string_view key, const Interval& allowed) const {
  return find(key) ? std::optional<double>(number(key, allowed)) : std::nullopt;
}

int TableReader::integer_or(std::string_view key, int fallback, int minimum) const {
  const TomlValue* value = find(key);
  if (value == nullptr) return fallback;
  if (!value->is_integer()) fail(key, "expected an integer, found " + describe_value(*value));
  const auto integer = value->as_integer();
  if (integer < minimum) fail(key, fmt::format("must be >= {}, got {}", minimum, integer));
  if (integer > std::numeric_limits<int>::max()) fail(key, fmt::format("{} is too large", integer));
  return static_cast<int>(integer);
}

bool TableReader::boolean_or(std::string_view key, bool fallback) const {
  const TomlValue* value = find(key);
  if (value == nullptr) return fallback;
  if (!value->is_boolean()) fail(key, "expected true or false, found " + describe_value(*value));
  return value->as_boolean();
}

std::string TableReader::string(std::string_view key) const {
  const TomlValue& value = require(key);
  if (!value.is_string()) fail(key, "expected a string, found " + describe_value(value));
  return value.as_string().str;
}

Vec2 TableReader::point(std::string_view key) const {
  return to_point(require(key), dotted(key), case_name_);
}

Vec2 TableReader::point_or(std::string_view key, Vec2 fallback) const {
  return find(key) ? point(key) : fallback;
}

Vec3 TableReader::point3(std::string_view key) const {
  const auto c = to_coordinates(require(key), dotted(key), case_name_, 3);
  return {c[0], c[1], c[2]};
}

std::vector<Vec2> TableReader::polygon(std::string_view key) const { return points(key, 3); }

std::vector<Vec2> TableReader::points(std::string_view key, std::size_t min_points) const {
  const TomlValue& value = require(key);
  if (!value.is_array()) {
    fail(key, "expected an array of points [[x, y], ...], found " + describe_value(value));
  }
  const TomlArray& elements = value.as_array();
  if (elements.size() < min_points) {
    fail(key, fmt::format("{} needs at least {} points, found {}", min_points == 3 ? "a polygon" : "a table",
                          min_points, elements.size()));
  }
  std::vector<Vec2> points;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    points.push_back(to_point(elements[i], fmt::format("{}[{}]", dotted(key), i + 1), case_name_));
  }
  return points;
}

std::optional<std::size_t> TableReader::choice_index(std::string_view key,
                                                     const std::vector<std::string>& names) const {
  const TomlValue* value = find(key);
  if (value == nullptr) return std::nullopt;
  if (!value->is_string()) {
    fail(key, fmt::format("expected one of {}, found {}", quoted_list(names), describe_value(*value)));
  }
  const std::string& text = value->as_string().str;
  const auto found = std::find(names.begin(), names.end(), text);
  if (found == names.end()) {
    fail(key, fmt::format("unknown value {}, accepted values: {}{}", quote_toml_string(text),
                          quoted_list(names), did_you_mean(text, names)));
  }
  return static_cast<std::size_t>(found - names.begin());
}

}  // namespace lcmsph::case_detail
