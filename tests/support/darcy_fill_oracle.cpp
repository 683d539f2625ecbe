#include "darcy_fill_oracle.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "geometry/seeding.hpp"
#include "physics/capillary_csf.hpp"

namespace lcmsph::oracle {

DarcyFillSettings settings_from_case(const Case& c) {
  DarcyFillSettings s;
  s.porosity = c.preform.porosity;
  s.permeability = c.preform.permeability;
  // An orthotropic preform along the lattice's axes (the oracle has no off-diagonal terms).
  if (!c.preform.isotropic()) {
    const double a = std::remainder(c.preform.angle_deg, 180.0);
    if (a == 0.0) s.permeability_y = c.preform.permeability_2;
    else if (std::abs(a) == 90.0) { s.permeability = c.preform.permeability_2; s.permeability_y = c.preform.permeability; }
    else throw std::invalid_argument("DarcyFillOracle: anisotropy only along the lattice's axes");
  }
  s.viscosity = c.resin.viscosity;
  s.front_pressure = case_capillary_pressure(c);
  s.spacing = c.sph.spacing;
  for (const GateSpec& g : c.gates) {
    const bool pressure = g.drive == GateDrive::pressure;
    s.gate_values.push_back(pressure ? g.pressure : g.velocity);
    s.pressure_driven.push_back(pressure);
  }
  return s;
}


namespace {
constexpr double kFull = 1.0 - 1e-12;
const Vec2 kDirections[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

// Between a full cell and a front cell filled to f the front lies (1/2 + f) dx from the full cell's
// centre (at the shared face when f = 0, at the far face when f = 1): the face conductance K / mu over
// that distance, so the front pressure sits where the front is, not at the front cell's centre.
double front_conductance(double G, double fill) { return G / (0.5 + fill); }

// Gate flux per gate face for the constant-velocity gates: eps U w shared by the gate's faces, so the
// injected volume is exact whatever the faces' number.
std::vector<double> gate_face_flux(const Mold& mold, const DarcyFillSettings& s, const std::vector<int>& faces) {
  std::vector<double> flux(mold.gates().size(), 0.0);
  for (std::size_t g = 0; g < flux.size(); ++g)
    if (!s.pressure_driven[g] && faces[g] > 0) flux[g] = s.porosity * s.gate_values[g] * mold.gates()[g].width / faces[g];
  return flux;
}
}  // namespace

DarcyFillOracle::DarcyFillOracle(const Mold& mold, DarcyFillSettings settings)
    : mold_(mold), settings_(std::move(settings)) {
  if (settings_.gate_values.size() != mold.gates().size() || settings_.pressure_driven.size() != mold.gates().size())
    throw std::invalid_argument("DarcyFillOracle: one value and one mode per gate");
  const Lattice lattice = make_lattice(mold, settings_.spacing);
  centres_ = seed_cavity_nodes(mold, lattice);
  const double dx = settings_.spacing;
  std::map<std::pair<long, long>, int> index;
  auto key = [&](Vec2 p) {
    return std::pair<long, long>{std::lround((p.x - lattice.origin.x) / dx - 0.5),
                                 std::lround((p.y - lattice.origin.y) / dx - 0.5)};
  };
  for (std::size_t c = 0; c < centres_.size(); ++c) index[key(centres_[c])] = static_cast<int>(c);
  neighbours_.assign(centres_.size(), {-1, -1, -1, -1});
  for (std::size_t c = 0; c < centres_.size(); ++c) {
    for (int d = 0; d < 4; ++d) {
      const Vec2 q = centres_[c] + dx * kDirections[d];
      const auto found = index.find(key(q));
      if (found != index.end()) {
        neighbours_[c][d] = found->second;
        continue;
      }
      if (const int g = mold.gate_region(q, dx); g >= 0) openings_.push_back({static_cast<int>(c), g, d});
      else if (const int v = mold.vent_region(q, dx); v >= 0) openings_.push_back({static_cast<int>(c), -1 - v, d});
    }
  }
  fill_.assign(centres_.size(), 0.0);
  fill_time_.assign(centres_.size(), std::numeric_limits<double>::quiet_NaN());
  gate_faces_.assign(mold.gates().size(), 0);
  for (const Face& f : openings_)
    if (f.opening >= 0) ++gate_faces_[static_cast<std::size_t>(f.opening)];
  gate_face_flux_ = gate_face_flux(mold, settings_, gate_faces_);
  pressure_.assign(centres_.size(), settings_.front_pressure);
  state_.gate_pressures.assign(mold.gates().size(), 0.0);
  update_gate_pressures();
}

bool DarcyFillOracle::full() const {
  return std::all_of(fill_.begin(), fill_.end(), [](double f) { return f >= kFull; });
}

void DarcyFillOracle::run_until(double time) {
  while (state_.time < time * (1 - 1e-12) && !full()) step(time - state_.time);
}


double DarcyFillOracle::conductance(int direction) const {
  const double k = direction >= 2 && settings_.permeability_y > 0.0 ? settings_.permeability_y : settings_.permeability;
  return k / settings_.viscosity;
}

void DarcyFillOracle::solve_pressure(const std::vector<double>& front_fill) {
  const double p_front = settings_.front_pressure;
  std::vector<int> unknown(centres_.size(), -1);
  int n = 0;
  for (std::size_t c = 0; c < centres_.size(); ++c)
    if (fill_[c] >= kFull) unknown[c] = n++;
  std::fill(pressure_.begin(), pressure_.end(), p_front);
  if (n == 0) return;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (std::size_t c = 0; c < centres_.size(); ++c) {
    const int row = unknown[c];
    if (row < 0) continue;
    for (int d = 0; d < 4; ++d) {
      const int nb = neighbours_[c][d];
      const double G = conductance(d);
      if (nb < 0) continue;
      if (unknown[nb] >= 0) {
        entries.emplace_back(row, row, G);
        entries.emplace_back(row, unknown[nb], -G);
      } else {
        const double Gf = front_conductance(G, front_fill[nb]);
        entries.emplace_back(row, row, Gf);
        rhs[row] += Gf * p_front;
      }
    }
  }
  for (const Face& f : openings_) {
    const int row = unknown[f.cell];
    if (row < 0) continue;
    if (f.opening >= 0 && !settings_.pressure_driven[f.opening]) {
      rhs[row] += gate_face_flux_[f.opening];
    } else {  // p given on the face, half a cell from the centre
      const double p = f.opening >= 0 ? settings_.gate_values[f.opening] : 0.0, G = conductance(f.direction);
      entries.emplace_back(row, row, 2 * G);
      rhs[row] += 2 * G * p;
    }
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success) throw std::runtime_error("DarcyFillOracle: singular pressure system");
  const Eigen::VectorXd p = solver.solve(rhs);
  for (std::size_t c = 0; c < centres_.size(); ++c)
    if (unknown[c] >= 0) pressure_[c] = p[unknown[c]];
}

double DarcyFillOracle::rates(const std::vector<double>& front_fill, std::vector<double>& inflow) const {
  const double p_front = settings_.front_pressure;
  inflow.assign(centres_.size(), 0.0);
  for (std::size_t c = 0; c < centres_.size(); ++c) {
    if (fill_[c] < kFull) continue;
    for (int d = 0; d < 4; ++d) {
      const int nb = neighbours_[c][d];
      if (nb >= 0 && fill_[nb] < kFull)
        inflow[nb] += std::max(0.0, front_conductance(conductance(d), front_fill[nb]) * (pressure_[c] - p_front));
    }
  }
  double vent_rate = 0.0;
  for (const Face& f : openings_) {
    const bool is_full = fill_[f.cell] >= kFull;
    const double G = conductance(f.direction);
    if (f.opening < 0) {
      if (is_full) vent_rate += std::max(0.0, 2 * G * pressure_[f.cell]);
      continue;
    }
    const auto g = static_cast<std::size_t>(f.opening);
    if (is_full) continue;
    if (settings_.pressure_driven[g]) inflow[f.cell] += std::max(0.0, 2 * G * (settings_.gate_values[g] - p_front));
    else inflow[f.cell] += gate_face_flux_[g];
  }
  return vent_rate;
}

double DarcyFillOracle::time_to_fill_a_cell(const std::vector<double>& inflow, double max_dt) const {
  const double cell = settings_.spacing * settings_.spacing;
  double dt = max_dt;
  for (std::size_t c = 0; c < centres_.size(); ++c)
    if (inflow[c] > 0.0) dt = std::min(dt, (1.0 - fill_[c]) * settings_.porosity * cell / inflow[c]);
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::runtime_error("DarcyFillOracle: no resin is moving");
  return dt;
}

// Midpoint in time: the front cells' conductances depend on how full they are, so the rates are taken
// with the fill halfway through a first estimate of the step (explicit rates from the start of each
// step would put the front half a cell ahead of the square-root law of a pressure-driven strip).
void DarcyFillOracle::step(double max_dt) {
  const double cell = settings_.spacing * settings_.spacing;
  std::vector<double> inflow;
  rates(fill_, inflow);
  const double dt0 = time_to_fill_a_cell(inflow, max_dt);
  std::vector<double> middle = fill_;
  for (std::size_t c = 0; c < centres_.size(); ++c)
    if (fill_[c] < kFull) middle[c] = std::min(1.0, fill_[c] + 0.5 * inflow[c] * dt0 / (settings_.porosity * cell));
  solve_pressure(middle);
  const double vent_rate = rates(middle, inflow);
  const double dt = time_to_fill_a_cell(inflow, max_dt);
  state_.time += dt;
  for (std::size_t c = 0; c < centres_.size(); ++c) {
    if (inflow[c] <= 0.0) continue;
    fill_[c] = std::min(1.0, fill_[c] + inflow[c] * dt / (settings_.porosity * cell));
    if (fill_[c] >= 1.0 - 1e-9) {
      fill_[c] = 1.0;
      if (std::isnan(fill_time_[c])) fill_time_[c] = state_.time;
    }
  }
  state_.vented_volume += vent_rate * dt / settings_.porosity;
  double filled = 0.0;
  for (double f : fill_) filled += f;
  state_.filled_fraction = filled * cell / mold_.cavity_area();
  ++state_.steps;
  solve_pressure(fill_);
  update_gate_pressures();
}

void DarcyFillOracle::update_gate_pressures() {
  std::vector<double> sum(mold_.gates().size(), 0.0);
  for (const Face& f : openings_) {
    if (f.opening < 0) continue;
    const double G = conductance(f.direction);
    const auto g = static_cast<std::size_t>(f.opening);
    // a constant-rate gate: the face's flux carried over the half cell to the gate line
    sum[g] += settings_.pressure_driven[g] ? settings_.gate_values[g] : pressure_[f.cell] + gate_face_flux_[g] / (2 * G);
  }
  for (std::size_t g = 0; g < sum.size(); ++g) state_.gate_pressures[g] = gate_faces_[g] > 0 ? sum[g] / gate_faces_[g] : 0.0;
}

}  // namespace lcmsph::oracle
