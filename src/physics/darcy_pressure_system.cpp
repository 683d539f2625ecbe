#include "physics/darcy_pressure_system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "physics/directional_mobility.hpp"
#include "physics/pressure_rows.hpp"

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

namespace {

// Where the volumes and conductances take a pair's kernel weight W_ij and its -W'(r_ij) / r_ij from:
// the pair kernels of the step, or the kernel at the pair's distance.
struct StoredPairKernels {
  const PairKernels& K;
  double weight(std::uint32_t k, double, double) const { return K.w[k]; }
  double radial_factor(std::uint32_t k, double dx, double dy) const {
    return -(dx * K.grad_x[k] + dy * K.grad_y[k]) / (dx * dx + dy * dy);
  }
};

struct KernelAtDistance {
  const Kernel& kernel;
  double weight(std::uint32_t, double dx, double dy) const { return kernel.value(std::sqrt(dx * dx + dy * dy)); }
  double radial_factor(std::uint32_t, double dx, double dy) const {
    const double r = std::sqrt(dx * dx + dy * dy);
    return -kernel.derivative(r) / r;
  }
};

template <class PairWeights>
void volumes_of(const Particles& P, const NeighbourLists& lists, const PairWeights& K, double self_weight,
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
      sigma += P.m[j] / P.rho[j] * K.weight(k, P.x[i] - P.x[j], P.y[i] - P.y[j]);
    }
    if (sigma > 0.0) volume[i] *= lattice_sum / sigma;
  }
}

bool is_wall(const Particles& P, std::size_t i) { return P.kind[i] == ParticleKind::wall; }

template <class PairWeights>
void conductances_of(const Particles& P, const NeighbourLists& lists, const PairWeights& K,
                     const std::vector<double>& mobility, const std::vector<Tensor2>& directional,
                     const std::vector<Tensor2>& moment, const std::vector<double>& volume, double kappa,
                     PairConductances& g) {
  g.assign(lists.indices.size(), 0.0);
  const std::size_t n = P.size();
  const bool anisotropic = !directional.empty(), corrected = !moment.empty();
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    const double vi = volume[i];
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists.indices[k];
      const double vj = volume[j];
      const double dx = P.x[i] - P.x[j], dy = P.y[i] - P.y[j];
      const double r2 = dx * dx + dy * dy;
      if (r2 == 0.0) continue;
      const double factor = K.radial_factor(k, dx, dy);  // -W'(r) / r
      if (factor <= 0.0) continue;  // the quartic's tail (1.8 < r/h < 2) would give a negative conductance
      double ki = mobility[i], kj = mobility[j];
      if (anisotropic) {
        const double r = std::sqrt(r2), ex = dx / r, ey = dy / r;
        ki = directional_mobility(directional[i], ex, ey);
        kj = directional_mobility(directional[j], ex, ey);
      }
      const double kij = 2.0 * ki * kj / (ki + kj);
      double gij = 2.0 * kappa * vi * vj * kij * factor;
      if (is_wall(P, i) != is_wall(P, j)) gij *= 0.5;
      if (corrected) {
        const double r = std::sqrt(r2), ex = dx / r, ey = dy / r;
        gij *= 2.0 / (quadratic_form(moment[i], ex, ey) + quadratic_form(moment[j], ex, ey));
      }
      g[k] = gij;
    }
  }
}

}  // namespace

void laplacian_volumes(const Particles& P, const NeighbourLists& lists, const PairKernels& K, double self_weight,
                       double lattice_sum, std::vector<double>& volume) {
  volumes_of(P, lists, StoredPairKernels{K}, self_weight, lattice_sum, volume);
}

void laplacian_volumes(const Particles& P, const NeighbourLists& lists, const Kernel& kernel, double lattice_sum,
                       std::vector<double>& volume) {
  volumes_of(P, lists, KernelAtDistance{kernel}, kernel.value(0.0), lattice_sum, volume);
}

void pair_conductances(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                       const std::vector<double>& mobility, const std::vector<Tensor2>& directional,
                       const std::vector<Tensor2>& moment, const std::vector<double>& volume, double kappa,
                       PairConductances& g) {
  conductances_of(P, lists, StoredPairKernels{K}, mobility, directional, moment, volume, kappa, g);
}

void pair_conductances(const Particles& P, const NeighbourLists& lists, const Kernel& kernel,
                       const std::vector<double>& mobility, const std::vector<Tensor2>& directional,
                       const std::vector<Tensor2>& moment, const std::vector<double>& volume, double kappa,
                       PairConductances& g) {
  conductances_of(P, lists, KernelAtDistance{kernel}, mobility, directional, moment, volume, kappa, g);
}

