#pragma once
// The virtual particles of Fig. 2: the part of the cavity that the resin has not reached, held on the
// particle lattice. Each cavity node carries an air volume dx^2 (1 - resin occupancy), the occupancy
// being the resin volume deposited on the node by cloud-in-cell (bilinear) weights. The air therefore
// moves with the flow front continuously instead of jumping a node at a time, never lies inside walls,
// holes or behind gates (those nodes carry nothing), and sums with the resin to the cavity area.
// Behind each vent the lattice holds "ambient" nodes: outside the preform, at ambient pressure, but not
// air in the preform (colour 1, no capillary jump where resin leaves through a vent).
#include <cstdint>
#include <vector>

#include "common/vec2.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

enum class LatticeNode : std::uint8_t { none = 0, cavity = 1, ambient = 2 };

class Mold;
struct Lattice;

class AirLattice {
 public:
  AirLattice() = default;
  // Nodes at origin + ((i + 0.5) dx, (j + 0.5) dx), 0 <= i < nx, 0 <= j < ny, of type types[j * nx + i].
  AirLattice(Vec2 origin, double spacing, long nx, long ny, std::vector<LatticeNode> types);

  // Redeposits the resin (and the gate buffers when asked: see resin_occupancy).
  void update(const Particles& particles, bool with_gate_buffers = false);

  bool empty() const { return nx_ == 0; }
  long nx() const { return nx_; }
  long ny() const { return ny_; }
  double spacing() const { return dx_; }
  Vec2 node(long i, long j) const { return {origin_.x + (i + 0.5) * dx_, origin_.y + (j + 0.5) * dx_}; }
  bool is_cavity(long i, long j) const { return types_[index(i, j)] == LatticeNode::cavity; }
  // Volume of virtual air (colour 0) at a node.
  double air_volume(long i, long j) const { return air_[index(i, j)]; }
  // Volume at ambient pressure at a node: the air plus the ambient region behind vents.
  double ambient_volume(long i, long j) const { return ambient_[index(i, j)]; }
  // -sum_a V_a grad W(x - x_a) over the nodes within the kernel support of x, with V_a the air volume
  // (`ambient` false: the colour-0 virtual particles) or the ambient volume (`ambient` true: air and the
  // region behind vents). It points away from that volume.
  Vec2 volume_gradient(Vec2 x, const Kernel& kernel, bool ambient) const;
  // Lattice index range of the nodes within `radius` of p (clamped to the lattice).
  void node_range(Vec2 p, double radius, long& i0, long& i1, long& j0, long& j1) const;

 private:
  std::size_t index(long i, long j) const { return static_cast<std::size_t>(j * nx_ + i); }

  Vec2 origin_{};
  double dx_ = 0.0;
  long nx_ = 0, ny_ = 0;
  std::vector<LatticeNode> types_;
  std::vector<double> air_;
  std::vector<double> ambient_;
};

// The lattice of virtual air nodes over the cavity (nodes of `lattice`), extended by `margin` nodes
// on every side so that it holds the ambient region behind the vents.
AirLattice make_air_lattice(const Mold& mold, const Lattice& lattice, int margin);

}  // namespace lcmsph
