#include "boundary/darcy_gates.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lcmsph {

namespace {

constexpr double kUnmeasured = -1.0;       // a pressure gate's gradient before its first solve
constexpr double kGradientRelaxation = 0.5;  // of the difference to the measured gradient, per step

// Rings of a hole gate at radii r0 - (l + 1/2) dx that stay clear of the centre.
int circle_layers(double radius, double dx, int layers) {
  const int fit = static_cast<int>(std::ceil(radius / dx - 0.75));
  return std::clamp(fit, 1, layers);
}

}  // namespace

DarcyGates::DarcyGates(const std::vector<Opening>& gates, const std::vector<GateSpec>& specs,
                       const Lattice& lattice, int layers, const std::vector<GatePreform>& preform,
                       double capillary_pressure)
    : gates_(gates), specs_(specs), preform_(preform), pressure_gradient_(gates.size(), kUnmeasured),
      dx_(lattice.spacing) {
  for (const GateSpec& spec : specs_) state_.push_back({true, spec.drive == GateDrive::velocity ? spec.velocity : spec.pressure});
  for (std::size_t g = 0; g < gates_.size(); ++g) {
    const double porosity = preform_[g].porosity, mobility = preform_[g].mobility;
    const Opening& o = gates_[g];
    const GateSpec& spec = specs_[g];
    std::vector<GateColumn> cols;
    if (o.is_circle()) {
      const int n = std::max(8, static_cast<int>(std::lround(2.0 * std::numbers::pi * o.radius / dx_)));
      for (int k = 0; k < n; ++k) {
        const double angle = 2.0 * std::numbers::pi * (k + 0.5) / n;
        const Vec2 u{std::cos(angle), std::sin(angle)};
        cols.push_back({g, o.centre + o.radius * u, u, 2.0 * std::numbers::pi * o.radius / n, 0.0, 0.0, 0.0});
      }
      layers_.push_back(circle_layers(o.radius, dx_, layers));
    } else {
      const GateRow row = gate_row(o, lattice);
      for (const Vec2& q : row.points) cols.push_back({g, q, o.inward_normal, row.row_spacing, 0.0, 0.0, 0.0});
      layers_.push_back(layers);
    }
    for (GateColumn& c : cols) {
      if (spec.drive == GateDrive::velocity) {
        c.velocity = spec.velocity;
        c.flux = porosity * spec.velocity * c.width;
      } else {
        // First estimate: the front one spacing from the gate (1D Darcy flow), refined by the solve.
        c.pressure = spec.pressure;
        c.flux = mobility * std::max(spec.pressure - capillary_pressure, 0.0) / dx_ * c.width;
        c.velocity = c.flux / (porosity * c.width);
      }
      columns_.push_back(c);
    }
  }
}

void DarcyGates::set_state(std::size_t gate, const GateState& state) {
  state_[gate] = state;
  for (GateColumn& c : columns_) {
    if (c.gate != gate) continue;
    if (specs_[gate].drive == GateDrive::pressure && state.open) {
      c.pressure = state.value;  // flux and velocity follow from the solve
    } else if (specs_[gate].drive == GateDrive::velocity) {
      c.velocity = state.open ? state.value : 0.0;
      c.flux = preform_[gate].porosity * c.velocity * c.width;
    } else {  // a closed pressure gate: no flux
      c.velocity = 0.0;
      c.flux = 0.0;
    }
  }
}

double DarcyGates::depth(std::size_t column, Vec2 x) const {
  const GateColumn& c = columns_[column];
  const Opening& o = gates_[c.gate];
  if (o.is_circle()) return o.radius - norm(x - o.centre);
  return -dot(x - c.base, c.normal);
}

double DarcyGates::continuation_depth(std::size_t column, Vec2 x) const {
  const GateColumn& c = columns_[column];
  const Opening& o = gates_[c.gate];
  if (!o.is_circle()) return -dot(x - c.base, c.normal);
  const double r = std::max(norm(x - o.centre), 0.1 * o.radius);
  return o.radius * std::log(o.radius / r);
}

