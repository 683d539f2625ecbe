#include "solvers/solver_core.hpp"

#include <algorithm>

#include "common/state_stream.hpp"
#include "physics/capillary_csf.hpp"

namespace lcmsph {

SolverCore::SolverCore(const Case& c)
    : mold_(c.mold, c.gates, c.vents),
      derived_(derive_parameters(c, mold_)),
      kernel_(c.sph.kernel, derived_.model.smoothing_length, 2),
      preform_(c.preform, c.zones, c.resin.viscosity),
      vent_records_(c.vents.size()) {
  const double bulk = derived_.model.capillary_pressure;
  for (std::size_t r = 0; r < preform_.regions().size(); ++r)
    region_front_pressure_.push_back(preform_capillary_pressure(c, preform_.map().properties(r)));
  if (std::all_of(region_front_pressure_.begin(), region_front_pressure_.end(), [&](double p) { return p == bulk; }))
    region_front_pressure_.clear();
  for (const ZoneSpec& z : c.zones) porosity_varies_ = porosity_varies_ || z.preform.porosity != c.preform.porosity;
}

double SolverCore::filled_fraction() const {
  const Particles& P = particles_;
  double volume = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == ParticleKind::resin) volume += P.m[i] / P.rho[i];
  if (vent_buffer_) {
    const VentStraddle s = vent_straddle(P, mold_.vents(), derived_.model.spacing);
    volume += s.outlet_inside - s.resin_outside;
  }
  return volume / derived_.cavity_area;
}

FlowDiagnostics SolverCore::resin_and_totals() const {
  FlowDiagnostics d = resin_diagnostics(particles_, derived_.model.spacing, derived_.model.rest_density,
                                        derived_.cavity_area);
  d.time = time_;
  d.injected_volume = totals_.injected_volume;
  d.initial_resin_mass = totals_.initial_mass;
  d.injected_mass = totals_.injected_mass;
  d.vented_mass = totals_.outflow.vented_mass;
  d.leaked_mass = totals_.outflow.leaked_mass;
  d.vented_volume = totals_.outflow.vented_volume;
  if (vent_buffer_) {
    const VentStraddle s = vent_straddle(particles_, mold_.vents(), derived_.model.spacing);
    d.resin_volume += s.outlet_inside - s.resin_outside;
    d.filled_fraction = d.resin_volume / derived_.cavity_area;
    d.vented_volume += s.resin_outside - s.outlet_inside;
  }
  d.leaked_particles = totals_.outflow.leaked_particles;
  d.last_leak = totals_.outflow.last_leak;
  return d;
}

void SolverCore::close_vent(std::size_t vent) {
  if (!vent_records_.at(vent).open()) return;
  const Mold open = mold_;
  mold_.close_vent(vent);
  vent_records_[vent].closed_at = time_;
  vent_closed(vent, open);
}

void SolverCore::serialise_vents(StateArchive& a) {
  a.values(vent_records_, vent_records_.size(), "vent records of another vent count");
  if (!a.loading()) return;
  for (std::size_t v = 0; v < vent_records_.size(); ++v)
    if (!vent_records_[v].open()) mold_.close_vent(v);
  vents_restored();
}

}  // namespace lcmsph
