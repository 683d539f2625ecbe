#pragma once
// The preform each particle sits in, refreshed as the particles move: its region of the PreformMap
// and the numbers of that region laid out per particle (structure of arrays) for the pair loops.
// A wall particle takes the region of its mirror image in the cavity: it stands for the preform
// continued beyond the wall (a race-tracking strip drawn up to the outline carries its high
// permeability into the wall layers next to it).
// With a uniform isotropic preform nothing here changes from step to step and the per-particle
// arrays hold the one region's numbers.
#include <cstdint>
#include <vector>

#include "geometry/mold.hpp"
#include "geometry/preform_map.hpp"
#include "physics/preform_regions.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

struct ParticlePreformFields {
  std::vector<std::uint16_t> region;
  std::vector<double> porosity;        // eps
  std::vector<double> mobility;        // K / mu of an isotropic region (for the anisotropic: sqrt(det))
  std::vector<Tensor2> mobility_tensor;  // K / mu
  std::vector<Tensor2> resistance;     // eps mu K^-1
};

class ParticlePreform {
 public:
  ParticlePreform(const PreformProperties& bulk, const std::vector<ZoneSpec>& zones, double viscosity);

  const PreformMap& map() const { return map_; }
  const std::vector<PreformRegion>& regions() const { return regions_; }
  bool uniform() const { return map_.uniform(); }
  bool anisotropic() const { return anisotropic_; }
  double bulk_porosity() const { return regions_[0].porosity; }

  // Remembers the region of every wall particle's mirror image (walls never move).
  void set_walls(const Particles& particles, const Mold& mold);
  // Classifies every particle (walls by their mirror, looked up by position) and fills `fields`.
  void update(const Particles& particles, ParticlePreformFields& fields) const;
  // The region at a point of the cavity.
  std::uint16_t region_at(Vec2 p) const { return map_.region_at(p); }

 private:
  std::uint16_t wall_region(double x, double y) const;

  PreformMap map_;
  std::vector<PreformRegion> regions_;
  bool anisotropic_ = false;
  // (position key, region) of the walls not in region 0, sorted by key.
  std::vector<std::pair<std::pair<double, double>, std::uint16_t>> wall_regions_;
};

}  // namespace lcmsph
