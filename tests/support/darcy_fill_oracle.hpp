#pragma once
// An independent reference for mold filling in the Darcy limit (issue 4's oracle): the finite-volume
// fill-factor method of the industrial fill simulators (LIMS, PAM-RTM, RTMsim in their control-volume
// form), on the square cells of the particle lattice. Nothing in it is shared with the SPH solvers but
// the mold geometry and the lattice.
//
// Each step: the cells that are full carry the pressure, from div((K/mu) grad p) = 0 with
// - the front (every cavity cell that is not full) at the front pressure p_c,
// - a constant-velocity gate as the Darcy flux eps U per unit length of gate into its cells,
//   a constant-pressure gate as p = P on the gate line,
// - vents at p = 0 on the vent line, walls closed;
// the face fluxes of the full cells then fill the front cells, and the step is as long as it takes the
// first front cell to fill (so no cell overfills and the resin volume is exact). Gate cells that are not
// yet full are filled by the gate flux directly.
#include <array>
#include <vector>

#include "case/case.hpp"
#include "geometry/mold.hpp"
#include "common/vec2.hpp"

namespace lcmsph::oracle {

struct DarcyFillSettings {
  double porosity = 0.5;
  double permeability = 1e-9;       // m^2 (along x)
  // Along y when it differs: an orthotropic preform with its principal axes on the lattice's (the
  // five-point scheme is then exact for the diagonal tensor). 0: isotropic.
  double permeability_y = 0.0;
  double viscosity = 0.1;           // Pa s
  double front_pressure = 0.0;      // p_c, Pa
  double spacing = 1e-3;            // cell size, m
  // Per gate, in the mold's order: a velocity U (m/s, interstitial as everywhere in lcmsph: Darcy flux
  // eps U) when pressure_driven is false, else a relative pressure P (Pa).
  std::vector<double> gate_values;
  std::vector<bool> pressure_driven;
};

// The settings of a case: its preform, resin, front pressure (p_c), lattice spacing and gates (each at
// its velocity or its pressure, as the case drives it).
DarcyFillSettings settings_from_case(const Case& c);

struct DarcyFillState {
  double time = 0.0;
  double filled_fraction = 0.0;       // sum of fill factors * dx^2 / cavity area
  std::vector<double> gate_pressures; // per gate: mean pressure on the gate line, Pa
  double vented_volume = 0.0;         // resin volume (per unit depth) out through vents, m^2
  long steps = 0;
};

class DarcyFillOracle {
 public:
  DarcyFillOracle(const Mold& mold, DarcyFillSettings settings);

  // Advances to `time` (the last step is shortened to land on it) or until every cell is full.
  void run_until(double time);
  const DarcyFillState& state() const { return state_; }
  bool full() const;

  const std::vector<Vec2>& cells() const { return centres_; }
  const std::vector<double>& fill_factors() const { return fill_; }
  const std::vector<double>& fill_times() const { return fill_time_; }  // NaN while not full
  const std::vector<double>& pressures() const { return pressure_; }    // p_c at cells not full

 private:
  struct Face {                     // a cell face on the boundary that is a gate or a vent
    int cell, opening;              // opening: gate index, or -1 - vent index
    int direction;                  // 0, 1: faces across x; 2, 3: across y
  };
  double conductance(int direction) const;  // K / mu across a face of that direction
  // Pressures of the full cells, with the front cells' conductances taken at fill `front_fill`.
  void solve_pressure(const std::vector<double>& front_fill);
  // Resin inflow rate into each cell that is not full (from the current pressures); returns the rate
  // out through the vents.
  double rates(const std::vector<double>& front_fill, std::vector<double>& inflow) const;
  double time_to_fill_a_cell(const std::vector<double>& inflow, double max_dt) const;
  void update_gate_pressures();  // from the pressures of the current fill
  void step(double max_dt);

  const Mold& mold_;
  DarcyFillSettings settings_;
  std::vector<Vec2> centres_;
  std::vector<std::array<int, 4>> neighbours_;  // -1: wall or opening
  std::vector<Face> openings_;
  std::vector<int> gate_faces_;          // per gate: its cell faces
  std::vector<double> gate_face_flux_;   // per gate: the Darcy flux through each face (constant rate)
  std::vector<double> fill_, fill_time_, pressure_;
  DarcyFillState state_;
};

}  // namespace lcmsph::oracle
