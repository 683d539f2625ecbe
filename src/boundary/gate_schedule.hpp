#pragma once
// What each gate does at a time: open or closed (open_at / open_when a sensor is first wetted,
// close_at / close_when) and its drive's value (the constant velocity or pressure, or its ramp
// interpolated linearly in time and held beyond the ends). The run loop evaluates it before every
// step and hands it to the solver (FillSolver::set_gates); both solvers make a closed gate a wall.
#include <functional>
#include <string>
#include <vector>

#include "case/case.hpp"

namespace lcmsph {

struct GateState {
  bool open = true;
  double value = 0.0;  // m/s (velocity gate) or Pa (pressure gate); 0 when closed
};

// `first_wet(name)`: when the named sensor was first wetted, NaN while it is dry.
GateState gate_state(const GateSpec& gate, double time, const std::function<double(const std::string&)>& first_wet);

// The drive's value at `time` (the ramp's, or the constant's), whether or not the gate is open.
double gate_drive_value(const GateSpec& gate, double time);

// The states at time 0 before any sensor is wet (the solvers start from these).
std::vector<GateState> initial_gate_states(const std::vector<GateSpec>& gates);

// True when every gate is open at all times with a constant drive (nothing to evaluate).
bool gates_are_constant(const std::vector<GateSpec>& gates);

}  // namespace lcmsph
