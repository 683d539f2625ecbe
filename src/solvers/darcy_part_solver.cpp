// The 3D part's Darcy solver (darcy_part_solver.hpp): its particles on the lattice, its operator, its
// step and what it reports.
#include "solvers/darcy_part_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "physics/capillary_csf.hpp"
#include "solvers/derived_parameters.hpp"

namespace lcmsph {

namespace {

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
  const std::size_t n = particles_.size();
  filled_.assign(n, 0);
  inflow_.assign(n, 0.0);
  pressure_gradient_.assign(n, Vec3{});
  vent_records_.resize(c.vents.size());
  for (const SensorSpec& sensor : c.sensors) {
    const std::optional<std::uint32_t> node = cavity_node_near(sensor.at_3d);
    if (!node)
      throw PartError(fmt::format("sensor.{}.at", sensor.name),
                      fmt::format("{} lies outside the part: no node of its cavity within a spacing",
                                  in_unit(sensor.at_3d, c.mold.unit)));
    sensor_nodes_.push_back(*node);
  }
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
  find_vent_mirrors();
}

// A closed vent's ambient nodes are walls from the next step on (each tied to its image across the
// vent's surface, as every wall): the operator is built again, the fill kept.
void DarcyPartSolver::close_vent(std::size_t vent) {
  Particles& P = particles_;
  if (!vent_records_.at(vent).open()) return;
  vent_records_[vent].closed_at = time_;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (ambient(i) && static_cast<std::size_t>(P.tag[i]) == vent) {
      P.kind[i] = ParticleKind::wall;
      P.tag[i] = kWallTag;
    }
  build_operator();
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

std::optional<std::uint32_t> DarcyPartSolver::cavity_node_near(Vec3 p) const {
  LatticeIndex c;
  for (int a = 0; a < 3; ++a) c[a] = static_cast<int>(std::floor((p[a] - part_.lattice.origin[a]) / dx_));
  auto by_kji = [](const LatticeIndex& a, const LatticeIndex& b) { return std::tie(a[2], a[1], a[0]) < std::tie(b[2], b[1], b[0]); };
  std::optional<std::uint32_t> best;
  double best_distance = 0.0;
  for (int dk = -1; dk <= 1; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const LatticeIndex n{c[0] + di, c[1] + dj, c[2] + dk};
        const auto found = std::lower_bound(nodes_.begin(), nodes_.end(), n, by_kji);
        if (found == nodes_.end() || *found != n) continue;
        const auto i = static_cast<std::uint32_t>(found - nodes_.begin());
        if (!cavity(i)) continue;
        const double d = norm(part_.lattice.node(n) - p);
        if (!best || d < best_distance) {
          best = i;
          best_distance = d;
        }
      }
  return best;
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
