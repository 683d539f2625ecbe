#include "boundary/vent_outflow.hpp"

#include <cmath>

#include "boundary/pressure_extrapolation.hpp"
#include "physics/equation_of_state.hpp"

namespace lcmsph {

namespace {
// Past the vent line and within its extent widened by half a spacing at each end: a particle is a
// parcel a spacing wide, and one centred just beyond the vent's end still leaves through the vent.
bool beyond_vent(Vec2 x, const Opening& vent, double half_spacing) {
  if (vent.closed) return false;
  const Vec2 r = x - vent.from;
  const double along = dot(r, vent.tangent);
  return dot(r, vent.inward_normal) < 0.0 && along >= -half_spacing && along <= vent.width + half_spacing;
}
}  // namespace

std::size_t remove_vented_resin(Particles& P, const std::vector<Opening>& vents, double spacing,
                                OutflowTotals& totals, std::vector<VentRecord>& records) {
  const double half = 0.5 * spacing;
  if (vents.empty()) return 0;
  // Called every step and almost always finds nothing: look before allocating.
  std::size_t first = P.size();
  for (std::size_t i = 0; i < P.size() && first == P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    for (const Opening& vent : vents)
      if (beyond_vent({P.x[i], P.y[i]}, vent, half)) first = i;
  }
  if (first == P.size()) return 0;
  std::vector<std::uint8_t> gone(P.size(), 0);
  std::size_t count = 0;
  for (std::size_t i = first; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    for (std::size_t v = 0; v < vents.size(); ++v) {
      if (!beyond_vent({P.x[i], P.y[i]}, vents[v], half)) continue;
      gone[i] = 1;
      ++count;
      totals.vented_volume += P.m[i] / P.rho[i];
      records[v].vented_volume += P.m[i] / P.rho[i];
      totals.vented_mass += P.m[i];
      break;
    }
  }
  if (count == 0) return 0;
  totals.vented_particles += count;
  P.remove_if([&](std::size_t i) { return gone[i] != 0; });
  return count;
}

std::size_t convert_vented_resin(Particles& P, const std::vector<Opening>& vents, double spacing,
                                 OutflowTotals& totals, std::vector<VentRecord>& records) {
  const double half = 0.5 * spacing;
  std::size_t count = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    for (std::size_t v = 0; v < vents.size(); ++v) {
      if (!beyond_vent({P.x[i], P.y[i]}, vents[v], half)) continue;
      P.kind[i] = ParticleKind::outlet;
      P.tag[i] = static_cast<std::int32_t>(v);
      ++count;
      totals.vented_volume += P.m[i] / P.rho[i];
      totals.vented_mass += P.m[i];
      records[v].vented_volume += P.m[i] / P.rho[i];
      break;
    }
  }
  totals.vented_particles += count;
  return count;
}

void record_vent_arrivals(std::vector<VentRecord>& records, double time) {
  for (VentRecord& r : records)
    if (r.vented_volume > 0.0 && std::isnan(r.arrival)) r.arrival = time;
}

std::size_t remove_spent_outlets(Particles& P, const std::vector<Opening>& vents, double depth) {
  auto spent = [&](std::size_t i) {
    if (P.kind[i] != ParticleKind::outlet) return false;
    const Opening& vent = vents[static_cast<std::size_t>(P.tag[i])];
    return dot(Vec2{P.x[i], P.y[i]} - vent.from, vent.inward_normal) < -depth;
  };
  std::size_t count = 0;
  for (std::size_t i = 0; i < P.size(); ++i) count += spent(i) ? 1 : 0;
  if (count > 0) P.remove_if(spent);
  return count;
}

VentStraddle vent_straddle(const Particles& P, const std::vector<Opening>& vents, double spacing) {
  VentStraddle s;
  const double half = 0.5 * spacing;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool resin = P.kind[i] == ParticleKind::resin;
    if (!resin && P.kind[i] != ParticleKind::outlet) continue;
    const Vec2 x{P.x[i], P.y[i]};
    for (std::size_t v = 0; v < vents.size(); ++v) {
      const Opening& vent = vents[v];
      if (vent.closed || (!resin && static_cast<std::size_t>(P.tag[i]) != v)) continue;
      const Vec2 r = x - vent.from;
      const double beyond = -dot(r, vent.inward_normal), along = dot(r, vent.tangent);
      if (std::abs(beyond) >= half || along < -half || along > vent.width + half) continue;
      const double out = 0.5 + beyond / spacing;
      const double volume = P.m[i] / P.rho[i];
      if (resin && beyond < 0.0) s.resin_outside += out * volume;
      if (!resin && beyond >= 0.0) s.outlet_inside += (1.0 - out) * volume;
      break;
    }
  }
  return s;
}

void update_vent_buffer(Particles& P, const NeighbourLists& lists, const PairKernels& K, const ModelParameters& model,
                        const std::vector<Opening>& vents, FlowFields& F) {
  const std::size_t n = P.size();
  const double D = model.darcy_coefficient();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::outlet) continue;
    const ExtrapolatedState s = extrapolate_from_fluid(P, lists, K, i, model.gravity, D, false, nullptr,
                                                        F.porous() ? &F : nullptr);
    if (s.weight > 0.0) {
      P.vx[i] = s.vx;
      P.vy[i] = s.vy;
    }
    const Opening& vent = vents[static_cast<std::size_t>(P.tag[i])];
    const double beyond = -dot(Vec2{P.x[i], P.y[i]} - vent.from, vent.inward_normal);  // > 0
    const double scale = F.porous() ? F.porosity_scale[i] : 1.0;
    // grad p = rho g - R v (Darcy's law, eq. 10 without inertia), from p = 0 at the line inwards.
    const double rho = P.rho[i] / scale;
    double gx = rho * model.gravity.x - D * P.vx[i], gy = rho * model.gravity.y - D * P.vy[i];
    if (F.porous()) {
      const Tensor2& R = F.resistance[i];
      gx = rho * model.gravity.x - (R.xx * P.vx[i] + R.xy * P.vy[i]);
      gy = rho * model.gravity.y - (R.xy * P.vx[i] + R.yy * P.vy[i]);
    }
    P.p[i] = -beyond * (gx * vent.inward_normal.x + gy * vent.inward_normal.y) - model.pressure_datum;
    P.rho[i] = scale * density_from_pressure(P.p[i], model.rest_density, model.sound_speed);
    F.visc_vx[i] = P.vx[i];
    F.visc_vy[i] = P.vy[i];
    set_pair_factors(P, F, i);
  }
}

std::size_t remove_leaked_resin(Particles& P, const Mold& mold, double tolerance, OutflowTotals& totals) {
  std::vector<std::uint8_t> gone(P.size(), 0);
  std::size_t count = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const Vec2 x{P.x[i], P.y[i]};
    if (mold.inside_cavity(x) || mold.distance_to_boundary(x) <= tolerance) continue;
    if (mold.vent_region(x, tolerance) >= 0 || mold.gate_region(x, tolerance) >= 0) continue;
    bool next_to_vent = false;  // just beyond a vent's end (see beyond_vent): vented, not leaked
    for (const Opening& vent : mold.vents()) next_to_vent = next_to_vent || beyond_vent(x, vent, tolerance);
    if (next_to_vent) continue;
    gone[i] = 1;
    totals.last_leak = x;
    totals.leaked_mass += P.m[i];
    ++count;
  }
  if (count == 0) return 0;
  totals.leaked_particles += count;
  P.remove_if([&](std::size_t i) { return gone[i] != 0; });
  return count;
}

}  // namespace lcmsph
