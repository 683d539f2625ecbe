#include "physics/directional_mobility.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace lcmsph {

namespace {

struct LatticeDirection {
  double ex, ey, weight;  // unit direction and kappa dx^2 F(r) r^2 (F = max(0, -W'/r))
};

std::vector<LatticeDirection> lattice_directions(const Kernel& kernel, double dx) {
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx));
  std::vector<LatticeDirection> directions;
  double moment = 0.0;
  for (int i = -reach; i <= reach; ++i) {
    for (int j = -reach; j <= reach; ++j) {
      const double r = dx * std::hypot(i, j);
      if (r == 0.0 || r >= kernel.support()) continue;
      const double f = std::max(0.0, -kernel.derivative(r) / r);
      if (f == 0.0) continue;
      directions.push_back({i * dx / r, j * dx / r, dx * dx * f * r * r});
      moment += dx * dx * f * (i * dx) * (i * dx);
    }
  }
  for (LatticeDirection& d : directions) d.weight /= moment;  // kappa
  return directions;
}

Tensor2 moment_of(const std::vector<LatticeDirection>& directions, Tensor2 B) {
  Tensor2 m;
  for (const LatticeDirection& d : directions) {
    const double w = d.weight * directional_mobility(B, d.ex, d.ey);
    m.xx += w * d.ex * d.ex;
    m.xy += w * d.ex * d.ey;
    m.yy += w * d.ey * d.ey;
  }
  return m;
}

}  // namespace

Tensor2 lattice_directional_moment(const Kernel& kernel, double spacing, Tensor2 B) {
  return moment_of(lattice_directions(kernel, spacing), B);
}

std::optional<Tensor2> calibrate_directional_mobility(const Kernel& kernel, double spacing, Tensor2 k) {
  const std::vector<LatticeDirection> directions = lattice_directions(kernel, spacing);
  Tensor2 B = std::pow(determinant(k), 0.25) * inverse(k);  // the continuum's
  const double scale = std::max(std::abs(k.xx), std::abs(k.yy));
  for (int iteration = 0; iteration < 60; ++iteration) {
    if (!(determinant(B) > 0.0 && B.xx > 0.0)) return std::nullopt;
    // Residual and Jacobian of the moment in (B.xx, B.xy, B.yy): d(q^-2) = -2 q^-3 dq.
    Eigen::Vector3d residual;
    Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
    const Tensor2 m = moment_of(directions, B);
    residual << m.xx - k.xx, m.xy - k.xy, m.yy - k.yy;
    if (residual.cwiseAbs().maxCoeff() <= 1e-13 * scale) return B;
    for (const LatticeDirection& d : directions) {
      const double q = quadratic_form(B, d.ex, d.ey);
      const double dw = -2.0 * d.weight / (q * q * q);
      const Eigen::Vector3d e2(d.ex * d.ex, d.ex * d.ey, d.ey * d.ey);
      const Eigen::Vector3d dq(d.ex * d.ex, 2.0 * d.ex * d.ey, d.ey * d.ey);
      jacobian += dw * e2 * dq.transpose();
    }
    const Eigen::Vector3d step = jacobian.fullPivLu().solve(-residual);
    if (!step.allFinite()) return std::nullopt;
    // Damped: never more than half of B's size in one step, so that B stays positive definite.
    const double size = std::max(std::abs(B.xx), std::abs(B.yy));
    const double damping = std::min(1.0, 0.5 * size / std::max(step.cwiseAbs().maxCoeff(), 1e-300));
    B.xx += damping * step[0];
    B.xy += damping * step[1];
    B.yy += damping * step[2];
  }
  return std::nullopt;
}

}  // namespace lcmsph
