// The 3D part's Darcy solver (darcy_part_solver.hpp): its particles on the lattice, its operator, and
// the pressure solve of each step.
#include "solvers/darcy_part_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <map>
#include <unordered_map>

#include <fmt/format.h>

#include "geometry/triangle_queries.hpp"
#include "physics/capillary_csf.hpp"
#include "solvers/darcy_solution.hpp"
#include "solvers/derived_parameters.hpp"

namespace lcmsph {

namespace {

// The reach, in spacings, of the pairs the AMG preconditioner is built from: the offsets (1,0,0),
// (1,1,0), (1,1,1) and (2,0,0), as 2.1 keeps (1,0), (1,1) and (2,0) in 2D.
constexpr double kPreconditionerReach = 2.1;

std::optional<Tensor3> part_tensor(const PreformProperties& p, double viscosity) {
  if (p.isotropic() && p.permeability_3 == p.permeability) return std::nullopt;
  return principal_tensor(p.permeability / viscosity, p.permeability_2 / viscosity, p.permeability_3 / viscosity,
                          p.axis_1, p.axis_2);
}

}  // namespace

DarcyPartSolver::DarcyPartSolver(const Case& c) : DarcyPartSolver(c, seed_part(c.mold, c.sph.spacing)) {}

DarcyPartSolver::DarcyPartSolver(const Case& c, SeededPart part)
    : part_(std::move(part)),
      openings_(part_.surface, c.gates, c.vents, c.mold.unit, c.sph.spacing),
      gate_specs_(c.gates),
      dx_(c.sph.spacing),
      eps_(c.preform.porosity),
      front_pressure_(case_capillary_pressure(c)),
      courant_(c.darcy.courant),
      end_time_(c.simulation.end_time),
      max_time_step_(c.darcy.max_time_step),
      kernel_(c.sph.kernel, c.sph.smoothing_ratio * c.sph.spacing, 3) {
  const double viscosity = c.resin.viscosity;
  rest_density_ = c.resin.density;
  conductivity_.mobility = {c.preform.permeability / viscosity};
  conductivity_.directional = {std::nullopt};
  mobility_tensor_ = conductivity_.mobility[0] * Tensor3::Identity();
  if (const std::optional<Tensor3> k = part_tensor(c.preform, viscosity)) {
    mobility_tensor_ = *k;
    conductivity_.directional[0] = calibrate_directional_mobility_3d(kernel_, dx_, *k);
    if (!conductivity_.directional[0])
      throw PartError("preform.permeability",
                      "an anisotropy too strong for the kernel's directions on the lattice: no positive pair "
                      "conductances reproduce it");
  }
  cavity_volume_ = part_.seeded_volume();
  seed(seed_part_boundary(part_, openings_, wall_layers(c.sph)));
  cavity_volume_ = static_cast<double>(std::count_if(particles_.tag.begin(), particles_.tag.end(),
                                                     [](std::int32_t t) { return t == kCavityTag; })) *
                   dx_ * dx_ * dx_;
  scheduled_gates_ = !gates_are_constant(c.gates);
  for (const GateSpec& g : c.gates)
    if (g.drive == GateDrive::velocity) max_gate_velocity_ = std::max(max_gate_velocity_, g.velocity);
  gate_pressure_.assign(c.gates.size(), 0.0);
  gate_flux_.assign(c.gates.size(), 0.0);
  set_gates(initial_gate_states(c.gates));
  build_gate_columns();
  build_operator();
  linear_ = make_linear_solver(c.darcy.linear_solver, c.darcy.tolerance, particles_.size());
}

// Cavity nodes (air until resin reaches them), walls, gate buffers and vents' ambient nodes, each on its
// lattice node, stored by k, then j, then i: the neighbour lists come out sorted, and the unknowns,
// numbered in storage order, give a banded matrix.
void DarcyPartSolver::seed(const std::vector<BoundaryNode>& boundary) {
  const std::size_t gates = openings_.gates();
  std::vector<LatticeIndex> nodes = part_.nodes;
  std::vector<ParticleKind> kind(nodes.size(), ParticleKind::air);
  std::vector<std::int32_t> tag(nodes.size(), kCavityTag);
  std::vector<float> depth(nodes.size(), 0.0f);
  std::vector<Vec3> inward(nodes.size());
  for (const BoundaryNode& b : boundary) {
    nodes.push_back(b.node);
    depth.push_back(static_cast<float>(b.depth));
    inward.push_back(b.inward);
    if (b.opening < 0) {
      kind.push_back(ParticleKind::wall);
      tag.push_back(kWallTag);
    } else if (static_cast<std::size_t>(b.opening) < gates) {
      kind.push_back(ParticleKind::inlet);
      tag.push_back(b.opening);
    } else {
      kind.push_back(ParticleKind::air);
      tag.push_back(static_cast<std::int32_t>(b.opening - static_cast<std::int32_t>(gates)));
    }
  }
  std::vector<std::uint32_t> order(nodes.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&nodes](std::uint32_t a, std::uint32_t b) {
    const LatticeIndex &p = nodes[a], &q = nodes[b];
    return std::tie(p[2], p[1], p[0]) < std::tie(q[2], q[1], q[0]);
  });
  for (std::uint32_t i : order) {
    // A cavity node's mass is its resin's, rho0 f dx^3 (step()); the others' that of a full node.
    const double mass = tag[i] == kCavityTag ? 0.0 : rest_density_ * dx_ * dx_ * dx_;
    particles_.push_back(part_.lattice.node(nodes[i]), Vec3{}, rest_density_, mass, kind[i], tag[i]);
    nodes_.push_back(nodes[i]);
    depth_.push_back(depth[i]);
    inward_.push_back(inward[i]);
  }
  fill_.assign(particles_.size(), 0.0);
}

