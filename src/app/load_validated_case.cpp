#include "app/load_validated_case.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "case/case_key_source.hpp"
#include "geometry/mold.hpp"
#include "geometry/part_openings.hpp"
#include "solvers/case_checks.hpp"
#include "solvers/derived_parameters.hpp"

namespace lcmsph::app {

std::optional<Case> load_validated_case(const std::string& path, const std::vector<std::string>& overrides) {
  try {
    return load_checked_case(path, overrides);
  } catch (const CaseError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}: {}\n", path, e.what());
  }
  return std::nullopt;
}

namespace {

// One line: the first reason with its line in the file, then the others.
void report_refusals(const std::vector<CostRefusal>& refusals, const std::string& path,
                     const std::vector<std::string>& overrides, bool force, bool& refused) {
  refused = !refusals.empty() && !force;
  if (refusals.empty()) return;
  std::string text =
      case_key_error(read_case_file(path), path, overrides, refusals.front().key, refusals.front().message).what();
  for (std::size_t k = 1; k < refusals.size(); ++k)
    text += fmt::format("; also key '{}': {}", refusals[k].key, refusals[k].message);
  fmt::print(stderr, "{}: {}{}\n", force ? "warning" : "error", text,
             force ? " (--force: running anyway)" : "; --force runs it anyway");
}

}  // namespace

RunCost costly_case_check(const Case& c, const std::string& path, const std::vector<std::string>& overrides,
                          const std::string& out_dir, bool force, bool& refused) {
  const Mold mold(c.mold, c.gates, c.vents);
  const DerivedParameters d = derive_parameters(c, mold);
  const RunCost cost = estimate_run_cost(c, d);
  report_refusals(cost_refusals(c, d, cost, physical_memory_bytes(), out_dir.empty() ? -1.0 : free_disk_bytes(out_dir)),
                  path, overrides, force, refused);
  return cost;
}

std::vector<double> gate_areas(const Case& c, const SurfaceMesh& surface) {
  const PartOpenings openings(surface, c.gates, c.vents, c.mold.unit, c.sph.spacing);
  std::vector<double> areas;
  for (std::size_t g = 0; g < openings.gates(); ++g) areas.push_back(openings.all()[g].area);
  return areas;
}

PartCost costly_part_check(const Case& c, const SurfaceMesh& surface, const std::vector<double>& gate_areas,
                           const std::string& path,
                           const std::vector<std::string>& overrides, const std::string& out_dir, bool force,
                           bool& refused) {
  const PartCost cost = estimate_part_run_cost(c, surface, gate_areas);
  report_refusals(part_cost_refusals(c, cost, physical_memory_bytes(), out_dir.empty() ? -1.0 : free_disk_bytes(out_dir)),
                  path, overrides, force, refused);
  return cost;
}

}  // namespace lcmsph::app