void drop_pairs_without_conductance(NeighbourLists& lists, PairConductances& g) {
  if (g.size() != lists.indices.size()) throw std::invalid_argument("drop_pairs_without_conductance: g is not aligned with the lists");
  std::size_t kept = 0;
  std::uint32_t first = 0;
  for (std::size_t i = 0; i + 1 < lists.offsets.size(); ++i) {
    const std::uint32_t end = lists.offsets[i + 1];
    for (std::uint32_t k = first; k < end; ++k)
      if (g[k] != 0.0f) {
        lists.indices[kept] = lists.indices[k];
        g[kept++] = g[k];
      }
    first = end;
    lists.offsets[i + 1] = static_cast<std::uint32_t>(kept);
  }
  lists.indices.resize(kept);
  lists.indices.shrink_to_fit();
  g.resize(kept);
  g.shrink_to_fit();
}

void spacing_moments(const Particles& P, const NeighbourLists& lists, const PairKernels& K,
                     const std::vector<double>& volume, double kappa, std::vector<Tensor2>& moment) {
  const std::size_t n = P.size();
  moment.resize(n);
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    Tensor2 m{1.0, 0.0, 1.0};
    if (P.kind[i] == ParticleKind::resin) {
      m = Tensor2{};
      for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
        const std::uint32_t j = lists.indices[k];
        const double dx = P.x[i] - P.x[j], dy = P.y[i] - P.y[j];
        const double r2 = dx * dx + dy * dy;
        if (r2 == 0.0) continue;
        const double factor = -(dx * K.grad_x[k] + dy * K.grad_y[k]) / r2;
        if (factor <= 0.0) continue;
        const double w = kappa * volume[j] * factor;
        m.xx += w * dx * dx;
        m.xy += w * dx * dy;
        m.yy += w * dy * dy;
      }
      if (!(m.xx > 0.0 && m.yy > 0.0)) m = Tensor2{1.0, 0.0, 1.0};
    }
    moment[i] = m;
  }
}

// Row by row, straight into CSR: unknown u's row sums the pairs of every particle tied to u (one
// particle, or a constant-velocity column's buffer), each seen from that particle's own list. A pair
// of two listed particles is thus seen from both ends, with the same g (pair_conductances and the gate
// cut are symmetric), which keeps the matrix symmetric; a listless end (a ghost) is a known value.
// Rows are independent, so they are built in parallel.
TiedParticles particles_of_unknowns(const PressureRoles& roles, std::size_t n) {
  const std::size_t m = roles.unknowns;
  TiedParticles t{std::vector<std::uint32_t>(m + 1, 0), {}};
  for (std::size_t i = 0; i < n; ++i)
    if (roles.unknown[i] >= 0) ++t.start[static_cast<std::size_t>(roles.unknown[i]) + 1];
  for (std::size_t u = 0; u < m; ++u) t.start[u + 1] += t.start[u];
  t.tied.resize(t.start[m]);
  std::vector<std::uint32_t> fill(t.start.begin(), t.start.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    if (roles.unknown[i] >= 0) t.tied[fill[static_cast<std::size_t>(roles.unknown[i])]++] = static_cast<std::uint32_t>(i);
  return t;
}

namespace {

// Sorted column indices (CSR as Eigen keeps it): an insertion sort of a short row.
void sort_row(int* col, double* val, int count) {
  for (int e = 1; e < count; ++e) {
    const int c = col[e];
    const double v = val[e];
    int f = e - 1;
    for (; f >= 0 && col[f] > c; --f) {
      col[f + 1] = col[f];
      val[f + 1] = val[f];
    }
    col[f + 1] = c;
    val[f + 1] = v;
  }
}

}  // namespace

int build_row(const RowSources& from, std::size_t u, int* col, double* val, double& rhs_out, std::vector<int>& slot,
              RowPairs pairs) {
  const PressureRoles& roles = from.roles;
  const Particles& P = from.P;
  const double within2 = pairs.within * pairs.within;
  int count = 1;
  col[0] = static_cast<int>(u);
  val[0] = u < roles.storage.size() ? roles.storage[u] : 0.0;
  bool paired = false;
  // A local sum: through rhs_out every store to val (a double, which may alias it) would reload it.
  double rhs = u < roles.source.size() ? roles.source[u] : 0.0;
  for_each_pair_of(from, u, [&](std::uint32_t i, std::uint32_t j, int uj, double gij) {
    if (within2 > 0.0 && uj >= 0) {
      const double dx = P.x[i] - P.x[j], dy = P.y[i] - P.y[j], dz = P.z[i] - P.z[j];  // dz: 0 in 2D
      if (dx * dx + dy * dy + dz * dz > within2) return;
    }
    paired = true;
    val[0] += gij;
    rhs -= gij * known_pressure_drop(from, i, j);
    if (uj < 0) return;
    int& at = slot[static_cast<std::size_t>(uj)];
    if (at < 0) {
      at = count++;
      col[at] = uj;
      val[at] = 0.0;
    }
    val[at] -= gij;
  });
  for (int e = 1; e < count; ++e) slot[static_cast<std::size_t>(col[e])] = -1;
  // An unknown with no pair (a column whose buffer touches nothing yet) keeps x = 0 by an identity
  // row, so that the matrix stays definite.
  if (!paired && val[0] == 0.0) {
    val[0] = pairs.empty_diagonal;
    rhs = 0.0;
  }
  rhs_out = rhs;
  sort_row(col, val, count);
  return count;
}

namespace {

// A's storage with room for `entries` (and a tenth more, as the filled region grows): storage too
// small is freed before the new is taken, so that the old matrix and the new never take memory
// together (they are the largest arrays of a large run).
void make_room(PressureMatrix& A, std::size_t m, std::size_t entries) {
  A.resize(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));  // no entries; the storage stays
  if (static_cast<std::size_t>(A.data().allocatedSize()) < entries) A.data().squeeze();  // frees it
  A.data().resize(static_cast<Eigen::Index>(entries), 0.1);
}

// The most entries each row can have: the diagonal and every pair of its particles that couples it to
// another unknown (a pair to a particle of a tied unknown counts once per pair, so rows next to a gate
// column have room to spare). Rows holding a pair to a fixed pressure have fewer entries than their lists.
std::vector<std::size_t> row_room(const NeighbourLists& lists, const PairConductances& g, const PressureRoles& roles,
                                  const TiedParticles& tied) {
  const std::size_t m = roles.unknowns;
  std::vector<std::size_t> room(m + 1, 0);
#pragma omp parallel for schedule(static, 1024)
  for (std::size_t u = 0; u < m; ++u) {
    std::size_t r = 1;
    for (std::uint32_t t = tied.start[u]; t < tied.start[u + 1]; ++t) {
      const std::uint32_t i = tied.tied[t];
      for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k)
        r += g[k] != 0.0 && roles.unknown[lists.indices[k]] >= 0;
    }
    room[u + 1] = r;
  }
  for (std::size_t u = 0; u < m; ++u) room[u + 1] += room[u];
  return room;
}

