#include "boundary/gate_schedule.hpp"

#include <cmath>
#include <limits>

namespace lcmsph {

double gate_drive_value(const GateSpec& gate, double t) {
  const double constant = gate.drive == GateDrive::velocity ? gate.velocity : gate.pressure;
  const std::vector<Vec2>& r = gate.ramp;
  if (r.empty()) return constant;
  if (t <= r.front().x) return r.front().y;
  for (std::size_t i = 1; i < r.size(); ++i)
    if (t <= r[i].x) return r[i - 1].y + (r[i].y - r[i - 1].y) * (t - r[i - 1].x) / (r[i].x - r[i - 1].x);
  return r.back().y;
}

GateState gate_state(const GateSpec& gate, double t, const std::function<double(const std::string&)>& first_wet) {
  constexpr double never = std::numeric_limits<double>::infinity();
  auto event_time = [&](const std::optional<double>& at, const std::string& when, double fallback) {
    if (at) return *at;
    if (!when.empty()) {
      const double wet = first_wet(when);
      return std::isnan(wet) ? never : wet;
    }
    return fallback;
  };
  const double opens = event_time(gate.open_at, gate.open_when, -never);
  const double closes = event_time(gate.close_at, gate.close_when, never);
  GateState s;
  s.open = t >= opens && t < closes;
  s.value = s.open ? gate_drive_value(gate, t) : 0.0;
  return s;
}

std::vector<GateState> initial_gate_states(const std::vector<GateSpec>& gates) {
  std::vector<GateState> states;
  for (const GateSpec& g : gates)
    states.push_back(gate_state(g, 0.0, [](const std::string&) { return std::numeric_limits<double>::quiet_NaN(); }));
  return states;
}

bool gates_are_constant(const std::vector<GateSpec>& gates) {
  for (const GateSpec& g : gates)
    if (!g.ramp.empty() || g.open_at || g.close_at || !g.open_when.empty() || !g.close_when.empty()) return false;
  return true;
}

}  // namespace lcmsph
