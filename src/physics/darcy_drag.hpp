#pragma once
#include <algorithm>

#include "physics/flow_fields.hpp"
#include "physics/model_parameters.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/pair_sum.hpp"

namespace lcmsph {
// Third term of eq. (10) in the interstitial form of docs/model.md: the Darcy drag -(eps mu / (K rho_i)) v.
// local:    evaluated at the particle, -(eps mu/(K rho_i)) v_i (the default: exact for a homogeneous
//           preform, no neighbour loop, and it will not smear the drag across zones of different K).
// smoothed: the paper's kernel-smoothed velocity sum_j V_j v_j W_ij, Shepard-normalised over resin
//           particles only so that it does not fall by half at the front or next to walls
//           (docs/numerics.md); weights clipped at zero against the quartic's negative tail.
void add_darcy_drag(const Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                    const ModelParameters& model, double self_weight, FlowFields& fields);

// The same as a term of sum_pairs (sph/pair_sum.hpp), for resin: it adds to fields.ax, ay. The local
// form reads no pair and rides along a pass that runs anyway. self_weight: W(0).
struct DarcyDragTerm {
  const Particles& P;
  FlowFields& F;
  double coefficient = 0.0;  // eps mu / K of one isotropic preform (fields.resistance otherwise)
  bool smoothed = false;
  double self_weight = 0.0;
  double sum_w = 0.0, sum_vx = 0.0, sum_vy = 0.0;

  DarcyDragTerm(const Particles& particles, const ModelParameters& model, double w0, FlowFields& fields)
      : P(particles), F(fields), coefficient(model.darcy_coefficient()), smoothed(model.darcy == DarcyForm::smoothed),
        self_weight(w0) {}

  void begin(std::size_t i) {
    if (!smoothed) return;
    const double self = P.m[i] / P.rho[i] * self_weight;
    sum_w = self;
    sum_vx = self * P.vx[i];
    sum_vy = self * P.vy[i];
  }
  void add(const NeighbourPair& p) {
    if (!smoothed || P.kind[p.j] != ParticleKind::resin) return;
    const double wv = P.m[p.j] / P.rho[p.j] * std::max(0.0, p.w);
    sum_w += wv;
    sum_vx += wv * P.vx[p.j];
    sum_vy += wv * P.vy[p.j];
  }
  void end(std::size_t i) {
    // sum_w >= the self weight W(0) V_i > 0
    const double vx = smoothed ? sum_vx / sum_w : P.vx[i], vy = smoothed ? sum_vy / sum_w : P.vy[i];
    if (F.porous()) {  // -(eps mu K^-1 v) / rho*: scaled to the intrinsic density with the other terms
      const Tensor2& R = F.resistance[i];
      F.ax[i] -= (R.xx * vx + R.xy * vy) / P.rho[i];
      F.ay[i] -= (R.xy * vx + R.yy * vy) / P.rho[i];
      return;
    }
    const double rate = coefficient / P.rho[i];
    F.ax[i] -= rate * vx;
    F.ay[i] -= rate * vy;
  }
};
}  // namespace lcmsph
