#include "physics/particle_preform.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/wall_normals.hpp"

namespace lcmsph {

ParticlePreform::ParticlePreform(const PreformProperties& bulk, const std::vector<ZoneSpec>& zones, double viscosity)
    : map_(bulk, zones), regions_(make_preform_regions(map_, viscosity)) {
  for (const PreformRegion& r : regions_) anisotropic_ = anisotropic_ || !r.isotropic;
}

void ParticlePreform::set_walls(const Particles& P, const Mold& mold) {
  wall_regions_.clear();
  if (map_.uniform()) return;
  std::vector<Vec2> walls;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == ParticleKind::wall) walls.push_back({P.x[i], P.y[i]});
  const std::vector<Vec2> normals = wall_normals(mold, walls);
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Vec2 mirror = walls[w] - (2.0 * mold.distance_to_boundary(walls[w])) * normals[w];
    const std::uint16_t region = map_.region_at(mirror);
    if (region != 0) wall_regions_.push_back({{walls[w].x, walls[w].y}, region});
  }
  std::sort(wall_regions_.begin(), wall_regions_.end());
}

std::uint16_t ParticlePreform::wall_region(double x, double y) const {
  const auto found = std::lower_bound(wall_regions_.begin(), wall_regions_.end(), std::make_pair(std::make_pair(x, y), std::uint16_t{0}));
  return found != wall_regions_.end() && found->first.first == x && found->first.second == y ? found->second : 0;
}

void ParticlePreform::update(const Particles& P, ParticlePreformFields& f) const {
  const std::size_t n = P.size();
  f.region.resize(n);
  f.porosity.resize(n);
  f.mobility.resize(n);
  f.mobility_tensor.resize(n);
  f.resistance.resize(n);
  const bool uniform = map_.uniform();
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint16_t r = 0;
    if (!uniform) r = P.kind[i] == ParticleKind::wall ? wall_region(P.x[i], P.y[i]) : map_.region_at({P.x[i], P.y[i]});
    const PreformRegion& region = regions_[r];
    f.region[i] = r;
    f.porosity[i] = region.porosity;
    f.mobility[i] = region.isotropic ? region.mobility.xx : std::sqrt(determinant(region.mobility));
    f.mobility_tensor[i] = region.mobility;
    f.resistance[i] = region.resistance;
  }
}

}  // namespace lcmsph
