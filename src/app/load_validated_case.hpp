#pragma once
#include <optional>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "solvers/part_run_cost.hpp"
#include "solvers/run_cost.hpp"

namespace lcmsph::app {
// The case file through both gates of validation: the TOML loader (keys, types, values) and the checks
// of the loaded case (solvers/case_checks: what the solver accepts, the geometry, the zones, the
// sensors). On bad input prints one line "error: ..." on stderr and returns nothing.
std::optional<Case> load_validated_case(const std::string& path, const std::vector<std::string>& overrides);

// The run's estimated cost, with one line "error: FILE:LINE: key 'K': ..." on stderr per reason to
// refuse it (memory, wall time, end time, output volume against the free space where `out_dir` will
// be, when given); `refused` is set unless `force`, which turns the errors into warnings. `path` and
// `overrides` as the case was loaded, for the keys' lines.
RunCost costly_case_check(const Case& c, const std::string& path, const std::vector<std::string>& overrides,
                          const std::string& out_dir, bool force, bool& refused);

// The same for a 3D part, from its surface (read_part_surface) and its gates' areas before it is seeded.
// Each gate's area on a 3D part's surface, m^2 (PartOpenings; throws PartError as it does).
std::vector<double> gate_areas(const Case& c, const SurfaceMesh& surface);
PartCost costly_part_check(const Case& c, const SurfaceMesh& surface, const std::vector<double>& gate_areas,
                           const std::string& path,
                           const std::vector<std::string>& overrides, const std::string& out_dir, bool force,
                           bool& refused);
}  // namespace lcmsph::app
