#pragma once
// Where a key of a case was given, for the problems found after loading (the geometry, what the solver
// accepts, the physics): the checks name a key, this finds the line it came from.
#include <string>
#include <vector>

#include "case/case_loader.hpp"

namespace lcmsph {

// "NAME:LINE" where the file gives the key, "--set KEY=VALUE" where an override set it, "NAME" where
// it is not given at all. `text`, `name` and `overrides` as load_case_from_string took them. Keys:
// "table.key" ("sph.spacing", "mold.outline", "mold.hole"), "gate.NAME", "vent.NAME", "zone.NAME" and
// "sensor.NAME" (the entry's from, points, at or hole, or its header), "gate.NAME.KEY" (that key).
std::string case_key_source(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                            const std::string& dotted_key);

// The one-line CaseError "SOURCE: key 'KEY': MESSAGE" of a problem with `dotted_key`.
CaseError case_key_error(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                         const std::string& dotted_key, const std::string& message);

}  // namespace lcmsph
