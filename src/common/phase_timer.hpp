#pragma once
// Wall time spent in each phase of a solver's step, accumulated over the run, for the summary's
// breakdown (where a step's time goes: what to optimise, and what a user's case is bound by).
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/state_stream.hpp"

namespace lcmsph {

class PhaseTimes {
 public:
  // Index of the phase called `name`, added on first use (a handful of phases: a linear scan).
  std::size_t phase(const std::string& name) {
    for (std::size_t k = 0; k < totals_.size(); ++k)
      if (totals_[k].first == name) return k;
    totals_.emplace_back(name, 0.0);
    return totals_.size() - 1;
  }
  void add(std::size_t phase, double seconds) { totals_[phase].second += seconds; }
  const std::vector<std::pair<std::string, double>>& totals() const { return totals_; }
  // The phases in the order they were first used, and their totals.
  void serialise(StateArchive& a) {
    a.section("phase_times");
    a.each(totals_, [](StateArchive& archive, std::pair<std::string, double>& phase) {
      archive.text(phase.first);
      archive.value(phase.second);
    }, 1000);
  }
  nlohmann::json to_json() const {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [name, seconds] : totals_) j[name] = seconds;
    return j;
  }

 private:
  std::vector<std::pair<std::string, double>> totals_;
};

// Adds the wall time from its construction to its destruction to one phase.
class ScopedPhase {
 public:
  ScopedPhase(PhaseTimes& times, const char* name) : times_(times), phase_(times.phase(name)) {}
  ~ScopedPhase() { times_.add(phase_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()); }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  PhaseTimes& times_;
  std::size_t phase_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace lcmsph
