#pragma once
#include "physics/flow_fields.hpp"
#include <algorithm>

#include "sph/pair_kernels.hpp"
#include "sph/pair_sum.hpp"

namespace lcmsph {
// First term of eq. (10) divided by eps (docs/model.md), -(1/rho_i) grad p, in the paper's symmetric form
// -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij, scaled by `correction` =
//   1 / (lattice gradient moment). Missing neighbours beyond the front act as p = 0. Its error is of
//   order p_i / h times the particle disorder: with the inlet at 100 times the pressure drop over one h
//   (the 1D strip) a few per cent of disorder cost a few per cent of inlet pressure. The first-order
//   consistent difference form sum_j V_j (p_j - p_i) grad W (with or without the kernel gradient
//   correction matrix, with mirror ghosts in the air) lacks the symmetric form's repulsion that keeps
//   the particles ordered: alone, the 1D strip went unstable within 0.2 s. Zoned porosity uses it with
//   a repulsion of its own and the density diffusion (add_consistent_pressure_gradient).
//   Pairs with a wall particle take the pressures clipped at zero: a wall only pushes. Resin in
//   tension (a ragged front, capillary suction) would otherwise be pulled through it (measured: a
//   square mold leaked two particles at a corner at 0.29 s with the quartic).
void add_symmetric_pressure_gradient(const Particles& particles, const NeighbourLists& lists,
                                     const PairKernels& kernels, double correction, FlowFields& fields);

// The same as a term of sum_pairs (sph/pair_sum.hpp): it subtracts correction * sum from fields.ax, ay.
// Needs fields.p_over_rho2.
struct SymmetricPressureTerm {
  const Particles& P;
  FlowFields& F;
  double correction = 1.0;
  double own = 0.0, own_wall = 0.0, sx = 0.0, sy = 0.0;

  void begin(std::size_t i) {
    own = F.p_over_rho2[i];
    own_wall = std::max(own, 0.0);
    sx = sy = 0.0;
  }
  void add(const NeighbourPair& p) {
    // A wall only pushes: in tension (p < 0) the symmetric term would pull resin into it.
    const bool wall = P.kind[p.j] == ParticleKind::wall;
    const double c = P.m[p.j] * (wall ? own_wall + std::max(F.p_over_rho2[p.j], 0.0) : own + F.p_over_rho2[p.j]);
    sx += c * p.grad_x;
    sy += c * p.grad_y;
  }
  void end(std::size_t i) {
    F.ax[i] -= correction * sx;
    F.ay[i] -= correction * sy;
  }
};

// Zoned preforms: the resin spreads to eps1/eps2 of its area in a zone of lower porosity, and its
// spacing there is no longer the lattice's whose gradient moment `correction` is (in a 1D strip the rows
// spread along it to 1.25 dx from eps 0.5 to 0.4, where the moment along it is 3.5 % low: the zone's
// pressure gradient read 4.6 % steep). Called right after add_symmetric_pressure_gradient with
// correction 1, while F.ax, F.ay hold only the pressure term: each resin particle's term is multiplied
// by the inverse of its own moment M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij where its support is
// complete (both diagonal entries within 20 % of the lattice's), else by `correction` (at the front).
void correct_pressure_gradient_by_moments(const Particles& particles, const NeighbourLists& lists,
                                          const PairKernels& kernels, double correction, FlowFields& fields);

// Zoned porosity: where a particle's support is complete (as above),
//   -(1/rho_i) [M_i^-T sum_j V_j (p_j - p_i) grad_i W_ij + 2 p_b sum_j V_j grad_i W_ij],
// exact for a linear pressure on any arrangement, plus a repulsion at a fixed ordering pressure p_b;
// elsewhere (the front) the symmetric form times `correction`. The symmetric form's repulsion is
// 2 p_i sum_j V_j grad W: at the absolute pressure, which where the resin spreads from dx to 1.25 dx
// across a porosity step (and must be non-uniform) pushed it with some 250 kPa on the 1D strip: its
// zone gradients were off by +-5 % and swung with each column crossing. With p_b the bulk's Darcy drop
// over a support at the fastest gate (15 kPa there; measured on the strip: 0 lets the gate pressure
// run 8 % high, 100 kPa 4-7 % low, 15-20 kPa keep gradients and gate within 1.6 %), and the density
// diffusion of delta-SPH to damp the noise that the weaker repulsion lets through (without it the
// gradients were off by up to 15 %).
void add_consistent_pressure_gradient(const Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                                      double correction, double ordering_pressure, FlowFields& fields);
}  // namespace lcmsph
