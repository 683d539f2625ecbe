#pragma once
// Constant-velocity gates through an inflow buffer (docs/numerics.md, "Inflow that worked"): `layers` rows of
// buffer particles behind the gate line move into the mold at the infusion velocity U along the gate's
// inward normal. A buffer particle that crosses the gate line becomes resin and a new one is placed at
// the back of the buffer. Buffer pressures are extrapolated from the resin with the Darcy gradient.
//
// A buffer particle always occupies its lattice cell (volume = row spacing x dx): its mass follows its
// density, so the resin it becomes carries exactly the volume flux U w through the gate whatever the
// local compression. The gate condition is a velocity (the paper's), and a fixed-mass inflow would
// instead impose a mass flux, making the front lag U t by half the inlet density variation (docs/model.md).
#include <cstdint>
#include <vector>

#include "geometry/mold.hpp"
#include "geometry/seeding.hpp"
#include "physics/flow_fields.hpp"
#include "physics/model_parameters.hpp"
#include "sph/kernel.hpp"
#include "sph/pair_kernels.hpp"

namespace lcmsph {

struct GateBuffer {
  Opening opening;
  double velocity = 0.0;          // interstitial infusion velocity U, m/s
  std::vector<Vec2> line_points;  // one row of positions on the gate line
  double row_spacing = 0.0;       // spacing along the gate, close to dx
};

struct Conversion {
  std::size_t particles = 0;  // buffer particles that became resin (as many new ones were added)
  double volume = 0.0;        // their volume m/rho, which is their cell's: the injected resin
  double mass = 0.0;          // their mass, kg per unit depth
};

class GateInflow {
 public:
  // The buffer's columns continue the walls beside each gate (gate_row(gate, lattice)).
  GateInflow(const std::vector<Opening>& gates, const std::vector<double>& velocities, const Lattice& lattice,
             int layers);

  // Places the initial buffer rows at depths (l + 1/2) dx behind each gate line.
  void seed(Particles& particles, double rest_density) const;
  // Buffer particles past the gate line become resin; a new row enters at the back.
  Conversion convert_and_refill(Particles& particles, double rest_density) const;
  // Pressure, density and mass of every buffer particle from the resin ahead of it, and its factors of
  // the pair sums (set_pair_factors). Within the solver's parallel region; its loop ends without a
  // barrier (it reads only resin and writes only buffer particles): the caller's next one ends it.
  void update_buffer(Particles& particles, const NeighbourLists& lists, const PairKernels& kernels,
                     const ModelParameters& model, FlowFields& fields) const;
  // Mean resin pressure over each gate segment, extrapolated to the gate line (reported gate pressure).
  // `porous`: the per-particle preform of a zoned case (FlowFields::porous()), or nullptr.
  std::vector<double> gate_pressures(const Particles& particles, const Kernel& kernel,
                                     const ModelParameters& model, const FlowFields* porous = nullptr) const;

  const std::vector<GateBuffer>& gates() const { return gates_; }
  // The gate's infusion velocity from now on (0: closed), for it and its buffer particles.
  void set_velocity(std::size_t gate, double velocity, Particles& particles);
  double volume_rate() const;  // sum over gates of U w: the rate at which the wetted area grows
  double particle_volume(std::size_t gate) const { return gates_[gate].row_spacing * lattice_.spacing; }

 private:
  std::vector<GateBuffer> gates_;
  Lattice lattice_;
  int layers_;
};

}  // namespace lcmsph
