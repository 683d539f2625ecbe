#include "physics/pair_pressure_system.hpp"

#include <omp.h>

#include <algorithm>

namespace lcmsph {

void PairPressureSystem::prepare(const Particles& P, const NeighbourLists& lists, const PairConductances& g,
                                 const PressureRoles& roles, Vec2 rho_g, Eigen::VectorXd& b,
                                 double preconditioner_within) {
  threads_ = omp_get_max_threads();
  preconditioner_within_ = preconditioner_within;
  particles_ = &P;
  lists_ = &lists;
  g_ = &g;
  roles_ = &roles;
  rho_g_ = rho_g;
  assembled_ = false;
  SparseMatrixRM().swap(matrix_);  // frees it (an assignment would keep its storage)
  tied_ = particles_of_unknowns(roles, P.size());
  const std::size_t m = roles.unknowns;
  diagonal_.resize(static_cast<Eigen::Index>(m));
  b.resize(static_cast<Eigen::Index>(m));
  // Sized here, on the calling thread: a worker's allocation stays in its own malloc arena once freed
  // (see find_neighbours).
  slots_.resize(static_cast<std::size_t>(threads_));
  for (std::vector<int>& slot : slots_) slot.assign(m, -1);
  // The diagonal and b of build_row: every pair of u's particles to another unknown or to a known
  // value adds g to the diagonal and g (known offsets and gravity) to b.
  const RowSources sources{P, lists, g, roles, tied_, rho_g};
#pragma omp parallel for schedule(static, 256)
  for (std::size_t u = 0; u < m; ++u) {
    double diagonal = u < roles.storage.size() ? roles.storage[u] : 0.0;
    double rhs = u < roles.source.size() ? roles.source[u] : 0.0;
    for_each_pair_of(sources, u, [&](std::uint32_t i, std::uint32_t j, int, double gij) {
      diagonal += gij;
      rhs -= gij * known_pressure_drop(sources, i, j);
    });
    if (diagonal == 0.0) {  // no pair and no storage: the identity row of build_row, x = 0
      diagonal = 1.0;
      rhs = 0.0;
    }
    diagonal_[static_cast<Eigen::Index>(u)] = diagonal;
    b[static_cast<Eigen::Index>(u)] = rhs;
  }
}

// Rows in parallel on the threads of the step (hypre's solve runs on one, linear_solver.cpp), each
// row's sum in list order: the same bits on any number of threads. x is read shifted by one with a 0
// in front, so that a pair to a known value (unknown -1) adds 0 without a branch; only the rows of
// several particles (a gate column, a body of air) test for pairs within themselves.
void PairPressureSystem::apply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  const NeighbourLists& lists = *lists_;
  const PairConductances& g = *g_;
  const std::vector<int>& unknown = roles_->unknown;
  const Eigen::Index m = rows();
  shifted_x_.resize(static_cast<std::size_t>(m) + 1);
  shifted_x_[0] = 0.0;
  std::copy(x.data(), x.data() + m, shifted_x_.begin() + 1);
  const double* xz = shifted_x_.data() + 1;  // xz[-1] = 0
  y.resize(m);
#pragma omp parallel for schedule(static, 1024) num_threads(threads_)
  for (Eigen::Index u = 0; u < m; ++u) {
    double sum = diagonal_[u] * x[u];
    const std::uint32_t first = tied_.start[static_cast<std::size_t>(u)], end = tied_.start[static_cast<std::size_t>(u) + 1];
    if (end == first + 1) {
      const std::uint32_t i = tied_.tied[first];
      for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k)
        sum -= static_cast<double>(g[k]) * xz[unknown[lists.indices[k]]];
    } else {
      for (std::uint32_t s = first; s < end; ++s) {
        const std::uint32_t i = tied_.tied[s];
        for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
          const int uj = unknown[lists.indices[k]];
          if (uj != u) sum -= static_cast<double>(g[k]) * xz[uj];
        }
      }
    }
    y[u] = sum;
  }
}

