#include "physics/smooth_preform.hpp"

#include <algorithm>
#include <cmath>

namespace lcmsph {

SmoothPreform::SmoothPreform(const PreformMap& map, const std::vector<PreformRegion>& regions, const Kernel& kernel,
                             double spacing, Vec2 lower, Vec2 upper) {
  step_ = 0.5 * spacing;
  const double reach = kernel.support();
  origin_ = lower - Vec2{2.0 * reach, 2.0 * reach};
  nx_ = static_cast<int>(std::ceil((upper.x - lower.x + 4.0 * reach) / step_)) + 1;
  ny_ = static_cast<int>(std::ceil((upper.y - lower.y + 4.0 * reach) / step_)) + 1;
  const std::size_t nodes = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<double> eps(nodes, 0.0), rxx(nodes, 0.0), rxy(nodes, 0.0), ryy(nodes, 0.0);
#pragma omp parallel for schedule(static)
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i);
      // The node's cell [x +- step/2] by its four quarters: an edge through the node splits it.
      for (const Vec2 quarter : {Vec2{-0.25, -0.25}, Vec2{0.25, -0.25}, Vec2{-0.25, 0.25}, Vec2{0.25, 0.25}}) {
        const PreformRegion& r = regions[map.region_at(origin_ + Vec2{(i + quarter.x) * step_, (j + quarter.y) * step_})];
        eps[k] += 0.25 * r.porosity;
        rxx[k] += 0.25 * r.resistance.xx / r.porosity;
        rxy[k] += 0.25 * r.resistance.xy / r.porosity;
        ryy[k] += 0.25 * r.resistance.yy / r.porosity;
      }
    }
  porosity_ = smooth(eps, kernel);
  resistivity_xx_ = smooth(rxx, kernel);
  resistivity_xy_ = smooth(rxy, kernel);
  resistivity_yy_ = smooth(ryy, kernel);
}

std::vector<double> SmoothPreform::smooth(const std::vector<double>& sharp, const Kernel& kernel) const {
  const auto index = [this](int i, int j) { return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i); };
  const int r = static_cast<int>(std::ceil(kernel.support() / step_));
  std::vector<double> weight;
  for (int b = -r; b <= r; ++b)
    for (int a = -r; a <= r; ++a) weight.push_back(kernel.weight(step_ * std::hypot(a, b)));
  std::vector<double> value(sharp.size(), 0.0);
#pragma omp parallel for schedule(static)
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      double sum = 0.0, sum_w = 0.0;
      for (int b = -r; b <= r; ++b) {
        const int jj = std::clamp(j + b, 0, ny_ - 1);
        for (int a = -r; a <= r; ++a) {
          const double w = weight[static_cast<std::size_t>((b + r) * (2 * r + 1) + (a + r))];
          sum += w * sharp[index(std::clamp(i + a, 0, nx_ - 1), jj)];
          sum_w += w;
        }
      }
      value[index(i, j)] = sum / sum_w;
    }
  }
  return value;
}

double SmoothPreform::interpolate(const std::vector<double>& value, Vec2 p) const {
  const double fx = std::clamp((p.x - origin_.x) / step_, 0.0, nx_ - 1.000001);
  const double fy = std::clamp((p.y - origin_.y) / step_, 0.0, ny_ - 1.000001);
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const double u = fx - i, v = fy - j;
  const auto at = [this, &value](int a, int b) { return value[static_cast<std::size_t>(b) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(a)]; };
  return (1 - u) * (1 - v) * at(i, j) + u * (1 - v) * at(i + 1, j) + (1 - u) * v * at(i, j + 1) + u * v * at(i + 1, j + 1);
}

}  // namespace lcmsph
