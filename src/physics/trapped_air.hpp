#pragma once
// The air trapped in dry spots (issue 6), as both solvers see it. On the air lattice (air_lattice.hpp)
// after each of its updates, the nodes that are mostly air and have never been mostly resin (or are the
// ambient region behind a vent) are grouped into 4-connected regions. A region that reaches a vent or the lattice's edge is vented: its air
// leaves and it is at ambient pressure. One that does not is a body of trapped air once it is larger
// than the kernel's support disc: from then on it holds the amount of air it had when it was cut off,
// n = p_a V0 (p_a the ambient pressure, absolute; V the pore volume, eps times the area), and it is an
// isothermal ideal gas, p = n / V - p_a relative to ambient. Its volume V counts the air of its nodes
// and of the partly filled nodes round them (the front's cloud-in-cell smear), so that it follows the
// front continuously. A region is only a body if its air was vented air before (or at the start): a
// gap the particles' disorder opens inside the resin holds no air, whatever its size.
// A body that splits shares its air among its parts by their volumes (they are at one pressure); bodies
// that merge add theirs. The solvers put p on the front round each body: the Darcy solver as its ghosts'
// pressure (implicitly, one unknown per body), the weakly compressible solver as a jump in the surface
// force (physics/trapped_air_force.hpp).
#include <vector>

#include <nlohmann/json.hpp>

#include "sph/air_lattice.hpp"
#include "case/case.hpp"
#include "common/state_stream.hpp"
#include "physics/particle_preform.hpp"

namespace lcmsph {

class TrappedAir {
 public:
  TrappedAir() = default;  // off: no body ever forms
  // `porosity`: eps at every lattice node (the air's pore volume is eps times its area).
  // `min_volume`: the smallest area (m^2) of a region of enclosed air that is a body.
  TrappedAir(const AirLattice& air, double ambient_pressure, double min_volume, std::vector<double> porosity);

  bool enabled() const { return ambient_pressure_ > 0.0; }
  double ambient_pressure() const { return ambient_pressure_; }

  // After air.update(): finds the enclosed regions, follows the bodies, sets their pressures.
  void update(const AirLattice& air, double time);

  struct Body {
    double formed = 0.0;        // s
    double ended = -1.0;        // s; < 0 while it lasts (its air is gone: vented or filled)
    double content = 0.0;       // n = p V, Pa m^2 (p absolute)
    double volume = 0.0;        // pore volume now, m^2 (eps times area)
    double area = 0.0;          // area now, m^2
    double pressure = 0.0;      // n / V - p_a, Pa relative to ambient
    double front_length = 0.0;  // m: its nodes next to a cavity node outside it (the resin), times dx
    Vec2 centroid{0.0, 0.0};    // of its nodes when it formed
    bool alive() const { return ended < 0.0; }
  };
  const std::vector<Body>& bodies() const { return bodies_; }
  std::size_t live_bodies() const { return live_; }
  // The smallest area / front length of the live bodies (infinite without one): how far the front may
  // move before it has taken a body's whole area.
  double smallest_depth() const;
  // The body a lattice node belongs to (its nodes and the partly filled ring round them), or -1.
  int body_of_node(long node) const { return body_of_node_.empty() ? -1 : body_of_node_[static_cast<std::size_t>(node)]; }
  int body_at(Vec2 x) const;
  // The gauge pressure of the air at x: its body's, 0 where the air is vented or there is none.
  double gauge_pressure_at(Vec2 x) const;
  // The air's gauge pressure per lattice node (0 outside bodies); empty when off.
  const std::vector<double>& node_pressure() const { return node_pressure_; }

  // [{"formed_s", "ended_s" (null while it lasts), "area_m2", "pressure_pa", "trapped_area_m2" (the
  //   area it had at ambient pressure when trapped)}, ...]
  nlohmann::json summary_json() const;

  void serialise(StateArchive& a);

 private:
  long node_index(Vec2 x) const;
  struct Region;
  struct Regions;  // the update's regions of air (trapped_air.cpp)
  Regions find_regions(const AirLattice& air);  // updates the wetted nodes
  void measure(Regions& regions, const AirLattice& air) const;
  std::vector<double> share_air(Regions& regions, const AirLattice& air, std::vector<int>& heir) const;

  Vec2 origin_{0.0, 0.0};
  double dx_ = 0.0;
  long nx_ = 0, ny_ = 0;
  double ambient_pressure_ = 0.0, min_volume_ = 0.0;
  std::vector<double> porosity_;
  bool started_ = false;
  std::vector<Body> bodies_;
  std::size_t live_ = 0;
  std::vector<int> body_of_node_;
  std::vector<char> vented_air_;  // nodes of a vented region at the last update
  std::vector<char> wetted_;      // nodes the resin has covered (at least half) at some update
  std::vector<double> node_pressure_;
};

// The case's trapped air on `air` (off unless [air] models it): bodies from the size of the kernel's
// support disc, pi support^2 (as the dry spots of output/dry_spots.hpp), the porosity from the preform.
TrappedAir make_trapped_air(const AirSettings& settings, const AirLattice& air, const ParticlePreform& preform,
                            double support);

}  // namespace lcmsph