// The block's rows built in parallel (each thread with its own column slots) in room of their largest
// size, then appended packed: a set-up reads the rows twice, and at half a million nodes one thread
// alone would take a good part of a second for each.
void PairPressureSystem::append_rows(Eigen::Index first, Eigen::Index end, std::vector<int>& lengths,
                                     std::vector<int>& columns, std::vector<double>& values) const {
  append_rows_within(first, end, lengths, columns, values, 0.0);
}

void PairPressureSystem::append_preconditioner_rows(Eigen::Index first, Eigen::Index end, std::vector<int>& lengths,
                                                    std::vector<int>& columns, std::vector<double>& values) const {
  append_rows_within(first, end, lengths, columns, values, preconditioner_within_);
}

// A row of the preconditioner left without a pair (none of its pairs near) keeps the row's diagonal,
// a Jacobi step on that unknown, so that M stays definite and scaled as A.
void PairPressureSystem::append_rows_within(Eigen::Index first, Eigen::Index end, std::vector<int>& lengths,
                                            std::vector<int>& columns, std::vector<double>& values,
                                            double within) const {
  const RowSources sources{*particles_, *lists_, *g_, *roles_, tied_, rho_g_};
  const std::size_t rows = static_cast<std::size_t>(end - first);
  std::vector<std::size_t> room(rows + 1, 0);
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t u = static_cast<std::size_t>(first) + r;
    std::size_t size = 1;
    for (std::uint32_t s = tied_.start[u]; s < tied_.start[u + 1]; ++s) size += lists_->count(tied_.tied[s]);
    room[r + 1] = room[r] + size;
  }
  std::vector<int> col(room[rows]), used(rows);
  std::vector<double> val(room[rows]);
  slots_.resize(static_cast<std::size_t>(threads_));
#pragma omp parallel num_threads(threads_)
  {
    std::vector<int>& slot = slots_[static_cast<std::size_t>(omp_get_thread_num())];
    slot.resize(static_cast<std::size_t>(rows_of_system()), -1);
    double rhs = 0.0;
#pragma omp for schedule(static, 256)
    for (std::size_t r = 0; r < rows; ++r) {
      const std::size_t u = static_cast<std::size_t>(first) + r;
      const RowPairs pairs = within > 0.0 ? RowPairs{within, diagonal_[static_cast<Eigen::Index>(u)]} : RowPairs{};
      used[r] = build_row(sources, u, col.data() + room[r], val.data() + room[r], rhs, slot, pairs);
    }
  }
  for (std::size_t r = 0; r < rows; ++r) {
    lengths.push_back(used[r]);
    columns.insert(columns.end(), col.begin() + static_cast<std::ptrdiff_t>(room[r]),
                   col.begin() + static_cast<std::ptrdiff_t>(room[r]) + used[r]);
    values.insert(values.end(), val.begin() + static_cast<std::ptrdiff_t>(room[r]),
                  val.begin() + static_cast<std::ptrdiff_t>(room[r]) + used[r]);
  }
}

const SparseMatrixRM& PairPressureSystem::matrix() const {
  if (assembled_) return matrix_;
  std::vector<int> lengths, columns;
  std::vector<double> values;
  append_rows(0, rows(), lengths, columns, values);
  matrix_.resize(rows(), rows());
  matrix_.resizeNonZeros(static_cast<Eigen::Index>(values.size()));
  int* outer = matrix_.outerIndexPtr();
  outer[0] = 0;
  for (std::size_t r = 0; r < lengths.size(); ++r) outer[r + 1] = outer[r] + lengths[r];
  std::copy(columns.begin(), columns.end(), matrix_.innerIndexPtr());
  std::copy(values.begin(), values.end(), matrix_.valuePtr());
  assembled_ = true;
  return matrix_;
}

}  // namespace lcmsph
