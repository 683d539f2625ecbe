#pragma once
// What the physics reads of the preform at a particle, per region of the PreformMap (0: the bulk,
// k: zone k - 1). A particle carries its region's index; the terms look the numbers up here.
#include <vector>

#include "geometry/preform_map.hpp"
#include "physics/permeability_tensor.hpp"

namespace lcmsph {

struct PreformRegion {
  double porosity = 0.0;       // eps
  Tensor2 mobility;            // K / mu, m^2/(Pa s)
  Tensor2 resistance;          // eps mu K^-1: the interstitial Darcy drag is -(resistance v) / rho
  bool isotropic = true;       // K1 == K2: mobility and resistance are multiples of the identity
  // eps^3 F_iner / sqrt(K) of the Forchheimer term (docs/model.md), with sqrt(K) = (K1 K2)^(1/4) when
  // anisotropic (the term is an isotropic correction; no directional form is in the model).
  double forchheimer_coefficient = 0.0;
};

std::vector<PreformRegion> make_preform_regions(const PreformMap& map, double viscosity);

}  // namespace lcmsph
