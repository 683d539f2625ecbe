#include "app/load_validated_case.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <toml.hpp>

#include "case/case_loader.hpp"
#include "geometry/mold.hpp"

namespace lcmsph::app {

namespace {

// Line of the TOML value a geometry problem is about ("mold.outline", "mold.hole", "gate.NAME",
// "vent.NAME", "sph.spacing"), looked up in the file; 0 when it cannot be found (e.g. set by --set).
unsigned line_of_key(const std::string& path, const std::string& key) {
  try {
    const toml::value root = toml::parse(path);
    auto line = [](const toml::value& v) { return static_cast<unsigned>(v.location().line()); };
    const auto dot = key.find('.');
    const std::string head = key.substr(0, dot), tail = dot == std::string::npos ? "" : key.substr(dot + 1);
    if (head == "gate" || head == "vent") {
      if (!root.contains(head)) return 0;
      for (const toml::value& entry : toml::find<toml::array>(root, head))
        if (entry.is_table() && entry.contains("name") && entry.at("name").is_string() &&
            entry.at("name").as_string().str == tail)
          return line(entry.contains("from")   ? entry.at("from")
                      : entry.contains("hole") ? entry.at("hole")  // a gate round a hole
                                               : entry);
      return 0;
    }
    if (root.contains(head) && root.at(head).is_table() && root.at(head).contains(tail))
      return line(root.at(head).at(tail));
  } catch (const std::exception&) {
  }
  return 0;
}

}  // namespace

std::optional<Case> load_validated_case(const std::string& path, const std::vector<std::string>& overrides) {
  try {
    Case c = load_case(path, overrides);
    const auto problems = check_geometry(c.mold, c.gates, c.vents, c.sph.spacing);
    if (!problems.empty()) {
      const GeometryProblem& first = problems.front();
      const unsigned line = line_of_key(path, first.key);
      fmt::print(stderr, "error: {}{}: key '{}': {}\n", path, line > 0 ? fmt::format(":{}", line) : "", first.key,
                 first.message);
      return std::nullopt;
    }
    return c;
  } catch (const CaseError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}: {}\n", path, e.what());
  }
  return std::nullopt;
}

}  // namespace lcmsph::app
