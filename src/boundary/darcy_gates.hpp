#pragma once
// Gates of the Darcy-projection solver, as columns. Each gate is cut into columns of about one particle
// spacing (a segment gate along its line, a hole gate round its circle); each column has `layers`
// buffer particles behind the gate line that move into the mold at the column's interstitial velocity
// and become resin when they cross the line (as in the weakly compressible solver's GateInflow), and
// stand, in the pressure solve, for the preform continued behind the gate (ghost nodes, so that the
// resin next to the gate has a full kernel support):
//   constant velocity U: p_b = p_col + s_b (eps U / k - rho g.n), p_col one unknown per column, with the
//     column's flux into the mold fixed at eps U w_col (uniform flux along the gate, like the buffer of
//     the weakly compressible solver and the finite-volume oracle);
//   constant pressure P: p_b = P + s_b (q / (k w) - rho g.n), the normal gradient from the
//     gate's mean flux per width of the previous step (the field is quasi-static: it changes by a
//     Courant fraction of a spacing per step), and the buffer moves at that flux / eps.
// s_b is the depth of the buffer particle behind the gate line, k = K / mu the mobility, n the inward
// normal.
#include <cstddef>
#include <vector>

#include "boundary/gate_schedule.hpp"
#include "common/state_stream.hpp"
#include "case/case.hpp"
#include "geometry/mold.hpp"
#include "geometry/seeding.hpp"
#include "physics/darcy_pressure_system.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/particles.hpp"

namespace lcmsph {

struct GateColumn {
  std::size_t gate = 0;     // index into the case's gates
  Vec2 base;                // point of the column on the gate line (or circle)
  Vec2 normal;              // unit, into the mold
  double width = 0.0;       // the column's share of the gate's width, m
  double velocity = 0.0;    // interstitial velocity of its buffer, m/s
  double flux = 0.0;        // resin volume per unit depth and time into the mold (last solve), m^2/s
  double pressure = 0.0;    // at the gate line, Pa relative to ambient (last solve, or imposed)
  std::uint32_t converted = 0;  // particles it has turned into resin: seeds their sideways offsets
};

struct DarcyConversion {
  std::size_t particles = 0;
  double volume = 0.0;      // area of the particles that became resin, m^2
  double mass = 0.0;        // their mass, kg per unit depth
};

class DarcyGates {
 public:
  // The preform at each gate: its porosity eps (the flux of a velocity gate is eps U w, a buffer moves
  // at flux / (eps w)) and its mobility K / mu normal to the gate (the initial flux estimate of pressure
  // gates, a front one spacing from the gate). The resin a gate converts carries the mass
  // rest_density * area * eps_gate / eps_bulk, so that the solver's rest density rho0 eps / eps_bulk of
  // resin in a region of porosity eps gives it the mixture area it fills (the solver's convention: m / rho
  // is the area of mold a particle fills, and with one preform nothing is scaled).
  struct GatePreform {
    double porosity = 0.0;
    double mobility = 0.0;
    double mass_scale = 1.0;  // eps_gate / eps_bulk
  };
  DarcyGates(const std::vector<Opening>& gates, const std::vector<GateSpec>& specs, const Lattice& lattice,
             int layers, const std::vector<GatePreform>& preform, double capillary_pressure);

  // Buffer particles (kind inlet, tag = column). Pressure-driven gates start with their first row
  // already inside (it becomes resin at once): their flux needs resin to act on.
  void seed(Particles& particles, double rest_density) const;
  void advance(Particles& particles, double dt) const;                      // buffer at column velocity
  DarcyConversion convert_and_refill(Particles& particles, double rest_density);

  double depth(std::size_t column, Vec2 x) const;  // distance behind the gate line (> 0 in the buffer)
  // The distance over which the field behind the gate line continues with the gate's normal gradient:
  // the depth behind a segment; r0 ln(r0 / r) inside a port of radius r0, where the field of a radial
  // flow continues logarithmically (a linear continuation would read low at the inner rings, and the
  // port would need a higher pressure to deliver its flux).
  double continuation_depth(std::size_t column, Vec2 x) const;

  // A buffer particle stands for the preform behind its gate, so it conducts only to what it sees
  // through the gate: a pair of a buffer particle and any other whose segment crosses the gate line
  // outside the gate (past its ends, through the wall beside it) gets g = 0. Without this the columns
  // at a segment gate's ends feed the resin beside the gate across the wall, over a kernel support:
  // in effect a wider gate (case 1 at 1 mm: gate pressure -2.4 % of the finite-volume oracle; with it
  // +0.3 %). Ports (circle gates) are whole circles: nothing to cut.
  void cut_pairs_outside_gates(const Particles& particles, const NeighbourLists& lists,
                               PairConductances& conductance) const;
  // A pressure gate while it is open (closed, it is a column of zero flux, as a velocity gate is).
  bool pressure_driven(std::size_t column) const {
    const std::size_t g = columns_[column].gate;
    return specs_[g].drive == GateDrive::pressure && state_[g].open;
  }
  // Opens, closes or re-drives gate g (the schedule of boundary/gate_schedule): a velocity gate's
  // columns take the velocity (0 closed) and the flux eps U w; a pressure gate's the pressure.
  void set_state(std::size_t gate, const GateState& state);
  bool open(std::size_t gate) const { return state_[gate].open; }
  const GateSpec& spec(std::size_t column) const { return specs_[columns_[column].gate]; }
  const Opening& opening(std::size_t column) const { return gates_[columns_[column].gate]; }

  std::vector<GateColumn>& columns() { return columns_; }
  const std::vector<GateColumn>& columns() const { return columns_; }
  std::size_t gate_count() const { return gates_.size(); }
  std::vector<double> gate_pressures() const;   // width-weighted mean of the columns' pressures
  std::vector<double> gate_flow_rates() const;  // sum of the columns' fluxes
  // Sets each pressure column's buffer velocity from its gate's mean flux per width (never backwards).
  void update_velocities();
  double max_velocity() const;

  // Pressure gates continue the resin's field behind the line with the gate's mean gradient of the last
  // solve: a column's own flux would feed back on itself (a column that took more would steepen its
  // ghosts and take more still), the gate's mean only through the front's distance, weakly. The lag is
  // a feedback too (more flux, steeper ghosts, more flux), so each step the gradient moves half-way to
  // the one measured, never steeper than the drop to the lowest front pressure over one spacing (the
  // front is never nearer).
  void relax_pressure_gradients(double lowest_front_pressure);
  // -dp/dn behind column k's gate line, Darcy's q / (k w) without gravity: the imposed flux's for a
  // velocity gate, the relaxed mean's for a pressure gate.
  double normal_gradient(std::size_t column) const;

  // The columns (their pressures, fluxes, velocities) and the pressure gates' gradients.
  void serialise(StateArchive& a);

 private:
  double buffer_area(std::size_t column, Vec2 x) const;  // the cell a buffer particle stands for

  std::vector<Opening> gates_;
  std::vector<GateSpec> specs_;
  std::vector<GateColumn> columns_;
  std::vector<int> layers_;  // per gate (a small hole holds fewer rings)
  std::vector<GatePreform> preform_;  // per gate
  std::vector<GateState> state_;      // per gate
  std::vector<double> pressure_gradient_;  // per gate: -dp/dn behind a pressure gate (relaxed), Pa/m;
                                           // kUnmeasured before its first solve
  double dx_;
};

}  // namespace lcmsph
