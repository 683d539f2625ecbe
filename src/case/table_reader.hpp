#pragma once
// Typed, checked reading of one table of the case tree. Every failure throws a CaseError that names
// the source (file and line, or the --set override), the dotted key and what is wrong.
// Internal to src/case.
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "case/toml_tree.hpp"
#include "common/vec2.hpp"
#include "common/vec3.hpp"

namespace lcmsph::case_detail {

// The values a number may take, e.g. (0, 1] for a porosity.
struct Interval {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_included = false;
  bool high_included = false;

  static Interval any() { return {}; }
  static Interval positive() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Interval non_negative() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Interval closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Interval open_closed(double lo, double hi) { return {lo, hi, false, true}; }  // (lo, hi]

  bool contains(double x) const;
  std::string describe() const;  // "> 0", ">= 0", "in (0, 1]"
};

// An accepted spelling of an enumerated setting and what it stands for.
template <class T>
struct Choice {
  std::string_view name;
  T value;
};

// `text` with line breaks written as \n: a CaseError message is one line, whatever the input held.
std::string one_line(std::string_view text);

// "FILE:LINE" when `value` came from the case file, "--set KEY=VALUE" when from an override, and
// just the case name when it has no place of its own (nullptr, or a table an override created).
std::string source_of(const TomlValue* value, const std::string& case_name);

// Throws CaseError "SOURCE: key 'KEY': WHAT" with SOURCE taken from `value` as above.
[[noreturn]] void fail_at(const TomlValue* value, const std::string& case_name, std::string_view dotted_key,
                          std::string_view what);

// "a string (\"auto\")", "an array of 3 elements", ...: what was found, for type errors.
std::string describe_value(const TomlValue& value);

class TableReader {
 public:
  // `table` is nullptr when the table is absent from the case. `label` is its dotted name in
  // messages ("resin", "gate.inlet", "mold.hole[2]"); "" stands for the top level.
  TableReader(const TomlValue* table, std::string label, std::string case_name);

  bool present() const { return table_ != nullptr; }
  const std::string& label() const { return label_; }
  const std::string& case_name() const { return case_name_; }
  std::string dotted(std::string_view key) const;     // "resin" + "viscosity" -> "resin.viscosity"
  const TomlValue* find(std::string_view key) const;  // nullptr when absent
  TableReader relabelled(std::string label) const;

  // Fails at the key's value when it is present, otherwise at the table that should hold it.
  [[noreturn]] void fail(std::string_view key, std::string_view what) const;
  // Fails at the table itself, naming it by its label.
  [[noreturn]] void fail_table(std::string_view what) const;

  // The first key (in file order) not in `known`, if any.
  std::optional<std::string> first_unknown_key(const std::vector<std::string>& known) const;
  // Fails on the first key not in `known`, suggesting the nearest known one.
  void reject_unknown_keys(const std::vector<std::string>& known) const;

  // A sub-table; a reader of nothing (present() == false) when absent.
  TableReader table(std::string_view key) const;
  // The entries of an array of tables ([[gate]]), labelled "key[1]", "key[2]", ...; empty when absent.
  std::vector<TableReader> array_of_tables(std::string_view key) const;

  double number(std::string_view key, const Interval& allowed) const;  // required
  double number_or(std::string_view key, double fallback, const Interval& allowed) const;
  std::optional<double> optional_number(std::string_view key, const Interval& allowed) const;
  int integer_or(std::string_view key, int fallback, int minimum) const;
  bool boolean_or(std::string_view key, bool fallback) const;
  std::string string(std::string_view key) const;  // required
  Vec2 point(std::string_view key) const;          // required [x, y]
  Vec2 point_or(std::string_view key, Vec2 fallback) const;
  Vec3 point3(std::string_view key) const;         // required [x, y, z]
  std::vector<Vec2> polygon(std::string_view key) const;  // required, at least 3 points
  std::vector<Vec2> points(std::string_view key, std::size_t min_points) const;  // required [[x, y], ...]

  template <class T>
  T choice_or(std::string_view key, const std::vector<Choice<T>>& choices, T fallback) const {
    std::vector<std::string> names;
    for (const auto& choice : choices) names.emplace_back(choice.name);
    const std::optional<std::size_t> index = choice_index(key, names);
    return index ? choices[*index].value : fallback;
  }

 private:
  const TomlValue& require(std::string_view key) const;
  // Index into `names` of the string at `key`; nullopt when absent; fails on anything else.
  std::optional<std::size_t> choice_index(std::string_view key, const std::vector<std::string>& names) const;

  const TomlValue* table_;
  std::string label_;
  std::string case_name_;
};

}  // namespace lcmsph::case_detail