void DarcyPartSolver::build_operator() {
  const Particles& P = particles_;
  const std::size_t n = P.size();
  NeighbourSearchOptions options;
  options.radius = kernel_.support() / dx_;
  options.group.resize(n);
  options.wants_list.resize(n);
  conductivity_.region.assign(n, 0);
  conductivity_.is_wall.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    options.group[i] = conductivity_.is_wall[i] = P.kind[i] == ParticleKind::wall;
    options.wants_list[i] = ambient(i) ? 0 : 1;
  }
  lists_ = lattice_neighbours(nodes_, options);
  conductance_ = part_pair_conductances(nodes_, lists_, kernel_, dx_, conductivity_);
  cut_pairs_outside_gates();
  drop_pairs_without_conductance(lists_, conductance_);
  filled_.assign(n, 0);
  inflow_.assign(n, 0.0);
  pressure_gradient_.assign(n, Vec3{});
  find_vent_mirrors();
}

// A gate's buffer feeds the part through its opening only: a pair from a buffer node to a cavity node
// or a wall (tied to its image inside) that crosses the part's surface beside the opening is cut (both
// ways), as the 2D gates cut theirs
// (boundary/darcy_gates). The crossing is where the pair meets the buffer node's tangent plane of the
// surface; the opening there is the one PartOpenings::at gives its nearest surface point. Left, a
// gate of case 1 extruded fed the nodes beyond its ends, a wider gate: its pressure 5 % low.
void DarcyPartSolver::cut_pairs_outside_gates() {
  const Particles& P = particles_;
  const SurfaceMesh& mesh = part_.surface;
  const TriangleBins bins(mesh, 2.0 * kernel_.support());
  auto outside = [&](std::size_t b, std::size_t j) {
    const auto gate = static_cast<std::size_t>(P.tag[b]);
    if (openings_.all()[gate].place.is_port()) return false;
    const Vec3 xb{P.x[b], P.y[b], P.z[b]}, xj{P.x[j], P.y[j], P.z[j]};
    const double along = dot(xj - xb, inward_[b]);
    if (!(along > 0.0)) return true;
    const Vec3 q = xb + (depth_[b] / along) * (xj - xb);
    const NearestSurfacePoint foot = nearest_surface_point(mesh, bins, q, 2.0 * kernel_.support());
    return foot.triangle < 0 ||
           openings_.at(foot.point, static_cast<std::uint32_t>(foot.triangle)) != static_cast<int>(gate);
  };
  for (std::size_t b = 0; b < P.size(); ++b) {
    if (P.kind[b] != ParticleKind::inlet) continue;
    for (std::uint32_t k = lists_.offsets[b]; k < lists_.offsets[b + 1]; ++k) {
      const std::uint32_t j = lists_.indices[k];
      const bool target = cavity(j) || P.kind[j] == ParticleKind::wall;  // a wall stands for its image
      if (!target || conductance_[k] == 0.0f || !outside(b, j)) continue;
      conductance_[k] = 0.0f;
      for (std::uint32_t r = lists_.offsets[j]; r < lists_.offsets[j + 1]; ++r)
        if (lists_.indices[r] == b) conductance_[r] = 0.0f;
    }
  }
}

