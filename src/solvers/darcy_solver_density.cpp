// The Darcy-projection solver's density correction (Hu & Adams 2007) and what keeps the resin in front
// of the gates.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "boundary/darcy_ghosts.hpp"
#include "physics/darcy_velocity.hpp"
#include "solvers/darcy_solver.hpp"

namespace lcmsph {

// Density invariance, the second step of Hu & Adams (2007)'s projection: the divergence-free velocity
// keeps the particles' volumes only to the accuracy of the SPH divergence, and nothing in it undoes a
// bunching once it has happened (the new rows at a gate, while the resin is thin, leave slower than the
// buffer brings them, and a bunched region, conducting more, keeps the low gradient that bunched it).
// So after each pressure solve the resin is displaced by d = -k grad phi, with phi from the same
// operator, sum_j g_ij (phi_i - phi_j) = V_i (sigma_i / sigma_0 - 1): the displacement's divergence is
// the particle's excess kernel-sum density sigma_i = sum_j V_j W_ij (over resin, walls, ghosts, buffers)
// relative to the lattice's sigma_0, with phi = 0 at the front and vents and no displacement through
// walls or constant-velocity gates. It is a geometric correction: it does not enter the pressure, which
// stays that of the divergence-free flow (a density source in the pressure equation instead would turn
// a mean density error delta into a gate-pressure error of order delta L / (U dt)).
// The right-hand side of the density correction (see correct_density), from the kernels of the start
// of the step, so that its solve can run beside the pressure's.
void DarcySolver::compute_density_excess() {
  const Particles& P = particles_;
  const std::size_t n = P.size();
  Eigen::VectorXd& excess = density_excess_;
  excess = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(roles_.unknowns));
  const double self = kernel_.value(0.0);
  const double full_ghost_mass = derived_.model.rest_density * derived_.model.spacing * derived_.model.spacing;
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const double vi = P.m[i] / P.rho[i];
    double sigma = vi * self;
    bool at_surface = false;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      // Fillers stand in for missing resin in the pressure solve; here their gap is what is corrected.
      if (P.kind[j] == ParticleKind::air && P.tag[j] == kFillerTag) continue;
      sigma += P.m[j] / P.rho[j] * pair_kernels_.w[k];
      at_surface = at_surface || (P.kind[j] == ParticleKind::air && P.m[j] >= 0.99 * full_ghost_mass && pair_kernels_.w[k] != 0.0);
    }
    // Within a support of the front (an empty node) the ghosts' volumes are the air lattice's cloud-in-
    // cell deposits, which smear the edge over a spacing: sigma there reads low or high by a few per
    // cent depending on where the front is between two nodes, and correcting it would hold the front
    // back. Those rows move only with the interior's displacement. Partly empty nodes inside the resin
    // (where it has thinned) do not exempt a particle: that thinning is what the correction undoes.
    if (!at_surface) excess[roles_.unknown[i]] = vi * (sigma / lattice_density_ - 1.0);
  }
}

void DarcySolver::correct_density() {
  ScopedPhase timer(phase_times_, "density_correction");
  Particles& P = particles_;
  const std::size_t n = P.size();
  if (density_excess_.size() == 0 || density_excess_.norm() == 0.0) return;
  std::vector<double>& phi = scratch_field_;
  phi.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (roles_.unknown[i] >= 0) phi[i] = density_potential_[roles_.unknown[i]];
  corrected_gradients(P, lists_, pair_kernels_, phi, gradient_x_, gradient_y_);
  const double cap = 0.25 * derived_.model.spacing;
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const Tensor2& k = preform_fields_.mobility_tensor[i];
    double dx = -(k.xx * gradient_x_[i] + k.xy * gradient_y_[i]), dy = -(k.xy * gradient_x_[i] + k.yy * gradient_y_[i]);
    remove_push_into_gates({P.x[i], P.y[i]}, dx, dy);
    const double len = std::sqrt(dx * dx + dy * dy);
    if (len > cap) {
      dx *= cap / len;
      dy *= cap / len;
    }
    P.x[i] += dx;
    P.y[i] += dy;
  }
}

// The density correction sees a pressure gate's buffer as fixed (phi = 0 there: the same matrix as the
// pressure), so it would relieve bunched resin at the gate by pushing it back into the buffer; the
// gate is a wall to that correction: the part of a displacement into a gate within a support of it
// is dropped.
void DarcySolver::remove_push_into_gates(Vec2 x, double& dx, double& dy) const {
  const double reach = kernel_.support();
  for (const Opening& gate : mold_.gates()) {
    Vec2 n;
    if (gate.is_circle()) {
      const double r = norm(x - gate.centre);
      if (r - gate.radius > reach || r == 0.0) continue;
      n = (1.0 / r) * (x - gate.centre);
    } else {
      const double depth = dot(x - gate.from, gate.inward_normal), along = dot(x - gate.from, gate.tangent);
      if (depth > reach || along < 0.0 || along > gate.width) continue;
      n = gate.inward_normal;
    }
    const double into = dx * n.x + dy * n.y;
    if (into < 0.0) {
      dx -= into * n.x;
      dy -= into * n.y;
    }
  }
}

// Resin never goes back through a gate: the density correction and the shifting see the buffer of a
// pressure gate as fixed (phi = 0 there), and near the gate they could push resin behind its line, where
// the leak check would remove it. Such a particle is put back on the line (a fraction of a spacing).
void DarcySolver::keep_resin_in_front_of_gates() {
  Particles& P = particles_;
  const double reach = derived_.inlet_layers * derived_.model.spacing;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const Vec2 x{P.x[i], P.y[i]};
    const int g = mold_.gate_region(x, reach);
    if (g < 0) continue;
    const Opening& gate = mold_.gates()[static_cast<std::size_t>(g)];
    const double depth = gate_depth(gate, x) + 0.01 * derived_.model.spacing;  // behind the line, > 0
    const Vec2 back = x + depth * gate_inward_normal(gate, x);
    P.x[i] = back.x;
    P.y[i] = back.y;
  }
}

}  // namespace lcmsph
