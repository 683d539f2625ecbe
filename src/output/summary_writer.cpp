#include "output/summary_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "common/atomic_file.hpp"

namespace lcmsph {

std::string_view status_name(RunStatus status) {
  switch (status) {
    case RunStatus::filled: return "filled";
    case RunStatus::end_time: return "end_time";
    case RunStatus::diverged: return "diverged";
    case RunStatus::interrupted: return "interrupted";
    case RunStatus::sealed: return "sealed";
  }
  return "unknown";
}

namespace {

// "0.5", "0.9", "0.95", "0.99": the shortest decimal, so the keys read like the thresholds.
nlohmann::json milestones_to_json(const std::vector<std::pair<double, double>>& milestones) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [threshold, time] : milestones) out[fmt::format("{}", threshold)] = time;
  return out;
}

nlohmann::json gates_to_json(const std::vector<GateSummary>& gates) {
  nlohmann::json out = nlohmann::json::object();
  for (const GateSummary& gate : gates) {
    double max_pressure = gate.max_pressure_Pa;
    if (out.contains(gate.name)) {
      max_pressure = std::max(max_pressure, out[gate.name]["max_pressure_Pa"].get<double>());
    }
    out[gate.name] = {{"max_pressure_Pa", max_pressure}};
  }
  return out;
}

void merge_extra(nlohmann::json& document, const nlohmann::json& extra) {
  if (extra.is_null()) return;
  if (!extra.is_object()) {
    throw std::invalid_argument("write_summary_json: RunSummary::extra must be a JSON object");
  }
  for (const auto& [key, value] : extra.items()) {
    if (document.contains(key)) {
      throw std::invalid_argument(
          fmt::format("write_summary_json: extra key '{}' collides with a summary key", key));
    }
    document[key] = value;
  }
}

}  // namespace

nlohmann::json summary_to_json(const RunSummary& summary) {
  nlohmann::json document = nlohmann::json::object();
  document["status"] = status_name(summary.status);
  document["fill_time_s"] =
      summary.fill_time_s ? nlohmann::json(*summary.fill_time_s) : nlohmann::json(nullptr);
  document["time_to_fraction_s"] = milestones_to_json(summary.fill_milestones);
  document["steps"] = summary.steps;
  document["particles_max"] = summary.particles_max;
  document["wall_s"] = summary.wall_s;
  document["dt_s"] = summary.dt_s;
  document["sound_speed_m_s"] = summary.sound_speed_m_s;
  document["max_density_variation"] = summary.max_density_variation;
  document["gates"] = gates_to_json(summary.gates);
  document["message"] = summary.message;
  merge_extra(document, summary.extra);
  return document;
}

void write_summary_json(const std::filesystem::path& file, const RunSummary& summary) {
  // replace: a stray invalid UTF-8 byte in a message must not cost the whole summary.
  const std::string text =
      summary_to_json(summary).dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  write_file_atomically(file, text + "\n");
}

}  // namespace lcmsph
