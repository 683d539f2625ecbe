#include "boundary/wall_boundary.hpp"

#include "boundary/pressure_extrapolation.hpp"
#include "physics/equation_of_state.hpp"

namespace lcmsph {

void update_wall_particles(Particles& P, const NeighbourLists& lists, const PairKernels& K,
                           const ModelParameters& model, double volume, const std::vector<Vec2>& normals,
                           FlowFields& F) {
  const std::size_t n = P.size();
// Chunks of 64 dealt in turn: the walls are stored first, and one block per thread would give them all
// to one. A dynamic schedule cost 28 µs a step on the block on two threads, more than one thread's
// 15 (each chunk is claimed with an atomic, and most hold no wall); chunks of 64 ran the block 2 % faster.
#pragma omp for schedule(static, 64)
  for (std::size_t w = 0; w < n; ++w) {
    if (P.kind[w] != ParticleKind::wall) continue;
    const double s = F.porous() ? F.porosity_scale[w] : 1.0;
    if (lists.count(w) == 0) {  // far from any resin: inert
      P.p[w] = 0.0;
      P.rho[w] = s * model.rest_density;
      P.m[w] = P.rho[w] * volume;
      F.visc_vx[w] = F.visc_vy[w] = 0.0;
      set_pair_factors(P, F, w);
      continue;
    }
    const ExtrapolatedState e = extrapolate_from_fluid(P, lists, K, w, model.gravity, model.darcy_coefficient(),
                                                        true, &normals[w], F.porous() ? &F : nullptr);
    P.p[w] = e.pressure;
    P.rho[w] = density_from_pressure(e.pressure, model.rest_density, model.sound_speed);
    if (F.porous()) P.rho[w] *= s;
    P.m[w] = P.rho[w] * volume;
    F.visc_vx[w] = -e.vx;  // 2 * 0 - v~
    F.visc_vy[w] = -e.vy;
    set_pair_factors(P, F, w);
  }
}

}  // namespace lcmsph
