// The fixed-particle Darcy solver on 3D parts (solvers/darcy_part_solver) against the analytic fills of
// a square duct and of a spherical and a hemispherical port (docs/3d-parts.md has the figures at
// finer resolutions): the parts are surfaces built in code, seeded as a CAD part is.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "case/case_loader.hpp"
#include "darcy_fill_oracle.hpp"
#include "geometry/closed_surface.hpp"
#include "geometry/mold.hpp"
#include "solvers/darcy_part_solver.hpp"
#include "test_surfaces.hpp"

namespace lcmsph {
namespace {

constexpr double kPi = std::numbers::pi;
const LengthUnit kM{"m", 1.0};
constexpr double kMu = 0.1, kK = 1e-10, kEps = 0.5;

Case base_case(double dx, double end_time) {
  Case c;
  c.simulation.solver = SolverKind::darcy_cv;
  c.simulation.dimension = 3;
  c.simulation.end_time = end_time;
  c.resin.viscosity = kMu;
  c.resin.density = 1000.0;
  c.preform.porosity = kEps;
  c.preform.permeability = c.preform.permeability_2 = c.preform.permeability_3 = kK;
  c.sph.spacing = dx;
  c.mold.unit = kM;
  return c;
}

SeededPart seeded(SurfaceMesh surface, double dx) {
  SeededPart part;
  part.surface = std::move(surface);
  orient_outward(part.surface, kM);
  part.lattice = make_solid_lattice(part.surface, dx);
  part.nodes = solid_nodes(part.surface, part.lattice, kM);
  return part;
}

GateSpec gate(PartPlace place, GateDrive drive, double value) {
  GateSpec g;
  g.name = "gate";
  g.part = place;
  g.drive = drive;
  (drive == GateDrive::velocity ? g.velocity : g.pressure) = value;
  return g;
}

// Runs until `done` says so or the end time, returning (t, value) after each step.
template <class Measure>
std::vector<std::pair<double, double>> run(DarcyPartSolver& s, double end_time, Measure measure) {
  std::vector<std::pair<double, double>> series;
  while (s.time() < end_time * (1.0 - 1e-12)) {
    s.step();
    EXPECT_EQ(s.check_health(), "");
    if (!s.check_health().empty()) break;
    series.emplace_back(s.time(), measure(s));
  }
  return series;
}

// value(t) by linear interpolation in a series increasing in t.
double at_time(const std::vector<std::pair<double, double>>& series, double t) {
  for (std::size_t k = 1; k < series.size(); ++k)
    if (series[k].first >= t) {
      const auto& [t0, v0] = series[k - 1];
      const auto& [t1, v1] = series[k];
      return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
    }
  return NAN;
}

// The front of a duct along x: its resin's volume over its cross-section.
double duct_front(const DarcyPartSolver& s, double length) {
  return s.resin_volume() / (s.cavity_volume() / length);
}

// A square duct of 40 x 6 x 6 spacings with a velocity gate on its x = 0 end and a vent on the far end:
// the front at U t (where each line of nodes along the duct passes half full), and the gate's pressure
// eps U mu x_f / K (walls slip in Darcy flow), at 25, 50, 75 and 97 % full. A step's pressure is that
// of the front it starts from (its fill follows its solve).
TEST(DarcyPart3d, ASquareDuctFillsAtUtWithTheLinearGatePressure) {
  const double dx = 1e-3, L = 40 * dx, w = 6 * dx, U = 0.01;
  SeededPart part = seeded(test_surfaces::box({0, 0, 0}, {L, w, w}, true), dx);
  part.surface.named_surfaces["inlet"] = {5};
  part.surface.named_surfaces["outlet"] = {6};
  Case c = base_case(dx, 1.2 * L / U);
  c.gates = {gate({PartPlaceShape::surface, "inlet"}, GateDrive::velocity, U)};
  VentSpec vent;
  vent.name = "outlet";
  vent.part = {PartPlaceShape::surface, "outlet"};
  c.vents = {vent};
  DarcyPartSolver s(c, std::move(part));
  ASSERT_EQ(s.cavity_volume(), L * w * w);
  std::size_t checked = 0;
  for (double fraction : {0.25, 0.50, 0.75, 0.97}) {
    double front_before = 0.0;
    while (s.filled_fraction() < fraction && s.time() < c.simulation.end_time) {
      front_before = duct_front(s, L);
      s.step();
    }
    ASSERT_EQ(s.check_health(), "");
    // Each line of nodes along the duct: where its fill passes 1/2.
    std::map<std::pair<int, int>, double> line_fill;
    for (std::size_t i = 0; i < s.particles().size(); ++i)
      if (s.particles().tag[i] == -3) line_fill[{s.nodes()[i][1], s.nodes()[i][2]}] += s.fill()[i] * dx;
    ASSERT_EQ(line_fill.size(), 36u);
    for (const auto& [line, front] : line_fill) EXPECT_NEAR(front / (U * s.time()), 1.0, 0.01) << fraction;
    const double expected = kEps * U * kMu * front_before / kK;
    EXPECT_NEAR(s.gate_pressures()[0] / expected, 1.0, 0.02) << fraction << ": " << s.gate_pressures()[0] << " Pa";
    EXPECT_NEAR(s.gate_flow_rates()[0], kEps * U * w * w, 1e-12);
    ++checked;
  }
  EXPECT_EQ(checked, 4u);
  // Full, the resin leaves through the vent at the rate it comes in, and none is lost on the way.
  while (s.filled_fraction() < 1.0 - 1e-9 && s.time() < c.simulation.end_time) s.step();
  const double before = s.vented_volume(), t0 = s.time();
  for (int k = 0; k < 20; ++k) s.step();
  EXPECT_NEAR((s.vented_volume() - before) / (s.time() - t0), U * w * w, 0.01 * U * w * w);
  EXPECT_NEAR(s.injected_volume(), s.resin_volume() + s.vented_volume(), 1e-9 * s.cavity_volume());
}

// The duct at 1 bar with its vent closing when the resin first leaves through it: from then on the
// vent's air is a wall, nothing more leaves, the last dry nodes fill, and the resin comes to rest at
// the gate's pressure (no flow, a uniform field).
TEST(DarcyPart3d, AVentThatClosesOnArrivalStopsTheOutflowAndTheFullDuctComesToRest) {
  const double dx = 1e-3, L = 40 * dx, w = 6 * dx, P = 1e5;
  SeededPart part = seeded(test_surfaces::box({0, 0, 0}, {L, w, w}, true), dx);
  part.surface.named_surfaces["inlet"] = {5};
  part.surface.named_surfaces["outlet"] = {6};
  Case c = base_case(dx, 100.0);
  c.gates = {gate({PartPlaceShape::surface, "inlet"}, GateDrive::pressure, P)};
  VentSpec vent;
  vent.name = "outlet";
  vent.part = {PartPlaceShape::surface, "outlet"};
  vent.close_when = kVentArrival;
  c.vents = {vent};
  DarcyPartSolver s(c, std::move(part));
  while (std::isnan(s.vent_records()[0].arrival) && s.time() < c.simulation.end_time) s.step();
  ASSERT_FALSE(std::isnan(s.vent_records()[0].arrival));
  const double q_arrival = s.gate_flow_rates()[0];
  s.close_vent(0);
  const double vented = s.vented_volume();
  EXPECT_GT(vented, 0.0);
  for (int k = 0; k < 300 && s.filled_fraction() < 1.0 - 1e-9; ++k) s.step();
  for (int k = 0; k < 5; ++k) s.step();
  ASSERT_EQ(s.check_health(), "");
  EXPECT_EQ(s.vented_volume(), vented) << "nothing leaves through a closed vent";
  // Every node full; the last step's overshoot (at most C h / dx of a node, 0.375, on the last layer's
  // 36 of 1,440 nodes) has nowhere to spill and stays, as in 2D, with the balance.
  EXPECT_GE(s.filled_fraction(), 1.0 - 1e-9);
  EXPECT_LE(s.filled_fraction(), 1.0 + 0.375 * 36.0 / 1440.0);
  EXPECT_LT(std::abs(s.gate_flow_rates()[0]), 1e-4 * q_arrival) << "at rest";
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    if (s.particles().tag[i] == DarcyPartSolver::kCavityTag) {
      ASSERT_NEAR(s.particles().p[i], P, 1e-3 * P);
    }
  EXPECT_NEAR(s.injected_volume(), s.resin_volume() + s.vented_volume(), 1e-6 * s.cavity_volume());
}

// The front's radius from the resin's volume outside the port: (4/3) pi (rf^3 - r0^3) x the share of
// the sphere the part holds.
double front_radius(const DarcyPartSolver& s, double r0, double share) {
  return std::cbrt(r0 * r0 * r0 + 3.0 * s.resin_volume() / (4.0 * kPi * share));
}

// A spherical port of radius r0 at pressure P in the middle of a cube: the front radius at
// R = rf / r0 = 3 .. 6 reached at t = (eps mu r0^2 / (K P)) (R^3 / 3 - R^2 / 2 + 1 / 6).
void expect_radial_at_constant_pressure(bool hemisphere) {
  const double dx = 1e-3, r0 = 3 * dx, half = 20 * dx, P = 1e5;
  const Vec3 centre{0, 0, 0};
  SurfaceMesh box = test_surfaces::box({-half, -half, hemisphere ? 0.0 : -half}, {half, half, half});
  const double t_of_6 = kEps * kMu * r0 * r0 / (kK * P) * (72.0 - 18.0 + 1.0 / 6.0);
  Case c = base_case(dx, 1.02 * t_of_6);
  c.gates = {gate({hemisphere ? PartPlaceShape::hemisphere_port : PartPlaceShape::sphere_port, "", centre, r0},
                  GateDrive::pressure, P)};
  DarcyPartSolver s(c, seeded(box, dx));
  const double share = hemisphere ? 0.5 : 1.0;
  const auto series = run(s, c.simulation.end_time, [&](const DarcyPartSolver& d) { return front_radius(d, r0, share); });
  for (double R : {3.0, 4.0, 5.0, 6.0}) {
    const double t = kEps * kMu * r0 * r0 / (kK * P) * (R * R * R / 3.0 - R * R / 2.0 + 1.0 / 6.0);
    EXPECT_NEAR(at_time(series, t) / (R * r0), 1.0, 0.02) << "R = " << R << " at t = " << t << " s";
  }
}

TEST(DarcyPart3d, ASphericalPortAtConstantPressureFillsAsTheExactRadialSolution) {
  expect_radial_at_constant_pressure(false);
}

TEST(DarcyPart3d, AHemisphericalPortOnAWallFillsAsTheFullSphereDoes) { expect_radial_at_constant_pressure(true); }

// At a constant rate eps U 4 pi r0^2: rf^3 - r0^3 = 3 r0^2 U t, and the port's pressure that of the
// steady radial field, eps U r0^2 (1 / r0 - 1 / rf) mu / K.
TEST(DarcyPart3d, ASphericalPortAtConstantRateHasTheRadialFrontAndPressure) {
  const double dx = 1e-3, r0 = 3 * dx, half = 20 * dx, U = 0.01;
  const double t_of_6 = (216.0 - 1.0) * r0 / (3.0 * U);
  Case c = base_case(dx, 1.02 * t_of_6);
  c.gates = {gate({PartPlaceShape::sphere_port, "", {0, 0, 0}, r0}, GateDrive::velocity, U)};
  DarcyPartSolver s(c, seeded(test_surfaces::box({-half, -half, -half}, {half, half, half}), dx));
  // (the radius a step starts from, the port's pressure it solves for)
  std::vector<std::pair<double, double>> pressure;
  double radius_before = r0;
  const auto series = run(s, c.simulation.end_time, [&](const DarcyPartSolver& d) {
    pressure.emplace_back(radius_before, d.gate_pressures()[0]);
    radius_before = front_radius(d, r0, 1.0);
    return radius_before;
  });
  for (double R : {3.0, 4.0, 5.0, 6.0}) {
    const double t = (R * R * R - 1.0) * r0 / (3.0 * U);
    EXPECT_NEAR(at_time(series, t) / (R * r0), 1.0, 0.02) << "R = " << R;
    const double expected = kEps * U * r0 * r0 * (1.0 / r0 - 1.0 / (R * r0)) * kMu / kK;
    EXPECT_NEAR(at_time(pressure, R * r0) / expected, 1.0, 0.03) << "R = " << R;
  }
}

// The front's extents along three directions from the origin, each the mean of its two ends: the port's
// radius plus the fill met along the ray (trilinear between the nodes; the port's sphere full).
Eigen::Vector3d front_extents(const DarcyPartSolver& s, double r0, double reach, const Eigen::Matrix3d& directions) {
  const Particles& P = s.particles();
  const double dx = s.spacing();
  std::map<LatticeIndex, double> fill_at;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.tag[i] == -3) fill_at[s.nodes()[i]] = s.fill()[i];
  const Lattice3& lattice = s.part().lattice;
  const Eigen::Vector3d origin(lattice.origin.x, lattice.origin.y, lattice.origin.z);
  auto fill = [&](const Eigen::Vector3d& x) {
    if (x.norm() < r0) return 1.0;
    const Eigen::Vector3d g = (x - origin) / dx - Eigen::Vector3d::Constant(0.5);
    const Eigen::Vector3d base = g.array().floor();
    double value = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
      const LatticeIndex n{static_cast<int>(base.x()) + (corner & 1), static_cast<int>(base.y()) + ((corner >> 1) & 1),
                           static_cast<int>(base.z()) + ((corner >> 2) & 1)};
      double weight = 1.0;
      for (int a = 0; a < 3; ++a) weight *= n[a] == static_cast<int>(base[a]) ? 1.0 - (g[a] - base[a]) : g[a] - base[a];
      const auto found = fill_at.find(n);
      const Vec3 node = lattice.node(n);
      value += weight * (found != fill_at.end() ? found->second : norm(node) < r0 ? 1.0 : 0.0);
    }
    return value;
  };
  Eigen::Vector3d extent;
  for (int axis = 0; axis < 3; ++axis) {
    extent[axis] = 0.0;
    for (double sign : {-1.0, 1.0}) {
      const double ds = 0.05 * dx;
      double e = r0;
      for (double d = r0 + 0.5 * ds; d < reach; d += ds) e += ds * fill(sign * d * directions.col(axis));
      extent[axis] += 0.5 * e;
    }
  }
  return extent;
}

