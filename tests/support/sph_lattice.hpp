#pragma once
// A regular 2D lattice of resin particles (dx = 1 mm, h = 1.5 dx) with its neighbour lists, pair
// kernels and fields, evaluated the way WcsphSolver::evaluate_rates does: the fixture of the unit
// tests of the physics terms.
#include <cmath>
#include <string>
#include <vector>

#include "physics/flow_fields.hpp"
#include "solvers/derived_parameters.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/particles.hpp"

namespace lcmsph::test_lattice {

constexpr double dx = 1e-3;       // m
constexpr double ratio = 1.5;     // h / dx
constexpr double rho0 = 1400.0;   // kg/m^3 (Table 1)
constexpr long n_side = 21;       // 21 x 21 lattice: the centre is 10 dx from every edge

inline std::string kernel_name(KernelType k) { return k == KernelType::quartic ? "quartic" : "wendland_c2"; }

// A lattice of resin particles on (i dx, j dx), i, j in [0, n_side), with its neighbour lists, pair
// kernels and fields, evaluated the way WcsphSolver::evaluate_rates does.
struct Lattice {
  KernelType type;
  Kernel kernel;
  Particles P;
  NeighbourLists lists;
  PairKernels pairs;
  FlowFields F;
  double moment;  // lattice gradient moment M
  long reach;     // support in spacings, rounded up

  explicit Lattice(KernelType t, long nx = n_side, long ny = n_side)
      : type(t), kernel(t, ratio * dx, 2), moment(lattice_gradient_moment(t, ratio)),
        reach(static_cast<long>(std::ceil(kernel.support() / dx - 1e-9))) {
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i)
        P.push_back(i * dx, j * dx, 0.0, 0.0, rho0, rho0 * dx * dx, ParticleKind::resin, 0);
  }

  // Neighbours, kernels, the per-particle factors the solver fills before the terms, and zeroed rates.
  void prepare() {
    NeighbourSearchOptions options;
    options.radius = kernel.support() * 1.1;
    lists = find_neighbours(P.x, P.y, options);
    compute_pair_kernels(P, lists, kernel, pairs);
    F.resize(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] == ParticleKind::resin) {
        F.visc_vx[i] = P.vx[i];
        F.visc_vy[i] = P.vy[i];
      }
      F.volume[i] = P.m[i] / P.rho[i];
      F.inv_rho2[i] = 1.0 / (P.rho[i] * P.rho[i]);
      F.p_over_rho2[i] = P.p[i] * F.inv_rho2[i];
    }
  }

  // Particles at least `spacings` lattice spacings from every edge of the lattice (nx = ny = n_side).
  std::vector<std::size_t> interior(long spacings, long nx = n_side, long ny = n_side) const {
    std::vector<std::size_t> out;
    for (long j = spacings; j < ny - spacings; ++j)
      for (long i = spacings; i < nx - spacings; ++i) out.push_back(static_cast<std::size_t>(j * nx + i));
    return out;
  }
};

// rho0 +- amplitude on alternate nodes: the noise of a spacing's wavelength.
inline void set_checkerboard(Lattice& L, double amplitude) {
  for (std::size_t i = 0; i < L.P.size(); ++i) {
    const long ix = std::lround(L.P.x[i] / dx), iy = std::lround(L.P.y[i] / dx);
    L.P.rho[i] = rho0 + ((ix + iy) % 2 == 0 ? amplitude : -amplitude);
  }
}

// s = eps~ / eps_bulk falling from 1 to 0.8 as across a smoothed porosity step at x = 1 cm, with the
// intrinsic density uniform: rho* = s rho0 and m = rho* dx^2, as the solver sets them. Returns s.
inline std::vector<double> set_smoothed_porosity_step(Lattice& L) {
  std::vector<double> s(L.P.size());
  for (std::size_t i = 0; i < L.P.size(); ++i) {
    s[i] = 1.0 - 0.2 / (1.0 + std::exp(-(L.P.x[i] - 0.01) / 0.0015));
    L.P.rho[i] = s[i] * rho0;
    L.P.m[i] = s[i] * rho0 * dx * dx;
  }
  return s;
}

}  // namespace lcmsph::test_lattice
