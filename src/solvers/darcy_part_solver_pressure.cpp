// The 3D part's Darcy solver's pressure solve (darcy_part_solver.hpp): who is an unknown this step, what
// the others hold (the gates' buffers, the front continued, the walls' and vents' images), the solve
// from the last step's pressures, and the gates' pressures and fluxes from it.
#include <algorithm>
#include <cmath>

#include "solvers/darcy_part_solver.hpp"
#include "solvers/darcy_solution.hpp"

namespace lcmsph {

namespace {

// The reach, in spacings, of the pairs the AMG preconditioner is built from: the offsets (1,0,0),
// (1,1,0), (1,1,1) and (2,0,0), as 2.1 keeps (1,0), (1,1) and (2,0) in 2D.
constexpr double kPreconditionerReach = 2.1;

}  // namespace

// The buffer node i's pressure above its gate's: the field continued behind the gate's surface with
// the gate's normal gradient G = Q / (A k_n), linearly behind a face, as 1/r inside a port.
double DarcyPartSolver::continuation(std::size_t gate, std::size_t i) const {
  const PartOpening& o = openings_.all()[gate];
  const double k_n = region_mobility_along(conductivity_, conductivity_.region[i], inward_[i]);
  const double G = std::max(gate_flux_[gate], 0.0) / (o.area * k_n);
  const double s = depth_[i];
  if (!o.place.is_port()) return s * G;
  const double r0 = o.place.radius, r = std::max(r0 - s, 0.25 * r0);
  return G * r0 * (r0 / r - 1.0);
}

// grad p behind a node of the front: the mean of its filled nearest nodes' (its own least squares reach
// the dry nodes ahead and read the gradient a third of what it is).
Vec3 DarcyPartSolver::upstream_gradient(std::size_t i) const {
  Vec3 sum{};
  int count = 0;
  for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
    const std::uint32_t j = lists_.indices[k];
    if (!filled_[j] || offset_squared(i, j) > 3) continue;
    sum = sum + pressure_gradient_[j];
    ++count;
  }
  return count > 0 ? (1.0 / count) * sum : pressure_gradient_[i];
}

// The known pressures of the dry nodes within the filled nodes' support: the field continued linearly
// across the front, from the nearest node of the front holding resin (its isobar p_c (f - 1/2) dx ahead
// of its centre along the flow, with the gradient behind it). At p_c, the dry nodes two and three
// spacings ahead stood for an isobar nearer than the front: a duct's gate pressure swung by 3 % as each
// layer filled.
void DarcyPartSolver::continue_front_pressures() {
  const Particles& P = particles_;
  const std::size_t n = P.size();
  std::vector<Vec3> gradient(n);
  for (std::size_t i = 0; i < n; ++i)
    if (dry(i) && fill_[i] > 0.0) gradient[i] = upstream_gradient(i);
  auto front_value = [&](std::size_t m) { return front_pressure_ + (fill_[m] - 0.5) * dx_ * norm(gradient[m]); };
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (!dry(i)) continue;
    if (fill_[i] > 0.0) {
      roles_.offset[i] = front_value(i);
      continue;
    }
    int nearest = -1, nearest_d2 = 1 << 30;
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      if (!dry(j) || !(fill_[j] > 0.0)) continue;
      const int d2 = offset_squared(i, j);
      if (d2 < nearest_d2) {
        nearest = static_cast<int>(j);
        nearest_d2 = d2;
      }
    }
    roles_.offset[i] = front_pressure_;
    if (nearest < 0) continue;
    const auto m = static_cast<std::size_t>(nearest);
    const Vec3 r{P.x[i] - P.x[m], P.y[i] - P.y[m], P.z[i] - P.z[m]};
    roles_.offset[i] = front_value(m) + dot(gradient[m], r);
  }
}