// Constant-rate injection from a spherical port into an orthotropic preform, K1 : K2 : K3 = 4 : 2 : 1 along
// a frame turned about all three axes: far from the port the front is the ellipsoid of semi-axes in
// proportion to sqrt(K1) : sqrt(K2) : sqrt(K3) along the frame. The semi-axes are the front's extents
// along the frame's axes, the axes the principal directions of the resin's second moment (with the
// port's sphere, that of a whole region). Near the port its sphere still rounds the front: at a mean
// radius of 5.5 r0, extent 1 over extent 3 is 3.9 % short of sqrt(K1 / K3) here (r0 = 2 dx), 4.1 % at
// r0 = 3 dx and 5.5 % at 4 dx: the port's near field, which a finer lattice resolves more of, not the
// lattice's error, which would shrink (docs/3d-parts.md). So the ratios are asked for within 3 %
// at 8.25 r0, the axes within 2 degrees at both radii, and the near field's error to shrink between
// them.
TEST(DarcyPart3d, AnOrthotropicPreformFillsTheEllipsoidOfItsPrincipalPermeabilities) {
  const double dx = 1e-3, r0 = 2 * dx, half = 26 * dx, U = 0.01;
  const Eigen::Matrix3d frame = (Eigen::AngleAxisd(30.0 * kPi / 180.0, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(20.0 * kPi / 180.0, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(10.0 * kPi / 180.0, Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
  Case c = base_case(dx, 10.0);
  c.preform.permeability = 4 * kK;
  c.preform.permeability_2 = 2 * kK;
  c.preform.permeability_3 = kK;
  c.preform.axis_1 = {frame(0, 0), frame(1, 0), frame(2, 0)};
  c.preform.axis_2 = {frame(0, 1), frame(1, 1), frame(2, 1)};
  c.gates = {gate({PartPlaceShape::sphere_port, "", {0, 0, 0}, r0}, GateDrive::velocity, U)};
  DarcyPartSolver s(c, seeded(test_surfaces::box({-half, -half, -half}, {half, half, half}), dx));
  const double port = 4.0 / 3.0 * kPi * r0 * r0 * r0;
  std::vector<double> error_13;
  for (double mean_radius : {5.5 * r0, 8.25 * r0}) {
    while (std::cbrt((s.resin_volume() + port) / (4.0 / 3.0 * kPi)) < mean_radius) {
      s.step();
      ASSERT_EQ(s.check_health(), "");
    }
    const Particles& P = s.particles();
    Eigen::Matrix3d moment = (port * r0 * r0 / 5.0) * Eigen::Matrix3d::Identity();
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.tag[i] != -3 || s.fill()[i] <= 0.0) continue;
      const Eigen::Vector3d x(P.x[i], P.y[i], P.z[i]);
      moment += s.fill()[i] * dx * dx * dx * x * x.transpose();
      ASSERT_LT(x.cwiseAbs().maxCoeff(), half - 3 * dx);  // the front is clear of the box's walls
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(moment);  // eigenvalues ascending
    for (int axis = 0; axis < 3; ++axis) {
      const double cosine = std::abs(principal.eigenvectors().col(2 - axis).dot(frame.col(axis)));
      EXPECT_LT(std::acos(std::min(cosine, 1.0)) * 180.0 / kPi, 2.0) << "axis " << axis + 1;
    }
    const Eigen::Vector3d extent = front_extents(s, r0, half, frame);
    error_13.push_back(std::abs(extent[0] / extent[2] / 2.0 - 1.0));
    if (mean_radius < 8.0 * r0) continue;
    EXPECT_NEAR(extent[0] / extent[1], std::sqrt(2.0), 0.03 * std::sqrt(2.0));
    EXPECT_NEAR(extent[0] / extent[2], 2.0, 0.03 * 2.0);
  }
  EXPECT_LT(error_13[1], error_13[0]);
}

// Case 1 extruded into a 4 mm thick box (examples/cad/case1_extruded.toml, read from its STL file) fills
// as the 2D case does: Darcy walls slip, so the faces change nothing. Against the finite-volume oracle
// of the 2D case (tests/support/darcy_fill_oracle, an independent discretisation): the filled fraction
// U w t / A exactly until the resin reaches a vent, and the gate pressure within 2 % at 0.5 and 1.0 s
// (measured -1.5 % and -1.0 %; the 2D darcy_cv solver's is -3.6 % and -2.9 %: docs/3d-parts.md).
TEST(DarcyPart3d, CaseOneExtrudedFillsAsTheTwoDimensionalOracle) {
  const Case c3 = load_case(std::string(LCMSPH_EXAMPLES) + "/cad/case1_extruded.toml", {});
  const Case c2 = load_case(std::string(LCMSPH_EXAMPLES) + "/paper/case1_single_gate.toml", {});
  const Mold mold(c2.mold, c2.gates, c2.vents);
  oracle::DarcyFillOracle fv(mold, oracle::settings_from_case(c2));
  DarcyPartSolver s(c3);
  EXPECT_NEAR(s.cavity_volume(), 0.08 * 0.03 * 0.004, 1e-12);
  double last_start = 0.0, last_pressure = 0.0;
  for (double t : {0.5, 1.0}) {
    // A step's pressure is that of its start: the pressure at t lies between those of the steps
    // starting either side of it.
    double pressure = 0.0;
    for (;;) {
      const double start = s.time();
      s.step();
      ASSERT_EQ(s.check_health(), "");
      const double p = s.gate_pressures()[0];
      if (start >= t) {
        pressure = last_pressure + (t - last_start) / (start - last_start) * (p - last_pressure);
        last_start = start;
        last_pressure = p;
        break;
      }
      last_start = start;
      last_pressure = p;
    }
    EXPECT_NEAR(s.filled_fraction(), s.time() / 2.4, 1e-6) << "before any vent: U w t / A";
    fv.run_until(t);
    EXPECT_NEAR(pressure / fv.state().gate_pressures[0], 1.0, 0.02) << "t = " << t << " s";
  }
}

}  // namespace
}  // namespace lcmsph
