#pragma once
// Where in the mold which preform lies: the bulk [preform] with the [[zone]]s over it. A zone is a
// polygon less its holes; where zones overlap the later one wins. Regions are numbered 0 (the bulk)
// and k (zone k - 1), so that per-region tables in the physics are indexed by region directly.
#include <cstdint>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "geometry/mold.hpp"
#include "common/vec2.hpp"

namespace lcmsph {

class PreformMap {
 public:
  PreformMap(const PreformProperties& bulk, const std::vector<ZoneSpec>& zones);

  std::size_t region_count() const { return properties_.size(); }
  bool uniform() const { return zones_.empty(); }
  const PreformProperties& properties(std::size_t region) const { return properties_[region]; }
  const std::string& name(std::size_t region) const { return names_[region]; }  // "preform" for 0

  // The region at p: the last zone containing it, else 0.
  std::uint16_t region_at(Vec2 p) const;

 private:
  struct Zone {
    Polygon outline;
    std::vector<Polygon> holes;
    Vec2 lower, upper;  // bounding box of the outline
  };
  std::vector<Zone> zones_;
  std::vector<PreformProperties> properties_;
  std::vector<std::string> names_;
};

// Zone checks, like check_geometry's: each zone's outline and holes are simple polygons with area, every
// hole lies inside its zone, and the zone covers some of the cavity. Keys "zone.NAME".
std::vector<GeometryProblem> check_zones(const std::vector<ZoneSpec>& zones, const Mold& mold);

}  // namespace lcmsph