void DarcyGates::cut_pairs_outside_gates(const Particles& P, const NeighbourLists& lists,
                                         PairConductances& g) const {
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static, 256)
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = lists.offsets[i]; k < lists.offsets[i + 1]; ++k) {
      const std::uint32_t j = lists.indices[k];
      const bool i_buffer = P.kind[i] == ParticleKind::inlet, j_buffer = P.kind[j] == ParticleKind::inlet;
      if (i_buffer == j_buffer || g[k] == 0.0) continue;
      const std::size_t b = i_buffer ? i : j, o = i_buffer ? j : i;
      const Opening& gate = gates_[columns_[static_cast<std::size_t>(P.tag[b])].gate];
      if (gate.is_circle()) continue;
      const Vec2 xb{P.x[b], P.y[b]}, xo{P.x[o], P.y[o]};
      const double behind = -dot(xb - gate.from, gate.inward_normal);  // buffer's depth behind the line
      const double inside = dot(xo - gate.from, gate.inward_normal);   // the other's depth in front
      // Where the segment from b to o crosses the gate line (o on the line or behind it: o itself).
      const Vec2 crossing = behind + inside > 0.0 && inside > 0.0 ? xb + (behind / (behind + inside)) * (xo - xb) : xo;
      const double along = dot(crossing - gate.from, gate.tangent);
      if (along < 0.0 || along > gate.width) g[k] = 0.0;
    }
  }
}

double DarcyGates::buffer_area(std::size_t column, Vec2 x) const {
  const GateColumn& c = columns_[column];
  const Opening& o = gates_[c.gate];
  if (!o.is_circle()) return c.width * dx_;
  // Rings inside the port are shorter than its circumference: a ring particle stands for less area.
  return c.width * dx_ * std::max(norm(x - o.centre) / o.radius, 0.1);
}

void DarcyGates::seed(Particles& P, double rest_density) const {
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    const GateColumn& c = columns_[k];
    const int layers = layers_[c.gate];
    const double first = pressure_driven(k) ? -0.5 : 0.5;  // depth of the first row, in spacings
    for (int l = 0; l < layers; ++l) {
      const Vec2 x = c.base - ((first + l) * dx_) * c.normal;
      const Vec2 v = c.velocity * c.normal;
      P.push_back(x.x, x.y, v.x, v.y, rest_density, rest_density * buffer_area(k, x), ParticleKind::inlet,
                  static_cast<std::int32_t>(k));
    }
  }
}

void DarcyGates::advance(Particles& P, double dt) const {
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::inlet) continue;
    const GateColumn& c = columns_[static_cast<std::size_t>(P.tag[i])];
    P.vx[i] = c.velocity * c.normal.x;
    P.vy[i] = c.velocity * c.normal.y;
    P.x[i] += P.vx[i] * dt;
    P.y[i] += P.vy[i] * dt;
    // A ring particle of a port stands for the area of its ring, which grows as it moves out.
    if (gates_[c.gate].is_circle()) P.m[i] = P.rho[i] * buffer_area(static_cast<std::size_t>(P.tag[i]), {P.x[i], P.y[i]});
  }
}

