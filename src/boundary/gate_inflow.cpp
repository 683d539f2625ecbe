#include "boundary/gate_inflow.hpp"

#include <algorithm>
#include <cmath>

#include "boundary/pressure_extrapolation.hpp"
#include "geometry/seeding.hpp"
#include "physics/equation_of_state.hpp"

namespace lcmsph {

GateInflow::GateInflow(const std::vector<Opening>& gates, const std::vector<double>& velocities,
                       const Lattice& lattice, int layers)
    : lattice_(lattice), layers_(layers) {
  for (std::size_t g = 0; g < gates.size(); ++g) {
    GateBuffer buffer;
    buffer.opening = gates[g];
    buffer.velocity = velocities[g];
    GateRow row = gate_row(gates[g], lattice_);
    buffer.row_spacing = row.row_spacing;
    buffer.line_points = std::move(row.points);
    gates_.push_back(std::move(buffer));
  }
}

void GateInflow::seed(Particles& P, double rest_density) const {
  for (std::size_t g = 0; g < gates_.size(); ++g) {
    const GateBuffer& b = gates_[g];
    const Vec2 v = b.velocity * b.opening.inward_normal;
    const double mass = rest_density * particle_volume(g);
    for (const Vec2& x : seed_gate_buffer(b.opening, lattice_, layers_))
      P.push_back(x.x, x.y, v.x, v.y, rest_density, mass, ParticleKind::inlet, static_cast<std::int32_t>(g));
  }
}

Conversion GateInflow::convert_and_refill(Particles& P, double rest_density) const {
  Conversion converted;
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::inlet) continue;
    const GateBuffer& b = gates_[static_cast<std::size_t>(P.tag[i])];
    const Vec2 x{P.x[i], P.y[i]};
    if (dot(x - b.opening.from, b.opening.inward_normal) < 0.0) continue;
    P.kind[i] = ParticleKind::resin;  // keeps its velocity U n, density and mass
    const Vec2 back = x - (layers_ * lattice_.spacing) * b.opening.inward_normal;
    const Vec2 v = b.velocity * b.opening.inward_normal;
    P.push_back(back.x, back.y, v.x, v.y, rest_density, rest_density * particle_volume(P.tag[i]),
                ParticleKind::inlet, P.tag[i]);
    ++converted.particles;
    converted.volume += P.m[i] / P.rho[i];
    converted.mass += P.m[i];
  }
  return converted;
}

void GateInflow::update_buffer(Particles& P, const NeighbourLists& lists, const PairKernels& K,
                               const ModelParameters& model, FlowFields& F) const {
  const std::size_t n = P.size();
  const double D = model.darcy_coefficient();
#pragma omp for schedule(static) nowait
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::inlet) continue;
    const ExtrapolatedState s = extrapolate_from_fluid(P, lists, K, i, model.gravity, D, false, nullptr,
                                                        F.porous() ? &F : nullptr);
    P.p[i] = s.pressure;
    P.rho[i] = density_from_pressure(s.pressure, model.rest_density, model.sound_speed);
    if (F.porous()) P.rho[i] *= F.porosity_scale[i];
    P.m[i] = P.rho[i] * particle_volume(static_cast<std::size_t>(P.tag[i]));
    F.visc_vx[i] = P.vx[i];
    F.visc_vy[i] = P.vy[i];
    set_pair_factors(P, F, i);
  }
}

std::vector<double> GateInflow::gate_pressures(const Particles& P, const Kernel& kernel,
                                               const ModelParameters& model, const FlowFields* porous) const {
  std::vector<double> result;
  const double D = model.darcy_coefficient();
  const double support = kernel.support();
  for (const GateBuffer& b : gates_) {
    double sum = 0.0;
    std::size_t samples = 0;
    for (const Vec2& q : b.line_points) {
      double sum_w = 0.0, sum_p = 0.0;
      for (std::size_t f = 0; f < P.size(); ++f) {
        if (P.kind[f] != ParticleKind::resin) continue;
        const Vec2 r = q - Vec2{P.x[f], P.y[f]};
        if (std::abs(r.x) >= support || std::abs(r.y) >= support) continue;
        const double w = kernel.weight(norm(r));
        if (w == 0.0) continue;
        double gx = P.rho[f] * model.gravity.x - D * P.vx[f];
        double gy = P.rho[f] * model.gravity.y - D * P.vy[f];
        if (porous != nullptr) {
          const Tensor2& R = porous->resistance[f];
          const double rho = P.rho[f] / porous->porosity_scale[f];
          gx = rho * model.gravity.x - (R.xx * P.vx[f] + R.xy * P.vy[f]);
          gy = rho * model.gravity.y - (R.xy * P.vx[f] + R.yy * P.vy[f]);
        }
        sum_p += w * (P.p[f] + gx * r.x + gy * r.y);
        sum_w += w;
      }
      if (sum_w > 0.0) {
        sum += sum_p / sum_w;
        ++samples;
      }
    }
    result.push_back(samples > 0 ? sum / static_cast<double>(samples) : 0.0);
  }
  return result;
}

void GateInflow::set_velocity(std::size_t gate, double velocity, Particles& P) {
  GateBuffer& b = gates_[gate];
  if (b.velocity == velocity) return;
  b.velocity = velocity;
  const Vec2 v = velocity * b.opening.inward_normal;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == ParticleKind::inlet && static_cast<std::size_t>(P.tag[i]) == gate) {
      P.vx[i] = v.x;
      P.vy[i] = v.y;
    }
}

double GateInflow::volume_rate() const {
  double rate = 0.0;
  for (const GateBuffer& b : gates_) rate += b.velocity * b.opening.width;
  return rate;
}

}  // namespace lcmsph
