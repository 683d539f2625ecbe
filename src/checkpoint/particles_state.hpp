#pragma once
// Particles to and from a checkpoint (every array, in storage order: the order is part of the state,
// since sums over neighbours run in it).
#include "common/state_stream.hpp"
#include "common/phase_timer.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

void save_particles(StateWriter& out, const Particles& particles);
// Throws CheckpointError if the arrays are not all of one length.
void load_particles(StateReader& in, Particles& particles);

void save_phase_times(StateWriter& out, const PhaseTimes& times);
void load_phase_times(StateReader& in, PhaseTimes& times);

}  // namespace lcmsph
