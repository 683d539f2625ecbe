#include "checkpoint/particles_state.hpp"

namespace lcmsph {

void save_particles(StateWriter& out, const Particles& P) {
  out.section("particles");
  for (const auto* v : {&P.x, &P.y, &P.vx, &P.vy, &P.rho, &P.p, &P.m}) out.values(*v);
  out.values(P.kind);
  out.values(P.tag);
}

void load_particles(StateReader& in, Particles& P) {
  in.section("particles");
  for (auto* v : {&P.x, &P.y, &P.vx, &P.vy, &P.rho, &P.p, &P.m}) in.values(*v);
  in.values(P.kind);
  in.values(P.tag);
  const std::size_t n = P.x.size();
  for (const auto* v : {&P.y, &P.vx, &P.vy, &P.rho, &P.p, &P.m})
    if (v->size() != n) throw CheckpointError("checkpoint layout: particle arrays of different lengths");
  if (P.kind.size() != n || P.tag.size() != n)
    throw CheckpointError("checkpoint layout: particle arrays of different lengths");
}

void save_phase_times(StateWriter& out, const PhaseTimes& times) {
  out.section("phase_times");
  out.value<std::uint64_t>(times.totals().size());
  for (const auto& [name, seconds] : times.totals()) {
    out.text(name);
    out.value(seconds);
  }
}

void load_phase_times(StateReader& in, PhaseTimes& times) {
  in.section("phase_times");
  const auto count = in.value<std::uint64_t>();
  if (count > 1000) throw CheckpointError("checkpoint layout: implausible number of phases");
  times = PhaseTimes();
  for (std::uint64_t k = 0; k < count; ++k) {
    const std::string name = in.text();
    times.add(times.phase(name), in.value<double>());
  }
}

}  // namespace lcmsph
