// sum_pairs (sph/pair_sum.hpp): terms run together in one pass give bit for bit what each gives run
// alone, on one thread and on two, so that the WCSPH solver's fused passes change no output. On a
// disordered lattice with walls along one edge (the pressure term's clipped wall pairs), a gate buffer
// particle, velocities and pressures that vary from particle to particle, and both Darcy forms.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <vector>

#include "physics/continuity.hpp"
#include "physics/darcy_drag.hpp"
#include "physics/model_parameters.hpp"
#include "physics/pressure_gradient.hpp"
#include "physics/viscous_stress.hpp"
#include "sph/pair_sum.hpp"
#include "sph_lattice.hpp"

namespace lcmsph {
namespace {

using namespace test_lattice;

// The lattice jiggled by up to 0.1 dx, a bottom row of walls, one buffer particle, and a state with
// tension (negative pressure) and compression.
Lattice disordered_lattice() {
  Lattice L(KernelType::quartic);
  for (std::size_t i = 0; i < L.P.size(); ++i) {
    const double a = static_cast<double>(i);
    L.P.x[i] += 1e-4 * std::sin(1.7 * a);
    L.P.y[i] += 1e-4 * std::cos(2.3 * a);
    L.P.vx[i] = 0.05 * std::sin(0.31 * a);
    L.P.vy[i] = 0.03 * std::cos(0.17 * a);
    L.P.rho[i] = rho0 * (1.0 + 0.002 * std::sin(0.7 * a));
    L.P.p[i] = 2e4 * std::sin(0.05 * a);  // both signs
    if (i < static_cast<std::size_t>(n_side)) L.P.kind[i] = ParticleKind::wall;
  }
  L.P.kind[static_cast<std::size_t>(n_side * n_side - 3)] = ParticleKind::inlet;
  L.prepare();
  for (std::size_t i = 0; i < L.P.size(); ++i) L.F.visc_vx[i] = L.P.vx[i], L.F.visc_vy[i] = L.P.vy[i];
  return L;
}

ModelParameters model_with(DarcyForm form) {
  ModelParameters m;
  m.viscosity = 0.1;
  m.porosity = 0.5;
  m.permeability = 1e-9;
  m.darcy = form;
  return m;
}

struct Rates {
  std::vector<double> drho, ax, ay, phi_xx, phi_xy, phi_yy;
};

Rates rates_of(const FlowFields& F) { return {F.drho, F.ax, F.ay, F.phi_xx, F.phi_xy, F.phi_yy}; }

// The terms one after the other, through their one-term functions.
Rates separately(Lattice L, const ModelParameters& model) {
  continuity(L.P, L.lists, L.pairs, L.F);
  add_symmetric_pressure_gradient(L.P, L.lists, L.pairs, 1.0 / L.moment, L.F);
  strain_rate(L.P, L.lists, L.pairs, L.F);
  prepare_viscous_factors(L.P, L.F);
  add_viscous_force(L.P, L.lists, L.pairs, model.viscosity, L.F);
  add_darcy_drag(L.P, L.lists, L.pairs, model, L.kernel.value(0.0), L.F);
  return rates_of(L.F);
}

// The solver's two passes, inside a parallel region of `threads`.
Rates together(Lattice L, const ModelParameters& model, int threads) {
  const Particles& P = L.P;
  FlowFields& F = L.F;
  const std::vector<std::uint32_t> resin = indices_of(P, ParticleKind::resin);
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] != ParticleKind::resin) set_viscous_factors(P, F, i);
#pragma omp parallel num_threads(threads)
  {
    sum_pairs(resin, L.lists, L.pairs, ContinuityTerm{P, F}, SymmetricPressureTerm{P, F, 1.0 / L.moment},
              StrainRateTerm{P, F});
    sum_pairs(resin, L.lists, L.pairs, ViscousForceTerm{P, F, model.viscosity},
              DarcyDragTerm(P, model, L.kernel.value(0.0), F));
  }
  return rates_of(F);
}

void expect_bitwise_equal(const Rates& a, const Rates& b) {
  const std::vector<std::pair<const std::vector<double>*, const std::vector<double>*>> fields = {
      {&a.drho, &b.drho}, {&a.ax, &b.ax}, {&a.ay, &b.ay}, {&a.phi_xx, &b.phi_xx}, {&a.phi_xy, &b.phi_xy},
      {&a.phi_yy, &b.phi_yy}};
  for (const auto& [x, y] : fields) {
    ASSERT_EQ(x->size(), y->size());
    for (std::size_t i = 0; i < x->size(); ++i) ASSERT_EQ((*x)[i], (*y)[i]) << "particle " << i;
  }
}

TEST(PairSum, TermsTogetherGiveTheBitsOfEachAloneOnAnyThreadCount) {
  for (const DarcyForm form : {DarcyForm::local, DarcyForm::smoothed}) {
    const Lattice L = disordered_lattice();
    const ModelParameters model = model_with(form);
    const Rates alone = separately(L, model);
    // Not vacuous: every term moved the rates of an interior particle.
    const std::size_t centre = static_cast<std::size_t>(n_side * n_side / 2);
    EXPECT_NE(alone.drho[centre], 0.0);
    EXPECT_NE(alone.ax[centre], 0.0);
    EXPECT_NE(alone.phi_xy[centre], 0.0);
    expect_bitwise_equal(alone, together(L, model, 1));
    expect_bitwise_equal(alone, together(L, model, 2));
  }
}

TEST(PairSum, ThePressureTermClipsWallPairsAtZero) {
  // Resin in tension next to a wall in tension: the wall pair contributes nothing (a wall only pushes),
  // so a resin particle's term equals the one with the wall pairs' pressures set to zero.
  Lattice L = disordered_lattice();
  for (std::size_t i = 0; i < L.P.size(); ++i) L.P.p[i] = -1e4;
  L.prepare();
  const std::vector<std::uint32_t> resin = indices_of(L.P, ParticleKind::resin);
  sum_pairs(resin, L.lists, L.pairs, SymmetricPressureTerm{L.P, L.F, 1.0});
  const std::size_t next_to_wall = static_cast<std::size_t>(n_side + n_side / 2);  // second row, middle
  const double ay_clipped = L.F.ay[next_to_wall];
  // The same sum by hand, without the wall pairs.
  double sy = 0.0;
  for (std::uint32_t k = L.lists.offsets[next_to_wall]; k < L.lists.offsets[next_to_wall + 1]; ++k) {
    const std::uint32_t j = L.lists.indices[k];
    if (L.P.kind[j] == ParticleKind::wall) continue;
    sy += L.P.m[j] * (L.F.p_over_rho2[next_to_wall] + L.F.p_over_rho2[j]) * L.pairs.grad_y[k];
  }
  EXPECT_NEAR(ay_clipped, -sy, 1e-12 * std::abs(sy));
  EXPECT_NE(sy, 0.0);
}

}  // namespace
}  // namespace lcmsph