// Unknowns in storage order: the filled nodes and the walls next to them or to a gate buffer; then one
// per open velocity gate (its flux the source). Known: the nodes not yet full at p_c, continued from
// inside the front node's cell as in 2D (darcy_cv_solver_pressure.cpp); a pressure gate's buffer; the
// vents' ambient nodes.
void DarcyPartSolver::assign_roles() {
  const Particles& P = particles_;
  const std::size_t n = P.size();
  roles_.unknown.assign(n, kKnown);
  roles_.offset.assign(n, 0.0);
  roles_.storage.clear();
  auto touches_wet = [&](std::size_t i) {
    for (std::uint32_t k = lists_.offsets[i]; k < lists_.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      if (filled_[j] || P.kind[j] == ParticleKind::inlet) return true;
    }
    return false;
  };
  std::size_t u = 0;
  // A wall is the preform mirrored: it takes part where its image across the surface is resin, and
  // holds its image's pressure where that is not full yet, the flux it takes going to its image's fill
  // (a wall ahead of the front taking part conducted the resin past the front to the dry nodes beyond
  // it).
  dry_wall_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (wall_mirror_[i] >= 0) dry_wall_[i] = !filled_[static_cast<std::size_t>(wall_mirror_[i])];
  // A wall whose image holds resin is tied to it (its pressure the image's: no flux across the surface);
  // one with no image on the lattice (beside an edge or a corner) is an unknown of its own where it
  // touches the resin, as in 2D. Each its own unknown, the walls made the pressure system of a thin
  // shell, two walls to a cavity node, take 28 AMG iterations instead of 14.
  for (std::size_t i = 0; i < n; ++i)
    if (filled_[i] || (P.kind[i] == ParticleKind::wall && wall_mirror_[i] < 0 && touches_wet(i)))
      roles_.unknown[i] = static_cast<int>(u++);
  for (std::size_t i = 0; i < n; ++i)
    if (wall_mirror_[i] >= 0 && !dry_wall_[i]) roles_.unknown[i] = roles_.unknown[static_cast<std::size_t>(wall_mirror_[i])];
  roles_.source.assign(u, 0.0);
  // A closed gate's columns are tied with no flux: they take none and give none.
  for (std::size_t g = 0; g < gate_specs_.size(); ++g)
    if (gate_specs_[g].drive == GateDrive::velocity)
      gate_flux_[g] = gate_state_[g].open ? eps_ * gate_state_[g].value * openings_.all()[g].area : 0.0;
  column_unknown_.resize(column_gate_.size());
  for (std::size_t k = 0; k < column_gate_.size(); ++k) {
    column_unknown_[k] = static_cast<int>(u++);
    roles_.source.push_back(gate_flux_[column_gate_[k]] / static_cast<double>(gate_columns_[column_gate_[k]]));
  }
  roles_.unknowns = u;
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] == ParticleKind::inlet) {
      const auto g = static_cast<std::size_t>(P.tag[i]);
      const std::int32_t column = column_of_[i];
      roles_.unknown[i] = column >= 0 ? column_unknown_[static_cast<std::size_t>(column)] : kKnown;
      roles_.offset[i] = (column >= 0 ? 0.0 : gate_state_[g].value) + continuation(g, i);
    }
  }
  continue_front_pressures();
  for (std::size_t i = 0; i < n; ++i)
    if (dry_wall_[i]) roles_.offset[i] = roles_.offset[static_cast<std::size_t>(wall_mirror_[i])];
  for (const VentMirror& v : vent_mirrors_)
    if (filled_[v.mirror]) roles_.offset[v.ambient] = -v.ratio * P.p[v.mirror];
}

void DarcyPartSolver::solve_pressure() {
  Particles& P = particles_;
  const std::size_t n = P.size();
  {
    ScopedPhase timer(phase_times_, "assembly");
    system_.prepare(P, lists_, conductance_, roles_, Vec2{0.0, 0.0}, rhs_, kPreconditionerReach * dx_);
  }
  ScopedPhase timer(phase_times_, "pressure_solve");
  solution_.resize(static_cast<Eigen::Index>(roles_.unknowns));
  unknown_id_.assign(roles_.unknowns, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const int u = roles_.unknown[i];
    if (u < 0 || P.kind[i] == ParticleKind::inlet || unknown_id_[static_cast<std::size_t>(u)] >= 0) continue;
    solution_[u] = P.p[i];
    unknown_id_[static_cast<std::size_t>(u)] = static_cast<int>(i);  // its first particle's: a tied wall's
  }
  for (std::size_t k = 0; k < column_unknown_.size(); ++k) {
    const int u = column_unknown_[k];
    solution_[u] = column_pressure_[k];
    unknown_id_[static_cast<std::size_t>(u)] = static_cast<int>(n + k);
  }
  last_solve_ = linear_->solve_continued(system_, rhs_, solution_, unknown_id_, static_cast<int>(n + column_unknown_.size()));
  ++solves_;
  iterations_ += last_solve_.iterations;
  if (!last_solve_.converged) failure_ = unconverged_solve_message(last_solve_, time_);
  for (std::size_t i = 0; i < n; ++i) {
    const int u = roles_.unknown[i];
    P.p[i] = (u >= 0 ? solution_[u] : 0.0) + roles_.offset[i];
  }
  const std::vector<double> flux = flux_from_kind(P, lists_, conductance_, Vec2{0.0, 0.0}, ParticleKind::inlet,
                                                  gate_specs_.size());
  // A gate's pressure: its columns' mean (each of the same share of its area), or the imposed one.
  std::vector<double> sum(gate_specs_.size(), 0.0);
  for (std::size_t k = 0; k < column_unknown_.size(); ++k) {
    column_pressure_[k] = solution_[column_unknown_[k]];
    sum[column_gate_[k]] += column_pressure_[k];
  }
  for (std::size_t g = 0; g < gate_specs_.size(); ++g) {
    if (gate_columns_[g] > 0) {
      gate_pressure_[g] = sum[g] / static_cast<double>(gate_columns_[g]);
    } else {
      gate_pressure_[g] = gate_state_[g].value;
      gate_flux_[g] = flux[g];
    }
  }
}

}  // namespace lcmsph
