#pragma once
// The porosity of a zoned preform as the weakly compressible solver reads it: the zones' sharp
// porosity smoothed by the kernel, eps~(x) = int eps(y) W(x - y) dy / int W, a continuous function of
// position, tabulated on a grid of half a particle spacing over the mold and interpolated bilinearly.
// The solver carries rho* = (eps~ / eps_bulk) rho by the continuity equation (model.md, "Porosity that
// varies in space"), and the continuity equation spreads a porosity step over the kernel's reach as
// the resin crosses it. The sharp eps would read the resin within a support of the step as compressed
// by up to eps1/eps2 - 1 (25 % from 0.5 to 0.4), and a kernel sum over the particles' own sharp values
// still jumps when a particle crosses (by its self-weight's share: 8 % at the front); both become
// pressure spikes of many times the filling pressure.
#include <vector>

#include "geometry/preform_map.hpp"
#include "geometry/vec2.hpp"
#include "sph/kernel.hpp"

namespace lcmsph {

class SmoothPorosity {
 public:
  SmoothPorosity() = default;
  // Over the box [lower, upper] (widened by a support), the grid at half of `spacing`.
  SmoothPorosity(const PreformMap& map, const Kernel& kernel, double spacing, Vec2 lower, Vec2 upper);
  double at(Vec2 p) const;

 private:
  Vec2 origin_;
  double step_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<double> value_;  // row-major, ny_ rows of nx_
};

}  // namespace lcmsph
