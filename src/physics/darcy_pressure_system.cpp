#include "physics/darcy_pressure_system.hpp"

#include <algorithm>
#include <cmath>

namespace lcmsph {

double laplacian_normalisation(const Kernel& kernel, double dx) {
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx));
  double moment = 0.0;
  for (int i = -reach; i <= reach; ++i) {
    for (int j = -reach; j <= reach; ++j) {
      const double r = dx * std::hypot(i, j);
      if (r == 0.0 || r >= kernel.support()) continue;
      moment += dx * dx * (i * dx) * (i * dx) * std::max(0.0, -kernel.derivative(r) / r);
    }
  }
  return 1.0 / moment;
}

double lattice_kernel_sum(const Kernel& kernel, double dx) {
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx));
  double sum = 0.0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j) sum += dx * dx * kernel.value(dx * std::hypot(i, j));
  return sum;
}

void laplacian_volumes(const Particles& P, const NeighbourLists& lists, const PairKernels& K, double self_weight,
                       double lattice_sum, std::vector<double>& volume) {
  const std::size_t n = P.size();
  volume.resize(n);
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    volume[i] = P.m[i] / P.rho[i];
    if (P.kind[i] != ParticleKind::resin) continue;
    double sigma = volume[i] * self_weight;
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists.indices[k];
      sigma += P.m[j] / P.rho[j] * K.w[k];
    }
    if (sigma > 0.0) volume[i] *= lattice_sum / sigma;
  }
}

namespace {

bool is_wall(const Particles& P, std::size_t i) { return P.kind[i] == ParticleKind::wall; }

}  // namespace

void pair_conductances(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                       const std::vector<double>& mobility, const std::vector<double>& volume, double kappa,
                       std::vector<double>& g) {
  g.assign(lists.indices.size(), 0.0);
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    const double vi = volume[i];
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists.indices[k];
      const double vj = volume[j];
      const double dx = P.x[i] - P.x[j], dy = P.y[i] - P.y[j];
      const double r2 = dx * dx + dy * dy;
      if (r2 == 0.0) continue;
      const double factor = -(dx * K.grad_x[k] + dy * K.grad_y[k]) / r2;  // -W'(r) / r
      if (factor <= 0.0) continue;  // the quartic's tail (1.8 < r/h < 2) would give a negative conductance
      const double ki = mobility[i], kj = mobility[j];
      const double kij = 2.0 * ki * kj / (ki + kj);
      double gij = 2.0 * kappa * vi * vj * kij * factor;
      if (is_wall(P, i) != is_wall(P, j)) gij *= 0.5;
      g[k] = gij;
    }
  }
}

void assemble_pressure_system(const Particles& P, const NeighbourLists& lists, const std::vector<double>& g,
                              const PressureRoles& roles, Vec2 rho_g, PressureMatrix& A, Eigen::VectorXd& b) {
  const std::size_t n = P.size();
  const auto m = static_cast<Eigen::Index>(roles.unknowns);
  b = Eigen::VectorXd::Zero(m);
  for (std::size_t u = 0; u < roles.source.size(); ++u) b[static_cast<Eigen::Index>(u)] += roles.source[u];
  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(lists.indices.size() + roles.unknowns);
  for (std::size_t i = 0; i < n; ++i) {
    const int ui = roles.unknown[i];
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      if (g[k] == 0.0) continue;
      const std::uint32_t j = lists.indices[k];
      const int uj = roles.unknown[j];
      // Each pair once: from the lower index when both have lists of each other, else from the one
      // that has a list (ghosts and buffers have none).
      const bool j_lists_i = lists.count(j) > 0;
      if (j_lists_i && j < i) continue;
      if (ui < 0 && uj < 0) continue;
      if (ui == uj) continue;  // two buffer particles of one column
      const double gij = g[k];
      // Energy 1/2 g (p_i - p_j - gamma)^2 with p = x_u + offset.
      const double c = roles.offset[i] - roles.offset[j] - (rho_g.x * (P.x[i] - P.x[j]) + rho_g.y * (P.y[i] - P.y[j]));
      if (ui >= 0) {
        triplets.emplace_back(ui, ui, gij);
        b[ui] -= gij * c;
      }
      if (uj >= 0) {
        triplets.emplace_back(uj, uj, gij);
        b[uj] += gij * c;
      }
      if (ui >= 0 && uj >= 0) {
        triplets.emplace_back(ui, uj, -gij);
        triplets.emplace_back(uj, ui, -gij);
      }
    }
  }
  // An unknown with no pair (a column whose buffer touches nothing yet) keeps x = 0 by an identity row,
  // so that the matrix stays definite.
  std::vector<char> coupled(roles.unknowns, 0);
  for (const auto& t : triplets) coupled[static_cast<std::size_t>(t.row())] = 1;
  for (std::size_t u = 0; u < roles.unknowns; ++u) {
    if (coupled[u]) continue;
    triplets.emplace_back(static_cast<int>(u), static_cast<int>(u), 1.0);
    b[static_cast<Eigen::Index>(u)] = 0.0;
  }
  A.resize(m, m);
  A.setFromTriplets(triplets.begin(), triplets.end());
}

std::vector<double> flux_from_kind(const Particles& P, const NeighbourLists& lists, const std::vector<double>& g,
                                   Vec2 rho_g, ParticleKind kind, std::size_t tags) {
  std::vector<double> flux(tags, 0.0);
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != kind || P.tag[i] < 0) continue;
    double q = 0.0;
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists.indices[k];
      if (P.kind[j] == kind || g[k] == 0.0) continue;
      q += g[k] * (P.p[i] - P.p[j] - (rho_g.x * (P.x[i] - P.x[j]) + rho_g.y * (P.y[i] - P.y[j])));
    }
    flux[static_cast<std::size_t>(P.tag[i])] += q;
  }
  return flux;
}

}  // namespace lcmsph
