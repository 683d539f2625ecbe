#include "sph/air_lattice.hpp"

#include "sph/cloud_in_cell.hpp"
#include "geometry/mold.hpp"
#include "geometry/seeding.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lcmsph {

AirLattice::AirLattice(Vec2 origin, double spacing, long nx, long ny, std::vector<LatticeNode> types)
    : origin_(origin), dx_(spacing), nx_(nx), ny_(ny), types_(std::move(types)) {
  if (types_.size() != static_cast<std::size_t>(nx * ny)) throw std::invalid_argument("air lattice size");
  air_.assign(types_.size(), 0.0);
  ambient_.assign(types_.size(), 0.0);
  for (std::size_t c = 0; c < types_.size(); ++c) {
    if (types_[c] == LatticeNode::none) continue;
    ambient_[c] = dx_ * dx_;
    air_[c] = types_[c] == LatticeNode::cavity ? dx_ * dx_ : 0.0;
  }
}

void AirLattice::update(const Particles& P, bool with_gate_buffers) {
  const std::vector<double> occupancy = resin_occupancy(P, NodeGrid{origin_, dx_, nx_, ny_}, with_gate_buffers);
  const double cell = dx_ * dx_;
  for (std::size_t c = 0; c < air_.size(); ++c) {
    if (types_[c] == LatticeNode::ambient) continue;  // fixed
    air_[c] = types_[c] == LatticeNode::cavity ? cell * std::max(0.0, 1.0 - occupancy[c]) : 0.0;
    ambient_[c] = air_[c];
  }
}

Vec2 AirLattice::volume_gradient(Vec2 x, const Kernel& kernel, bool ambient) const {
  long i0, i1, j0, j1;
  const double support = kernel.support();
  node_range(x, support, i0, i1, j0, j1);
  const std::vector<double>& volumes = ambient ? ambient_ : air_;
  Vec2 n{0.0, 0.0};
  for (long j = j0; j <= j1; ++j) {
    for (long i = i0; i <= i1; ++i) {
      const double volume = volumes[index(i, j)];
      if (volume == 0.0) continue;
      const Vec2 d = x - node(i, j);
      const double r = norm(d);
      if (r >= support || r == 0.0) continue;
      const double f = kernel.derivative(r) / r;  // grad W(x - x_a) = f d
      n.x -= volume * f * d.x;
      n.y -= volume * f * d.y;
    }
  }
  return n;
}

void AirLattice::node_range(Vec2 p, double radius, long& i0, long& i1, long& j0, long& j1) const {
  const double inv_dx = 1.0 / dx_;
  i0 = std::max(0L, static_cast<long>(std::floor((p.x - radius - origin_.x) * inv_dx - 0.5)));
  j0 = std::max(0L, static_cast<long>(std::floor((p.y - radius - origin_.y) * inv_dx - 0.5)));
  i1 = std::min(nx_ - 1, static_cast<long>(std::ceil((p.x + radius - origin_.x) * inv_dx - 0.5)));
  j1 = std::min(ny_ - 1, static_cast<long>(std::ceil((p.y + radius - origin_.y) * inv_dx - 0.5)));
}

AirLattice make_air_lattice(const Mold& mold, const Lattice& lattice, int margin) {
  const double dx = lattice.spacing;
  const Vec2 origin = lattice.origin - Vec2{margin * dx, margin * dx};
  const long nx = static_cast<long>(std::ceil((mold.upper().x - lattice.origin.x) / dx)) + 2 * margin + 1;
  const long ny = static_cast<long>(std::ceil((mold.upper().y - lattice.origin.y) / dx)) + 2 * margin + 1;
  std::vector<LatticeNode> types(static_cast<std::size_t>(nx * ny), LatticeNode::none);
  for (long j = 0; j < ny; ++j) {
    for (long i = 0; i < nx; ++i) {
      const Vec2 p{origin.x + (i + 0.5) * dx, origin.y + (j + 0.5) * dx};
      LatticeNode& type = types[static_cast<std::size_t>(j * nx + i)];
      if (mold.inside_cavity(p)) type = LatticeNode::cavity;
      else if (mold.vent_region(p, margin * dx) >= 0) type = LatticeNode::ambient;
    }
  }
  return AirLattice(origin, dx, nx, ny, std::move(types));
}

}  // namespace lcmsph