// The rows were built at the start of their room (room[u], the most they can hold); they are moved
// down onto each other. Each thread first packs its own block of rows within the block's room, then
// the blocks move down in order: a block's place may overlap the room of the one before it.
void pack_rows_in_place(const std::vector<std::size_t>& room, const std::vector<int>& used, PressureMatrix& A) {
  const std::size_t m = used.size();
  int* outer = A.outerIndexPtr();
  outer[0] = 0;
  for (std::size_t u = 0; u < m; ++u) outer[u + 1] = outer[u] + used[u];
  int* inner = A.innerIndexPtr();
  double* value = A.valuePtr();
  const auto move_entries = [&](std::size_t to, std::size_t from, std::size_t count) {
    if (to == from || count == 0) return;
    std::memmove(inner + to, inner + from, count * sizeof(int));
    std::memmove(value + to, value + from, count * sizeof(double));
  };
  const std::size_t blocks = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  const auto block_start = [&](std::size_t b) { return m * b / blocks; };
#pragma omp parallel for schedule(static, 1)
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t first = block_start(b);
    for (std::size_t u = first; u < block_start(b + 1); ++u)
      move_entries(room[first] + static_cast<std::size_t>(outer[u] - outer[first]), room[u],
                   static_cast<std::size_t>(used[u]));
  }
  for (std::size_t b = 1; b < blocks; ++b) {
    const std::size_t first = block_start(b), end = block_start(b + 1);
    move_entries(static_cast<std::size_t>(outer[first]), room[first], static_cast<std::size_t>(outer[end] - outer[first]));
  }
  A.resizeNonZeros(outer[m]);  // a smaller size: the storage stays
}

}  // namespace

void assemble_pressure_system(const Particles& P, const NeighbourLists& lists, const PairConductances& g,
                              const PressureRoles& roles, Vec2 rho_g, PressureMatrix& A, Eigen::VectorXd& b) {
  const std::size_t m = roles.unknowns;
  const TiedParticles tied = particles_of_unknowns(roles, P.size());
  // The rows are built straight into A's storage, in room of their largest size, and then packed:
  // a separate array of that room would take as much memory again as A.
  const std::vector<std::size_t> room = row_room(lists, g, roles, tied);
  make_room(A, m, room[m]);
  int* columns = A.innerIndexPtr();
  double* values = A.valuePtr();
  std::vector<int> used(m, 0);
  b = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m));
  const RowSources sources{P, lists, g, roles, tied, rho_g};
#pragma omp parallel
  {
    std::vector<int> slot(m, -1);
#pragma omp for schedule(static, 256)
    for (std::size_t u = 0; u < m; ++u)
      used[u] = build_row(sources, u, columns + room[u], values + room[u], b[static_cast<Eigen::Index>(u)], slot);
  }
  pack_rows_in_place(room, used, A);
}

std::vector<double> flux_from_kind(const Particles& P, const NeighbourLists& lists, const PairConductances& g,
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
