#pragma once
// geometry.json, written beside case.toml when a run starts: the mold (outline, holes), the gates,
// vents, preform zones and sensors, in SI units, with the few numbers the figures need (spacing, fill
// threshold, the resin's and the bulk preform's). The figure tools read it instead of parsing the case
// file a second time (one reader per format). Layout: docs/output.md.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "case/case.hpp"

namespace lcmsph {

nlohmann::json geometry_json(const Case& c);

// Atomically; throws OutputError when it cannot be written.
void write_geometry_json(const std::filesystem::path& file, const Case& c);

}  // namespace lcmsph
