#include "physics/preform_regions.hpp"

#include <cmath>

namespace lcmsph {

std::vector<PreformRegion> make_preform_regions(const PreformMap& map, double viscosity) {
  std::vector<PreformRegion> regions;
  for (std::size_t r = 0; r < map.region_count(); ++r) {
    const PreformProperties& p = map.properties(r);
    PreformRegion region;
    region.porosity = p.porosity;
    region.isotropic = p.isotropic();
    const Tensor2 K = region.isotropic ? Tensor2{p.permeability, 0.0, p.permeability}
                                       : principal_tensor(p.permeability, p.permeability_2, p.angle_deg);
    region.mobility = (1.0 / viscosity) * K;
    region.resistance = region.isotropic ? Tensor2{p.porosity * viscosity / p.permeability, 0.0,
                                                   p.porosity * viscosity / p.permeability}
                                         : (p.porosity * viscosity) * inverse(K);
    const double root_k = region.isotropic ? std::sqrt(p.permeability) : std::sqrt(std::sqrt(p.permeability * p.permeability_2));
    region.forchheimer_coefficient = p.porosity * p.porosity * p.porosity * p.forchheimer / root_k;
    regions.push_back(region);
  }
  return regions;
}

}  // namespace lcmsph
