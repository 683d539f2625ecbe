// The weakly compressible solver's vents that close: a closed vent becomes wall particles.
#include <cmath>
#include <numeric>

#include "geometry/seeding.hpp"
#include "geometry/wall_normals.hpp"
#include "solvers/wcsph_solver.hpp"

namespace lcmsph {

void WcsphSolver::vent_closed(std::size_t vent, const Mold& open) {
  Particles& P = particles_;
  // Its buffer has left the mold already (counted as vented when it crossed the line).
  P.remove_if([&](std::size_t i) { return P.kind[i] == ParticleKind::outlet && static_cast<std::size_t>(P.tag[i]) == vent; });
  const ModelParameters& model = derived_.model;
  const double dx = model.spacing;
  const std::vector<Vec2> walls = seed_closed_vent_walls(open, mold_, vent, make_lattice(mold_, dx), derived_.wall_layers);
  // The walls come first in storage (wall_normals_ is indexed by particle): the new ones join them.
  const std::size_t old_walls = wall_normals_.size(), before = P.size();
  for (const Vec2& w : walls)
    P.push_back(w.x, w.y, 0.0, 0.0, model.rest_density, model.rest_density * particle_volume_, ParticleKind::wall, kWallTag);
  std::vector<std::uint32_t> order(P.size());
  std::iota(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(old_walls), 0u);
  std::iota(order.begin() + static_cast<std::ptrdiff_t>(old_walls),
            order.begin() + static_cast<std::ptrdiff_t>(old_walls + walls.size()), static_cast<std::uint32_t>(before));
  std::iota(order.begin() + static_cast<std::ptrdiff_t>(old_walls + walls.size()), order.end(),
            static_cast<std::uint32_t>(old_walls));
  P.permute(order);
  rebuild_wall_geometry();
  if (porous_) {  // rho* = s rho0 and m = rho* V, as the walls seeded at the start
    refresh_preform();
    for (std::size_t i = old_walls; i < old_walls + walls.size(); ++i) {
      P.rho[i] *= fields_.porosity_scale[i];
      P.m[i] *= fields_.porosity_scale[i];
    }
  }
  lists_stale_ = true;
}

void WcsphSolver::vents_restored() { rebuild_wall_geometry(); }

void WcsphSolver::rebuild_wall_geometry() {
  const Particles& P = particles_;
  std::vector<Vec2> walls;
  for (std::size_t i = 0; i < P.size() && P.kind[i] == ParticleKind::wall; ++i) walls.push_back({P.x[i], P.y[i]});
  wall_normals_ = wall_normals(mold_, walls);
  preform_.set_walls(particles_, mold_);
  if (needs_air_lattice() || trapped_air_wanted_) {
    const double dx = derived_.model.spacing;
    air_ = make_air_lattice(mold_, make_lattice(mold_, dx), static_cast<int>(std::ceil(kernel_.support() / dx)) + 1);
  }
}

}  // namespace lcmsph
