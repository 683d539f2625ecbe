#include "app/load_validated_case.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <toml.hpp>

#include "case/case_loader.hpp"
#include "geometry/mold.hpp"
#include "geometry/preform_map.hpp"
#include "physics/directional_mobility.hpp"
#include "sph/kernel.hpp"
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
    if (head == "gate" || head == "vent" || head == "zone" || head == "sensor") {
      if (!root.contains(head)) return 0;
      for (const toml::value& entry : toml::find<toml::array>(root, head))
        if (entry.is_table() && entry.contains("name") && entry.at("name").is_string() &&
            entry.at("name").as_string().str == tail)
          return line(entry.contains("from")     ? entry.at("from")
                      : entry.contains("points") ? entry.at("points")  // a zone
                      : entry.contains("at")     ? entry.at("at")      // a sensor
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

// The Darcy solver's anisotropic Laplacian needs directional weights that reproduce each tensor on the
// particle lattice (physics/directional_mobility.hpp); beyond about K1/K2 = 10 there are none.
std::vector<GeometryProblem> check_anisotropy(const Case& c) {
  std::vector<GeometryProblem> problems;
  const Kernel kernel(c.sph.kernel, c.sph.smoothing_ratio * c.sph.spacing, 2);
  auto check = [&](const PreformProperties& p, const std::string& key) {
    if (p.isotropic()) return;
    const Tensor2 k = principal_tensor(p.permeability, p.permeability_2, p.angle_deg);
    if (calibrate_directional_mobility(kernel, c.sph.spacing, k)) return;
    problems.push_back({key, fmt::format("K1/K2 = {:.3g} is too anisotropic for the particle lattice's directions at "
                                         "sph.smoothing_ratio = {:g} (K1/K2 between 1/10 and 10 works at any angle)",
                                         p.permeability / p.permeability_2, c.sph.smoothing_ratio)});
  };
  check(c.preform, "preform.permeability_2");
  for (const ZoneSpec& z : c.zones) check(z.preform, "zone." + z.name);
  return problems;
}

// A sensor must lie in the cavity (not in a hole, not in a wall).
std::vector<GeometryProblem> check_sensors(const Case& c) {
  std::vector<GeometryProblem> problems;
  const Mold mold(c.mold, c.gates, c.vents);
  for (const SensorSpec& s : c.sensors)
    if (!mold.inside_cavity(s.at))
      problems.push_back({"sensor." + s.name, fmt::format("sensor '{}' at ({:g}, {:g}) is not inside the mold's cavity",
                                                          s.name, s.at.x, s.at.y)});
  return problems;
}

std::optional<Case> load_validated_case(const std::string& path, const std::vector<std::string>& overrides) {
  try {
    Case c = load_case(path, overrides);
    auto problems = check_geometry(c.mold, c.gates, c.vents, c.sph.spacing);
    if (problems.empty() && !c.zones.empty()) problems = check_zones(c.zones, Mold(c.mold, c.gates, c.vents));
    if (problems.empty() && c.simulation.solver == "darcy") problems = check_anisotropy(c);
    if (problems.empty()) problems = check_sensors(c);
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
