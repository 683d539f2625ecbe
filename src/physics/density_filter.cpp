#include "physics/density_filter.hpp"

#include <cmath>

namespace lcmsph {

namespace {

// Sum V_j W_ij (itself included) below which a support counts as cut by the front (1 on a full lattice).
constexpr double kFullSupport = 0.95;

// The particle's own intrinsic density, f = rho* / s.
double intrinsic(const Particles& P, const FlowFields& F, std::size_t i) {
  return F.porous() ? P.rho[i] / F.porosity_scale[i] : P.rho[i];
}

// Sums over the support of i (itself included): the zeroth moment and, for the first order, the
// moments of the offsets x_j - x_i, and the same weighted by f_j.
struct Moments {
  double w = 0.0, wx = 0.0, wy = 0.0, wxx = 0.0, wxy = 0.0, wyy = 0.0;  // sum V_j W_ij (1, r, r r)
  double f = 0.0, fx = 0.0, fy = 0.0;                                  // sum V_j f_j W_ij (1, r)
};

Moments support_moments(const Particles& P, const NeighbourLists& lists, const PairKernels& K, double self_weight,
                        const FlowFields& F, std::size_t i) {
  Moments m;
  const double fi = intrinsic(P, F, i);
  const double vi = P.m[i] / P.rho[i];
  m.w = vi * self_weight;
  m.f = vi * fi * self_weight;
  for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
    const std::uint32_t j = lists.indices[k];
    if (P.kind[j] == ParticleKind::air) continue;
    const double vw = P.m[j] / P.rho[j] * K.w[k];
    if (vw == 0.0) continue;
    const double rx = P.x[j] - P.x[i], ry = P.y[j] - P.y[i];
    const double fj = intrinsic(P, F, j);
    m.w += vw;
    m.wx += vw * rx;
    m.wy += vw * ry;
    m.wxx += vw * rx * rx;
    m.wxy += vw * rx * ry;
    m.wyy += vw * ry * ry;
    m.f += vw * fj;
    m.fx += vw * fj * rx;
    m.fy += vw * fj * ry;
  }
  return m;
}

// The value at x_i of the linear fit: solve [w wx wy; wx wxx wxy; wy wxy wyy] (a, g) = (f, fx, fy) for
// the value a. Returns false where the matrix is too close to singular to trust (relative determinant).
bool first_order_value(const Moments& m, double& value) {
  const double a00 = m.w, a01 = m.wx, a02 = m.wy, a11 = m.wxx, a12 = m.wxy, a22 = m.wyy;
  const double c00 = a11 * a22 - a12 * a12;
  const double c01 = a02 * a12 - a01 * a22;
  const double c02 = a01 * a12 - a02 * a11;
  const double det = a00 * c00 + a01 * c01 + a02 * c02;
  // Scale-free test: det against the product of the diagonal (1 for an orthogonal, full support).
  if (!(std::abs(det) > 1e-3 * std::abs(a00 * a11 * a22))) return false;
  const double fitted = (c00 * m.f + c01 * m.fx + c02 * m.fy) / det;
  if (!std::isfinite(fitted)) return false;
  value = fitted;
  return true;
}

}  // namespace

void filter_density(Particles& P, const NeighbourLists& lists, const PairKernels& K, double self_weight,
                    DensityFilter filter, FlowFields& F, bool spare_front_band) {
  if (filter == DensityFilter::off) return;
  const std::size_t n = P.size();
  std::vector<double>& filtered = F.drho;  // scratch: the rates are recomputed before they are read
  std::vector<std::uint8_t> full(n, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const Moments m = support_moments(P, lists, K, self_weight, F, i);
    filtered[i] = P.rho[i];
    if (m.w < kFullSupport) continue;
    full[i] = 1;
    double value = m.f / m.w;
    if (filter == DensityFilter::mls) first_order_value(m, value);
    filtered[i] = F.porous() ? value * F.porosity_scale[i] : value;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    bool spare = !full[i];
    if (spare_front_band && !spare)
      for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1] && !spare; ++k) {
        const std::uint32_t j = lists.indices[k];
        spare = P.kind[j] == ParticleKind::resin && !full[j] && K.w[k] > 0.0;
      }
    if (!spare) P.rho[i] = filtered[i];
  }
}

}  // namespace lcmsph
