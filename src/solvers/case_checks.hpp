#pragma once
// The checks of a loaded case that reach beyond its own keys: what the chosen solver accepts (its
// registry entry), the physics (a pressure gate must push harder than the front's capillary pressure),
// the geometry and the resolution, the preform zones, the solver's own checks and the sensors. The
// case reader (case/) checks each key by itself; these need the mold, the physics and the solvers.
#include <string>
#include <vector>

#include "case/case.hpp"
#include "case/case_loader.hpp"
#include "geometry/mold.hpp"

namespace lcmsph {

// The problems, in that order, each check running only when the ones before found nothing (a mold
// that is not one has no zones to check); empty when the case is sound. For a 3D part, what it cannot
// run yet (another solver than darcy_cv, gravity); reading its file and seeding it checks the rest
// (seed_part() of geometry/part_seeding.hpp).
std::vector<GeometryProblem> check_loaded_case(const Case& c);

// load_case_from_string, then check_loaded_case: the first problem becomes the CaseError
// "NAME:LINE: key 'KEY': MESSAGE" (the key's line in `text`, or the override that set it).
Case load_checked_case_from_string(const std::string& text, const std::string& name,
                                   const std::vector<std::string>& overrides = {});
// The same for the case file at `path`.
Case load_checked_case(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace lcmsph
