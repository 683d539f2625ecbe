#include "physics/part_laplacian.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace lcmsph {

namespace {

Eigen::Vector3d as_eigen(Vec3 v) { return {v.x, v.y, v.z}; }

struct LatticeDirection {
  Eigen::Vector3d e;  // unit
  double weight;      // kappa dx^3 F(r) r^2
};

std::vector<LatticeDirection> lattice_directions(const Kernel& kernel, double dx) {
  std::vector<LatticeDirection> directions;
  double moment = 0.0;
  for (const LatticeIndex& o : lattice_offsets(kernel.support() / dx)) {
    const Eigen::Vector3d r = dx * Eigen::Vector3d(o[0], o[1], o[2]);
    const double d = r.norm();
    const double f = std::max(0.0, -kernel.derivative(d) / d);
    if (f == 0.0) continue;
    directions.push_back({r / d, dx * dx * dx * f * d * d});
    moment += dx * dx * dx * f * r.x() * r.x();
  }
  for (LatticeDirection& d : directions) d.weight /= moment;
  return directions;
}

double directional_mobility(const Tensor3& B, const Eigen::Vector3d& e) {
  const double q = e.dot(B * e);
  return 1.0 / (q * q);
}

Tensor3 moment_of(const std::vector<LatticeDirection>& directions, const Tensor3& B) {
  Tensor3 m = Tensor3::Zero();
  for (const LatticeDirection& d : directions) m += d.weight * directional_mobility(B, d.e) * d.e * d.e.transpose();
  return m;
}

// The six independent components of a symmetric tensor, and back.
constexpr int kRow[6] = {0, 0, 0, 1, 1, 2}, kCol[6] = {0, 1, 2, 1, 2, 2};
Eigen::Matrix<double, 6, 1> components(const Tensor3& t) {
  Eigen::Matrix<double, 6, 1> c;
  for (int a = 0; a < 6; ++a) c[a] = t(kRow[a], kCol[a]);
  return c;
}

}  // namespace

Tensor3 principal_tensor(double k1, double k2, double k3, Vec3 axis_1, Vec3 axis_2) {
  Eigen::Matrix3d R;
  R.col(0) = as_eigen(axis_1);
  R.col(1) = as_eigen(axis_2);
  R.col(2) = as_eigen(cross(axis_1, axis_2));
  return R * Eigen::Vector3d(k1, k2, k3).asDiagonal() * R.transpose();
}

double laplacian_normalisation_3d(const Kernel& kernel, double dx) {
  double moment = 0.0;
  for (const LatticeIndex& o : lattice_offsets(kernel.support() / dx)) {
    const double r = dx * std::sqrt(static_cast<double>(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]));
    moment += dx * dx * dx * (o[0] * dx) * (o[0] * dx) * std::max(0.0, -kernel.derivative(r) / r);
  }
  return 1.0 / moment;
}

Tensor3 lattice_directional_moment_3d(const Kernel& kernel, double spacing, const Tensor3& B) {
  return moment_of(lattice_directions(kernel, spacing), B);
}

std::optional<Tensor3> calibrate_directional_mobility_3d(const Kernel& kernel, double spacing, const Tensor3& k) {
  const std::vector<LatticeDirection> directions = lattice_directions(kernel, spacing);
  // The isotropic one's B = k^(-1/2) I, along k's principal axes: the start.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(k);
  if (eigen.info() != Eigen::Success || !(eigen.eigenvalues().minCoeff() > 0.0)) return std::nullopt;
  Tensor3 B = eigen.eigenvectors() * eigen.eigenvalues().cwiseSqrt().cwiseInverse().asDiagonal() *
              eigen.eigenvectors().transpose();
  const double scale = k.cwiseAbs().maxCoeff();
  for (int iteration = 0; iteration < 80; ++iteration) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> b_eigen(B, Eigen::EigenvaluesOnly);
    if (!(b_eigen.eigenvalues().minCoeff() > 0.0)) return std::nullopt;
    const Eigen::Matrix<double, 6, 1> residual = components(moment_of(directions, B) - k);
    if (residual.cwiseAbs().maxCoeff() <= 1e-13 * scale) return B;
    // d(q^-2) = -2 q^-3 dq, dq = e.dB.e: the off-diagonal components count twice.
    Eigen::Matrix<double, 6, 6> jacobian = Eigen::Matrix<double, 6, 6>::Zero();
    for (const LatticeDirection& d : directions) {
      const double q = d.e.dot(B * d.e);
      const double dw = -2.0 * d.weight / (q * q * q);
      Eigen::Matrix<double, 6, 1> ee, dq;
      for (int a = 0; a < 6; ++a) {
        ee[a] = d.e[kRow[a]] * d.e[kCol[a]];
        dq[a] = (kRow[a] == kCol[a] ? 1.0 : 2.0) * ee[a];
      }
      jacobian += dw * ee * dq.transpose();
    }
    const Eigen::Matrix<double, 6, 1> step = jacobian.fullPivLu().solve(-residual);
    if (!step.allFinite()) return std::nullopt;
    // Damped: never more than half of B's size in one step, so that B stays positive definite.
    const double size = B.diagonal().cwiseAbs().maxCoeff();
    const double damping = std::min(1.0, 0.5 * size / std::max(step.cwiseAbs().maxCoeff(), 1e-300));
    for (int a = 0; a < 6; ++a) {
      B(kRow[a], kCol[a]) += damping * step[a];
      B(kCol[a], kRow[a]) = B(kRow[a], kCol[a]);
    }
  }
  return std::nullopt;
}

double region_mobility_along(const PartConductivity& k, std::size_t region, Vec3 e) {
  const std::optional<Tensor3>& B = k.directional[region];
  return B ? directional_mobility(*B, as_eigen(e)) : k.mobility[region];
}

std::vector<float> part_pair_conductances(const std::vector<LatticeIndex>& nodes, const NeighbourLists& lists,
                                          const Kernel& kernel, double dx, const PartConductivity& k) {
  const double kappa = laplacian_normalisation_3d(kernel, dx);
  const double volume = dx * dx * dx;
  std::vector<float> g(lists.indices.size(), 0.0f);
  const std::size_t n = nodes.size();
#pragma omp parallel for schedule(static, 1024)
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t p = lists.offsets[i]; p < lists.offsets[i + 1]; ++p) {
      const std::uint32_t j = lists.indices[p];
      const Vec3 r{dx * (nodes[j][0] - nodes[i][0]), dx * (nodes[j][1] - nodes[i][1]), dx * (nodes[j][2] - nodes[i][2])};
      const double d = norm(r);
      const double f = std::max(0.0, -kernel.derivative(d) / d);
      if (f == 0.0) continue;
      const Vec3 e = (1.0 / d) * r;
      const double ki = region_mobility_along(k, k.region[i], e), kj = region_mobility_along(k, k.region[j], e);
      const double kij = 2.0 * ki * kj / (ki + kj);
      const double wall = k.is_wall[i] || k.is_wall[j] ? 0.5 : 1.0;
      g[p] = static_cast<float>(wall * 2.0 * kappa * volume * volume * kij * f);
    }
  }
  return g;
}

}  // namespace lcmsph
