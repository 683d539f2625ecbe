#include "boundary/vent_outflow.hpp"

namespace lcmsph {

namespace {
// Past the vent line and within its extent widened by half a spacing at each end: a particle is a
// parcel a spacing wide, and one centred just beyond the vent's end still leaves through the vent.
bool beyond_vent(Vec2 x, const Opening& vent, double half_spacing) {
  const Vec2 r = x - vent.from;
  const double along = dot(r, vent.tangent);
  return dot(r, vent.inward_normal) < 0.0 && along >= -half_spacing && along <= vent.width + half_spacing;
}
}  // namespace

std::size_t remove_vented_resin(Particles& P, const std::vector<Opening>& vents, double spacing,
                                OutflowTotals& totals) {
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
    for (const Opening& vent : vents) {
      if (!beyond_vent({P.x[i], P.y[i]}, vent, half)) continue;
      gone[i] = 1;
      ++count;
      totals.vented_volume += P.m[i] / P.rho[i];
      totals.vented_mass += P.m[i];
      break;
    }
  }
  if (count == 0) return 0;
  totals.vented_particles += count;
  P.remove_if([&](std::size_t i) { return gone[i] != 0; });
  return count;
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