DarcyConversion DarcyGates::convert_and_refill(Particles& P, double rest_density) {
  DarcyConversion converted;
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::inlet) continue;
    const auto k = static_cast<std::size_t>(P.tag[i]);
    GateColumn& c = columns_[k];
    const Vec2 x{P.x[i], P.y[i]};
    if (depth(k, x) >= 0.0) continue;
    const double area = c.width * dx_;  // the resin it becomes carries the column's cell
    // A column feeds a straight chain of particles; where the flow diverges (round a port, away from a
    // short gate) the chains spread apart and bunch along themselves, and a symmetric SPH operator has
    // no lateral force on a straight chain. A reproducible sideways offset of up to a fifth of a
    // spacing (a hash of the column and its own count, so independent of the particles' storage order)
    // breaks the symmetry, so the shifting can fill the gaps.
    const std::uint32_t hash = (static_cast<std::uint32_t>(k) * 2654435761u) ^ (c.converted * 2246822519u);
    const double jitter = 0.2 * dx_ * ((hash % 1001u) / 500.0 - 1.0);
    const Vec2 tangent{-c.normal.y, c.normal.x};
    P.x[i] += jitter * tangent.x;
    P.y[i] += jitter * tangent.y;
    ++c.converted;
    P.kind[i] = ParticleKind::resin;
    P.m[i] = rest_density * area * preform_[c.gate].mass_scale;
    P.tag[i] = static_cast<std::int32_t>(c.gate);
    const Vec2 back = x - (layers_[c.gate] * dx_) * c.normal;  // on the column's line (x before the offset)
    P.push_back(back.x, back.y, P.vx[i], P.vy[i], rest_density, rest_density * buffer_area(k, back),
                ParticleKind::inlet, static_cast<std::int32_t>(k));
    ++converted.particles;
    converted.volume += area;
    converted.mass += P.m[i];
  }
  return converted;
}

void DarcyGates::update_velocities() {
  // The gate's mean flux per width moves all its columns: a single column's flux jumps when a buffer
  // row crosses the gate line next to a resin particle, and its buffer would jump with it.
  const std::vector<double> flux = gate_flow_rates();
  std::vector<double> width(gates_.size(), 0.0);
  for (const GateColumn& c : columns_) width[c.gate] += c.width;
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    if (!pressure_driven(k)) continue;
    GateColumn& c = columns_[k];
    c.velocity = std::max(flux[c.gate], 0.0) / (preform_[c.gate].porosity * width[c.gate]);
  }
}

double DarcyGates::max_velocity() const {
  double v = 0.0;
  for (const GateColumn& c : columns_) v = std::max(v, c.velocity);
  return v;
}

std::vector<double> DarcyGates::gate_pressures() const {
  std::vector<double> sum(gates_.size(), 0.0), width(gates_.size(), 0.0);
  for (const GateColumn& c : columns_) {
    sum[c.gate] += c.pressure * c.width;
    width[c.gate] += c.width;
  }
  for (std::size_t g = 0; g < sum.size(); ++g) sum[g] = width[g] > 0.0 ? sum[g] / width[g] : 0.0;
  return sum;
}

std::vector<double> DarcyGates::gate_flow_rates() const {
  std::vector<double> q(gates_.size(), 0.0);
  for (const GateColumn& c : columns_) q[c.gate] += c.flux;
  return q;
}

void DarcyGates::relax_pressure_gradients(double lowest_front_pressure) {
  const std::vector<double> gate_flux = gate_flow_rates();
  std::vector<double> gate_width(gates_.size(), 0.0);
  for (const GateColumn& col : columns_) gate_width[col.gate] += col.width;
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    if (!pressure_driven(k)) continue;
    const std::size_t g = columns_[k].gate;
    const double steepest = std::max(columns_[k].pressure - lowest_front_pressure, 0.0) / dx_;
    const double measured = std::clamp(gate_flux[g] / gate_width[g] / preform_[g].mobility, 0.0, steepest);
    double& gradient = pressure_gradient_[g];
    if (gradient == kUnmeasured) gradient = measured;
    else if (k == 0 || columns_[k - 1].gate != g) gradient += kGradientRelaxation * (measured - gradient);
  }
}

double DarcyGates::normal_gradient(std::size_t column) const {
  const GateColumn& col = columns_[column];
  return pressure_driven(column) ? pressure_gradient_[col.gate] : col.flux / col.width / preform_[col.gate].mobility;
}

void DarcyGates::serialise(StateArchive& a) {
  a.values(columns_, columns_.size(), "another number of gate columns than this case's");
  a.values(pressure_gradient_, gates_.size(), "another number of gates than this case's");
}

}  // namespace lcmsph