// Each ambient node's and wall's mirror image across the surface, on the lattice (see assign_roles): a
// wall's only across a face, its foot inside a triangle (where it lies beside an edge or a corner, the
// node across is no reflection of it: tied to it, the walls round a duct's gate end carried the gate's
// resin past the cut pairs, its pressure 22 % low).
void DarcyPartSolver::find_vent_mirrors() {
  const Particles& P = particles_;
  const SurfaceMesh& mesh = part_.surface;
  const TriangleBins bins(mesh, 2.0 * kernel_.support());
  auto across_a_face = [&](Vec3 foot, Vec3 inward) {
    const NearestSurfacePoint q = nearest_surface_point(mesh, bins, foot, 0.01 * dx_);
    if (q.triangle < 0) return false;
    const auto& t = mesh.triangles[static_cast<std::size_t>(q.triangle)];
    const Vec3 n = cross(mesh.vertices[t[1]] - mesh.vertices[t[0]], mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    return std::abs(dot(n, inward)) >= 0.999 * norm(n);
  };
  std::unordered_map<std::int64_t, std::uint32_t> cavity_node;
  auto key = [](const LatticeIndex& n) {
    return (static_cast<std::int64_t>(n[2]) * (1 << 21) + n[1]) * (1 << 21) + n[0];
  };
  for (std::size_t i = 0; i < P.size(); ++i)
    if (cavity(i)) cavity_node.emplace(key(nodes_[i]), static_cast<std::uint32_t>(i));
  vent_mirrors_.clear();
  wall_mirror_.assign(P.size(), -1);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool wall = P.kind[i] == ParticleKind::wall;
    if (!(ambient(i) || wall) || !(depth_[i] > 0.0f)) continue;
    const Vec3 x{P.x[i], P.y[i], P.z[i]};
    const Vec3 foot = x + static_cast<double>(depth_[i]) * inward_[i];
    const Vec3 image = x + (2.0 * depth_[i]) * inward_[i];
    LatticeIndex m;
    for (int a = 0; a < 3; ++a) m[a] = static_cast<int>(std::floor((image[a] - part_.lattice.origin[a]) / dx_));
    const auto found = cavity_node.find(key(m));
    if (found == cavity_node.end()) continue;
    const std::uint32_t r = found->second;
    if (wall) {
      if (across_a_face(foot, inward_[i])) wall_mirror_[i] = static_cast<std::int32_t>(r);
      continue;
    }
    const double mirror_depth = dot(Vec3{P.x[r], P.y[r], P.z[r]} - foot, inward_[i]);
    if (!(mirror_depth > 0.0)) continue;
    vent_mirrors_.push_back({static_cast<std::uint32_t>(i), r, depth_[i] / mirror_depth});
  }
}

void DarcyPartSolver::set_gates(const std::vector<GateState>& states) {
  gate_state_ = states;
  gate_state_.resize(gate_specs_.size());
}

double DarcyPartSolver::resin_volume() const {
  double volume = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (cavity(i)) volume += fill_[i];
  return volume * dx_ * dx_ * dx_;
}

bool DarcyPartSolver::wet(std::size_t i) const {
  const int u = roles_.unknown[i];
  return filled_[i] || particles_.kind[i] == ParticleKind::inlet || (particles_.kind[i] == ParticleKind::wall && u >= 0);
}

