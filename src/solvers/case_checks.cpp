#include "solvers/case_checks.hpp"

#include <fmt/format.h>

#include "case/case_key_source.hpp"
#include "geometry/preform_map.hpp"
#include "physics/capillary_csf.hpp"
#include "solvers/solver_registry.hpp"

namespace lcmsph {

namespace {

// `what` ("pressure-driven gates") needs one of the solvers that `accepts`; the message names them.
GeometryProblem unsupported_gate(const GateSpec& g, const std::string& key, const std::string& what,
                                 bool (*accepts)(const GateSupport&), std::string_view limits) {
  std::vector<std::string> names;
  for (const SolverEntry* entry : solver_entries())
    if (accepts(entry->gates)) names.push_back(fmt::format("\"{}\"", solver_name(entry->kind)));
  return {fmt::format("gate.{}.{}", g.name, key),
          fmt::format("{} need simulation.solver = {} ({})", what, fmt::join(names, " or "), limits)};
}

// A gate round a hole, then a pressure gate, each where the solver has none.
std::vector<GeometryProblem> check_solver_gates(const Case& c) {
  const GateSupport& support = solver_entry(c.simulation.solver).gates;
  for (const GateSpec& g : c.gates) {
    if (g.hole >= 0 && !support.hole)
      return {unsupported_gate(g, "hole", "gates round a hole", [](const GateSupport& s) { return s.hole; },
                               support.limits)};
    if (g.drive == GateDrive::pressure && !support.pressure)
      return {unsupported_gate(g, "pressure", "pressure-driven gates", [](const GateSupport& s) { return s.pressure; },
                               support.limits)};
  }
  return {};
}

// The front sits at p_c: with p_c >= P (a non-wetting resin) nothing would ever come in.
std::vector<GeometryProblem> check_gate_pressures(const Case& c) {
  const double front_pressure = case_capillary_pressure(c);
  for (const GateSpec& g : c.gates)
    if (g.drive == GateDrive::pressure && g.pressure <= front_pressure)
      return {{fmt::format("gate.{}.pressure", g.name),
               fmt::format("must be > the capillary pressure at the front, p_c = {:.6g} Pa, got {}: the resin would "
                           "not come in", front_pressure, g.pressure)}};
  return {};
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

}  // namespace

// What a 3D part cannot run yet (its file's own checks come with its seeding, geometry/part_seeding).
std::vector<GeometryProblem> check_part_case(const Case& c) {
  if (c.simulation.solver != SolverKind::darcy_cv)
    return {{"simulation.solver", fmt::format("\"{}\" does not run a 3D part yet: \"darcy_cv\" does",
                                              solver_name(c.simulation.solver))}};
  if (c.simulation.gravity.x != 0.0 || c.simulation.gravity.y != 0.0)
    return {{"simulation.gravity", "gravity in a 3D part is not available yet"}};
  return {};
}

std::vector<GeometryProblem> check_loaded_case(const Case& c) {
  if (c.simulation.dimension == 3) return check_part_case(c);
  const SolverEntry& solver = solver_entry(c.simulation.solver);
  auto problems = check_solver_gates(c);
  if (problems.empty()) problems = check_gate_pressures(c);
  if (problems.empty()) problems = check_geometry(c.mold, c.gates, c.vents, c.sph.spacing);
  if (problems.empty() && !c.zones.empty()) problems = check_zones(c.zones, Mold(c.mold, c.gates, c.vents));
  if (problems.empty() && solver.check_case != nullptr) problems = solver.check_case(c);
  if (problems.empty()) problems = check_sensors(c);
  return problems;
}

Case load_checked_case_from_string(const std::string& text, const std::string& name,
                                   const std::vector<std::string>& overrides) {
  Case c = load_case_from_string(text, name, overrides);
  const std::vector<GeometryProblem> problems = check_loaded_case(c);
  if (!problems.empty()) throw case_key_error(text, name, overrides, problems.front().key, problems.front().message);
  return c;
}

Case load_checked_case(const std::string& path, const std::vector<std::string>& overrides) {
  return load_checked_case_from_string(read_case_file(path), path, overrides);
}

}  // namespace lcmsph
