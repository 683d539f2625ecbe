#include "app/load_validated_case.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <toml.hpp>

#include "case/case_loader.hpp"
#include "geometry/mold.hpp"
#include "solvers/derived_parameters.hpp"
#include "solvers/run_cost.hpp"

namespace lcmsph::app {

// Line of the TOML value a geometry problem is about ("mold.outline", "mold.hole", "gate.NAME",
// "vent.NAME", "sph.spacing"), looked up in the file; 0 when it cannot be found (e.g. set by --set).
unsigned case_key_line(const std::string& path, const std::string& key) {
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

std::optional<Case> load_validated_case(const std::string& path, const std::vector<std::string>& overrides) {
  try {
    Case c = load_case(path, overrides);
    const auto problems = check_geometry(c.mold, c.gates, c.vents, c.sph.spacing);
    if (!problems.empty()) {
      const GeometryProblem& first = problems.front();
      const unsigned line = case_key_line(path, first.key);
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

namespace lcmsph::app {

RunCost costly_case_check(const Case& c, const std::string& path, const std::string& out_dir, bool force, bool& refused) {
  const Mold mold(c.mold, c.gates, c.vents);
  const DerivedParameters d = derive_parameters(c, mold);
  const RunCost cost = estimate_run_cost(c, d);
  const std::vector<CostRefusal> refusals =
      cost_refusals(c, d, cost, physical_memory_bytes(), out_dir.empty() ? -1.0 : free_disk_bytes(out_dir));
  refused = !refusals.empty() && !force;
  if (refusals.empty()) return cost;
  // One line: the first reason with its line in the file, then the others.
  const unsigned line = case_key_line(path, refusals.front().key);
  std::string text = fmt::format("{}{}: key '{}': {}", path, line > 0 ? fmt::format(":{}", line) : "",
                                 refusals.front().key, refusals.front().message);
  for (std::size_t k = 1; k < refusals.size(); ++k)
    text += fmt::format("; also key '{}': {}", refusals[k].key, refusals[k].message);
  fmt::print(stderr, "{}: {}{}\n", force ? "warning" : "error", text,
             force ? " (--force: running anyway)" : "; --force runs it anyway");
  return cost;
}

}  // namespace lcmsph::app
