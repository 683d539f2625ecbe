#pragma once
// The end-of-run summary (summary.json): what happened, how long it took, the numbers worth comparing
// between runs.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace lcmsph {

// How a run ended.
// sealed: every vent has closed while a velocity gate feeds a mold with no air left (no solution).
enum class RunStatus { filled, end_time, diverged, interrupted, sealed };
// "filled", "end_time", "diverged", "interrupted", "sealed" (summary.json's status).
std::string_view status_name(RunStatus status);

struct GateSummary {
  std::string name;
  double max_pressure_Pa = 0.0;
};

struct RunSummary {
  RunStatus status = RunStatus::end_time;
  std::optional<double> fill_time_s;
  std::vector<std::pair<double, double>> fill_milestones;  // (threshold, time) for those reached,
                                                           // thresholds 0.5, 0.9, 0.95, 0.99
  long long steps = 0;
  std::size_t particles_max = 0;
  double wall_s = 0.0;
  double dt_s = 0.0;
  double sound_speed_m_s = 0.0;
  double max_density_variation = 0.0;
  std::vector<GateSummary> gates;
  std::string message;                   // reason for divergence etc., may be empty
  nlohmann::json extra;                  // anything else (an object, or null), merged in at top level
};

// Builds the summary document. Keys: status, fill_time_s (null when absent), time_to_fraction_s
// ({"0.5": t, ...} for the milestones reached), steps, particles_max, wall_s, dt_s, sound_speed_m_s,
// max_density_variation, gates ({name: {"max_pressure_Pa": v}}), message, then extra's members.
// Non-finite numbers become null (JSON has no NaN). Gate names should be unique; if one repeats, the
// larger max_pressure_Pa is kept.
// Throws std::invalid_argument if extra is neither null nor an object, or if it has a member whose
// key is one of the keys above (it would silently replace a core result).
nlohmann::json summary_to_json(const RunSummary& summary);

// Writes summary_to_json(summary), indented, atomically. Throws as summary_to_json, and
// std::runtime_error on I/O errors.
void write_summary_json(const std::filesystem::path& file, const RunSummary& summary);

}  // namespace lcmsph
