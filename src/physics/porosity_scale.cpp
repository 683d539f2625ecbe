#include "physics/porosity_scale.hpp"

#include <algorithm>
#include <cmath>

namespace lcmsph {

SmoothPorosity::SmoothPorosity(const PreformMap& map, const Kernel& kernel, double spacing, Vec2 lower, Vec2 upper) {
  step_ = 0.5 * spacing;
  const double reach = kernel.support();
  origin_ = lower - Vec2{2.0 * reach, 2.0 * reach};
  nx_ = static_cast<int>(std::ceil((upper.x - lower.x + 4.0 * reach) / step_)) + 1;
  ny_ = static_cast<int>(std::ceil((upper.y - lower.y + 4.0 * reach) / step_)) + 1;
  const auto index = [this](int i, int j) { return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i); };
  // The sharp porosity at the grid's nodes, then its kernel average over the nodes within a support.
  std::vector<double> sharp(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
#pragma omp parallel for schedule(static)
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i)
      sharp[index(i, j)] = map.properties(map.region_at(origin_ + Vec2{i * step_, j * step_})).porosity;
  const int r = static_cast<int>(std::ceil(reach / step_));
  std::vector<double> weight;
  for (int b = -r; b <= r; ++b)
    for (int a = -r; a <= r; ++a) weight.push_back(kernel.weight(step_ * std::hypot(a, b)));
  value_.assign(sharp.size(), 0.0);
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
      value_[index(i, j)] = sum / sum_w;
    }
  }
}

double SmoothPorosity::at(Vec2 p) const {
  const double fx = std::clamp((p.x - origin_.x) / step_, 0.0, nx_ - 1.000001);
  const double fy = std::clamp((p.y - origin_.y) / step_, 0.0, ny_ - 1.000001);
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const double u = fx - i, v = fy - j;
  const auto value = [this](int a, int b) { return value_[static_cast<std::size_t>(b) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(a)]; };
  return (1 - u) * (1 - v) * value(i, j) + u * (1 - v) * value(i + 1, j) + (1 - u) * v * value(i, j + 1) + u * v * value(i + 1, j + 1);
}

}  // namespace lcmsph