void DarcyPartSolver::step() {
  {
    ScopedPhase timer(phase_times_, "roles");
    assign_roles();
  }
  solve_pressure();
  fill_front();
  {
    ScopedPhase timer(phase_times_, "velocity");
    darcy_velocities_from_pressure();
  }
  time_ += dt_;
  ++steps_;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (cavity(i)) {
      particles_.kind[i] = fill_[i] > 0.0 ? ParticleKind::resin : ParticleKind::air;
      particles_.m[i] = rest_density_ * fill_[i] * dx_ * dx_ * dx_;
    }
}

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
// spacings ahead stood for an isobar nearer than the front: a duct's gate pressure 1.3 % low on average
// and swinging by 2 % as each layer filled.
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
  // it, and the field's isobar sat 0.3 dx behind the front: a duct's gate pressure 3.7 % low at a
  // quarter full).
  dry_wall_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (wall_mirror_[i] >= 0) dry_wall_[i] = !filled_[static_cast<std::size_t>(wall_mirror_[i])];
  // A wall whose image holds resin is tied to it (its pressure the image's: no flux across the surface);
  // one with no image on the lattice (beside an edge or a corner) is an unknown of its own where it
  // touches the resin, as in 2D. Each its own unknown, the walls made the pressure system of a thin
  // shell, two walls to a cavity node, take 28 AMG iterations instead of 8.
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

// A velocity gate's buffer in columns, each one unknown pressure fed its share of the gate's flux, as
// the 2D gates' (boundary/darcy_gates): the paper's gate drives the resin at a uniform velocity U over
// its surface (one pressure over the whole gate put the flux at its ends: case 1 extruded, a gate
// pressure 3 % below the 2D one). A column is the buffer nodes whose feet on the surface lie in one
// lattice cell. A port is one column: its resin is a reservoir at one pressure, the pump setting the
// rate.
void DarcyPartSolver::build_gate_columns() {
  const Particles& P = particles_;
  std::map<std::array<int, 4>, std::int32_t> column_at;
  column_of_.assign(P.size(), -1);
  gate_columns_.assign(gate_specs_.size(), 0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::inlet) continue;
    const auto g = static_cast<std::size_t>(P.tag[i]);
    if (gate_specs_[g].drive != GateDrive::velocity) continue;
    std::array<int, 4> key{static_cast<int>(g), 0, 0, 0};
    if (!openings_.all()[g].place.is_port()) {
      const Vec3 foot = Vec3{P.x[i], P.y[i], P.z[i]} + static_cast<double>(depth_[i]) * inward_[i];
      for (int a = 0; a < 3; ++a) key[static_cast<std::size_t>(a) + 1] = static_cast<int>(std::floor((foot[a] - part_.lattice.origin[a]) / dx_));
    }
    const auto [at, added] = column_at.emplace(key, static_cast<std::int32_t>(column_gate_.size()));
    if (added) {
      column_gate_.push_back(static_cast<std::uint32_t>(g));
      ++gate_columns_[g];
    }
    column_of_[i] = at->second;
  }
  column_pressure_.assign(column_gate_.size(), 0.0);
}

PartDiagnostics DarcyPartSolver::diagnostics() const {
  const Particles& P = particles_;
  PartDiagnostics d;
  d.time = time_;
  d.filled_fraction = filled_fraction();
  d.gate_pressures = gate_pressure_;
  d.gate_flow_rates = gate_flux_;
  d.injected_volume = injected_volume_;
  d.vented_volume = vented_volume_;
  d.resin_volume = resin_volume();
  d.total_particles = P.size();
  d.steps = steps_;
  d.rest_density = rest_density_;
  const double nan = std::nan("");
  d.front_min = {nan, nan, nan};
  d.front_max = {nan, nan, nan};
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!cavity(i) || fill_[i] <= 0.0) continue;
    ++d.resin_particles;
    d.max_speed = std::max(d.max_speed, std::sqrt(P.vx[i] * P.vx[i] + P.vy[i] * P.vy[i] + P.vz[i] * P.vz[i]));
    const Vec3 x{P.x[i], P.y[i], P.z[i]};
    for (int a = 0; a < 3; ++a) {
      d.front_min[a] = std::isnan(d.front_min[a]) ? x[a] - 0.5 * dx_ : std::min(d.front_min[a], x[a] - 0.5 * dx_);
      d.front_max[a] = std::isnan(d.front_max[a]) ? x[a] + 0.5 * dx_ : std::max(d.front_max[a], x[a] + 0.5 * dx_);
    }
  }
  return d;
}

std::string DarcyPartSolver::check_health() const {
  if (!failure_.empty()) return failure_;
  const Particles& P = particles_;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (!std::isfinite(P.p[i]) || !std::isfinite(fill_[i]))
      return fmt::format("non-finite pressure or fill at ({:.4g}, {:.4g}, {:.4g}) m, t = {:.6g} s", P.x[i], P.y[i],
                         P.z[i], time_);
  return {};
}

}  // namespace lcmsph
