#pragma once
// A zoned preform as the weakly compressible solver's resin reads it: the zones' sharp porosity and
// Darcy resistivity mu K^-1 smoothed by the kernel, f~(x) = int f(y) W(x - y) dy / int W, continuous
// functions of position, tabulated on a grid of half a particle spacing over the mold and
// interpolated bilinearly.
// - Porosity: the solver carries rho* = (eps~ / eps_bulk) rho by the continuity equation (docs/model.md,
//   "Porosity that varies in space"), and the continuity equation spreads a porosity step over the
//   kernel's reach as the resin crosses it. The sharp eps would read the resin within a support of
//   the step as compressed by up to eps1/eps2 - 1 (25 % from 0.5 to 0.4), and a kernel sum over the
//   particles' own sharp values still jumps when a particle crosses (by its self-weight's share: 8 %
//   at the front); both become pressure spikes of many times the filling pressure.
// - Resistance: a particle's drag eps mu K^-1 v switching at the zone's edge made the strip's whole
//   resistance jump by a column's (g2 - g1) dx each time a column crossed (every dx / U), and the
//   resin between the gate and the step breathed at that rate: the gradients swung by +-5 %. The drag
//   is eps~ (mu K^-1)~ v instead: with the Darcy flux eps~ v continuous across the step, the pressure
//   falls by int (mu K^-1)~ eps1 U dx = int mu K^-1 eps1 U dx over the step, the sharp preform's drop.
#include <vector>

#include "geometry/preform_map.hpp"
#include "common/vec2.hpp"
#include "physics/preform_regions.hpp"
#include "sph/kernel.hpp"

namespace lcmsph {

class SmoothPreform {
 public:
  SmoothPreform() = default;
  // Over the box [lower, upper] (widened by a support), the grid at half of `spacing`.
  SmoothPreform(const PreformMap& map, const std::vector<PreformRegion>& regions, const Kernel& kernel, double spacing,
                Vec2 lower, Vec2 upper);
  double porosity(Vec2 p) const { return interpolate(porosity_, p); }
  // eps~ (mu K^-1)~: the interstitial Darcy drag is -(resistance v) / rho.
  Tensor2 resistance(Vec2 p) const {
    return porosity(p) * Tensor2{interpolate(resistivity_xx_, p), interpolate(resistivity_xy_, p), interpolate(resistivity_yy_, p)};
  }

 private:
  double interpolate(const std::vector<double>& value, Vec2 p) const;
  // The kernel average of `sharp` (values at the grid's nodes) over the nodes within a support.
  std::vector<double> smooth(const std::vector<double>& sharp, const Kernel& kernel) const;

  Vec2 origin_;
  double step_ = 1.0;
  int nx_ = 0, ny_ = 0;
  // Row-major, ny_ rows of nx_: eps~ and the components of (mu K^-1)~.
  std::vector<double> porosity_, resistivity_xx_, resistivity_xy_, resistivity_yy_;
};

}  // namespace lcmsph
