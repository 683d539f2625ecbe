#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "geometry/seeding.hpp"

namespace lcmsph {
namespace {

constexpr double cm = 0.01;
constexpr double mm = 0.001;

Polygon rectangle(Vec2 lo, Vec2 hi) { return {{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}}; }

// 8 x 3 cm, deliberately not at the origin so that the lattice origin matters.
const Vec2 kLo{1 * cm, -2 * cm};
const Vec2 kHi = kLo + Vec2{8 * cm, 3 * cm};

MoldGeometry rectangle_geometry() {
  MoldGeometry g;
  g.outline = rectangle(kLo, kHi);
  return g;
}

long count_if_points(const std::vector<Vec2>& pts, auto pred) {
  return std::count_if(pts.begin(), pts.end(), pred);
}

TEST(SeedingLattice, NodesSitHalfASpacingFromTheLowerCorner) {
  const Mold mold(rectangle_geometry(), {}, {});
  const Lattice lattice = make_lattice(mold, 1 * mm);
  EXPECT_DOUBLE_EQ(lattice.node(0, 0).x, kLo.x + 0.5 * mm);
  EXPECT_DOUBLE_EQ(lattice.node(0, 0).y, kLo.y + 0.5 * mm);
  EXPECT_DOUBLE_EQ(lattice.node(-2, 3).x, kLo.x - 1.5 * mm);
  EXPECT_DOUBLE_EQ(lattice.node(-2, 3).y, kLo.y + 3.5 * mm);
  EXPECT_THROW(make_lattice(mold, 0.0), std::invalid_argument);
}

// Phase of the nodes along x relative to the lower corner, in spacings, in [0, 1).
double node_phase_x(const Lattice& lattice, double lower_x) {
  const double t = (lattice.node(0, 0).x - lower_x) / lattice.spacing;
  return t - std::floor(t);
}

TEST(SeedingLattice, NodesGoInTheMiddleOfTheLargestGapBetweenEdges) {
  // Vertical edges at 0 and 10.3 mm: phases 0 and 0.3, largest gap 0.3..1, nodes at 0.65.
  MoldGeometry g;
  g.outline = rectangle({0, 0}, {10.3 * mm, 7 * mm});
  const Mold mold(g, {}, {});
  const Lattice lattice = make_lattice(mold, 1 * mm);
  EXPECT_NEAR(lattice.node(0, 0).x, 0.65 * mm, 1e-15);
  EXPECT_NEAR(lattice.node(0, 0).y, 0.5 * mm, 1e-15);  // y edges on whole spacings: as before
  const auto nodes = seed_cavity_nodes(mold, lattice);
  EXPECT_EQ(nodes.size(), 10u * 7u);
  for (const Vec2 p : nodes) {
    EXPECT_GE(p.x, 0.65 * mm - 1e-12);
    EXPECT_LE(p.x, 10.3 * mm - 0.65 * mm + 1e-12);
  }
}

TEST(SeedingLattice, EqualGapsAreBrokenTheSameWayWhateverTheRounding) {
  // Edges on whole and half spacings (like the comb): two gaps of dx/2, middles at 0.25 and 0.75,
  // equally near 0.5; the lower one wins. Coordinates with rounding noise of either sign (and a
  // lower corner that is not a multiple of dx) must not change that.
  for (const double noise : {0.0, 1e-16, -1e-16, 3e-15, -3e-15}) {
    for (const double x0 : {0.0, 0.1, -0.0173}) {
      MoldGeometry g;
      g.outline = rectangle({x0, 0.0}, {x0 + 0.0175 + noise, 0.01});
      const Mold mold(g, {}, {});
      const Lattice lattice = make_lattice(mold, 1 * mm);
      EXPECT_NEAR(node_phase_x(lattice, x0), 0.25, 1e-9) << "noise " << noise << ", x0 " << x0;
      EXPECT_GE(lattice.origin.x, x0);
      EXPECT_LT(lattice.origin.x, x0 + 1 * mm);
      // 17.5 spacings wide: nodes at 0.25, 1.25, ..., 17.25 spacings, 18 columns, none on an edge.
      EXPECT_EQ(seed_cavity_nodes(mold, lattice).size(), 18u * 10u) << "noise " << noise << ", x0 " << x0;
    }
  }
}

TEST(SeedingLattice, GateEndsCountAndSlantedEdgesDoNot) {
  // A gate from 3.05 to 5.05 cm on the top edge: its ends (phase 0.5) join the edges (phase 0).
  const Mold gated(rectangle_geometry(),
                   {{"in", kLo + Vec2{2.05 * cm, 3 * cm}, kLo + Vec2{4.05 * cm, 3 * cm}, -1, GateDrive::velocity, 0.01}},
                   {});
  EXPECT_NEAR(node_phase_x(make_lattice(gated, 1 * mm), kLo.x), 0.25, 1e-9);
  EXPECT_NEAR(make_lattice(gated, 1 * mm).origin.y, kLo.y, 1e-15);
  // A triangle with one horizontal edge: y follows that edge, x has no vertical edge and keeps the
  // default (nodes half a spacing from the lower corner).
  MoldGeometry g;
  g.outline.points = {{0.0, 0.0003}, {0.0203, 0.0003}, {0.0071, 0.0157}};
  const Mold triangle(g, {}, {});
  const Lattice lattice = make_lattice(triangle, 1 * mm);
  EXPECT_DOUBLE_EQ(lattice.origin.x, 0.0);
  EXPECT_NEAR(lattice.origin.y, 0.0003, 1e-15);
}

TEST(SeedingCavity, RectangleHasExactly80By30Nodes) {
  const Mold mold(rectangle_geometry(), {}, {});
  const auto nodes = seed_cavity_nodes(mold, make_lattice(mold, 1 * mm));
  EXPECT_EQ(nodes.size(), 80u * 30u);
  for (const Vec2 p : nodes) ASSERT_TRUE(mold.inside_cavity(p));
}

TEST(SeedingCavity, HolesAreLeftEmpty) {
  MoldGeometry g = rectangle_geometry();
  g.circle_holes.push_back({kLo + Vec2{4 * cm, 1.5 * cm}, 1 * cm});
  const Mold mold(g, {}, {});
  const auto nodes = seed_cavity_nodes(mold, make_lattice(mold, 1 * mm));
  for (const Vec2 p : nodes) ASSERT_TRUE(mold.inside_cavity(p));
  // The node count approximates the area to within a ring of nodes around the circle.
  const double node_area = static_cast<double>(nodes.size()) * mm * mm;
  EXPECT_NEAR(node_area, mold.cavity_area(), 2 * std::numbers::pi * 1 * cm * 1 * mm);
  EXPECT_LT(nodes.size(), 80u * 30u);
}

TEST(SeedingWalls, RectangleBandHasFullCorners) {
  const Mold mold(rectangle_geometry(), {}, {});
  const Lattice lattice = make_lattice(mold, 1 * mm);
  for (int layers = 1; layers <= 4; ++layers) {
    const auto walls = seed_wall_particles(mold, lattice, layers);
    EXPECT_EQ(walls.size(), static_cast<std::size_t>((80 + 2 * layers) * (30 + 2 * layers) - 80 * 30))
        << layers << " layers";
    const double reach = layers * mm;
    for (const Vec2 p : walls) {
      ASSERT_FALSE(mold.inside_cavity(p));
      ASSERT_GE(p.x, kLo.x - reach);
      ASSERT_LE(p.x, kHi.x + reach);
      ASSERT_GE(p.y, kLo.y - reach);
      ASSERT_LE(p.y, kHi.y + reach);
    }
    // The outermost corner node of every corner is present.
    const double off = (layers - 0.5) * mm;
    for (const Vec2 corner : {Vec2{kLo.x - off, kLo.y - off}, Vec2{kHi.x + off, kLo.y - off},
                              Vec2{kHi.x + off, kHi.y + off}, Vec2{kLo.x - off, kHi.y + off}}) {
      EXPECT_EQ(count_if_points(walls, [&](Vec2 p) { return norm(p - corner) < 1e-9; }), 1)
          << "corner " << corner.x << ", " << corner.y << " with " << layers << " layers";
    }
  }
  EXPECT_TRUE(seed_wall_particles(mold, lattice, 0).empty());
  EXPECT_THROW(seed_wall_particles(mold, lattice, -1), std::invalid_argument);
}

TEST(SeedingWalls, OpeningsAreLeftOpen) {
  const int layers = 3;
  // A 1 cm gate in the left edge and a 2 cm vent in the right edge.
  const Mold mold(rectangle_geometry(),
                  {{"inlet", kLo + Vec2{0, 1 * cm}, kLo + Vec2{0, 2 * cm}, -1, GateDrive::velocity, 0.01}},
                  {{"out", kLo + Vec2{8 * cm, 3 * cm}, kLo + Vec2{8 * cm, 1 * cm}}});
  const Lattice lattice = make_lattice(mold, 1 * mm);
  const auto walls = seed_wall_particles(mold, lattice, layers);
  const double depth = (layers + 1) * mm;
  for (const Vec2 p : walls) {
    ASSERT_LT(mold.gate_region(p, depth), 0) << p.x << ", " << p.y;
    ASSERT_LT(mold.vent_region(p, depth), 0) << p.x << ", " << p.y;
  }
  // Exactly the nodes behind the openings are missing: 10 + 20 across, `layers` deep.
  const std::size_t full = (80 + 2 * layers) * (30 + 2 * layers) - 80 * 30;
  EXPECT_EQ(walls.size(), full - (10 + 20) * layers);
  // The gate buffer fills the gap the walls leave, outside the cavity.
  const auto buffer = seed_gate_buffer(mold.gates()[0], lattice.spacing, layers);
  EXPECT_EQ(buffer.size(), 10u * layers);
  for (const Vec2 p : buffer) {
    EXPECT_FALSE(mold.inside_cavity(p));
    EXPECT_EQ(mold.gate_region(p, depth), 0);
    // On lattice nodes here, since the gate is aligned with the lattice.
    const double i = (p.x - lattice.origin.x) / mm - 0.5, j = (p.y - lattice.origin.y) / mm - 0.5;
    EXPECT_NEAR(i, std::round(i), 1e-9);
    EXPECT_NEAR(j, std::round(j), 1e-9);
  }
}

TEST(SeedingWalls, CombIsSealedExceptAtOpenings) {
  // Comb outline (cm, counter-clockwise) with three round holes, a top gate and a vent per tooth.
  MoldGeometry g;
  for (Vec2 p : std::vector<Vec2>{{0, 0}, {1, 0}, {1, 2.5}, {1.75, 2.5}, {1.75, 0}, {2.75, 0},
                                  {2.75, 2.5}, {3.5, 2.5}, {3.5, 0}, {4.5, 0}, {4.5, 2.5},
                                  {5.25, 2.5}, {5.25, 0}, {6.25, 0}, {6.25, 2.5}, {7, 2.5},
                                  {7, 0}, {8, 0}, {8, 6}, {0, 6}}) {
    g.outline.points.push_back(cm * p);
  }
  for (double x : {2.0, 4.0, 6.0}) g.circle_holes.push_back({Vec2{x, 4.25} * cm, 0.6 * cm});
  std::vector<VentSpec> vents;
  for (double x0 : {0.0, 1.75, 3.5, 5.25, 7.0}) vents.push_back({"v", Vec2{x0, 0} * cm, Vec2{x0 + 1, 0} * cm});
  const Mold mold(g, {{"inlet", Vec2{3.5, 6} * cm, Vec2{4.5, 6} * cm, -1, GateDrive::velocity, 0.01}}, vents);
  const Lattice lattice = make_lattice(mold, 1 * mm);
  const int layers = 3;
  const auto walls = seed_wall_particles(mold, lattice, layers);
  auto in_circle = [&](Vec2 q) {
    return std::any_of(g.circle_holes.begin(), g.circle_holes.end(),
                       [&](const Circle& c) { return norm(q - c.centre) <= c.radius; });
  };
  // The lattice part of the walls (ring particles lie in the circles and may coincide with nodes).
  std::vector<Vec2> lattice_walls;
  for (const Vec2 p : walls) {
    ASSERT_FALSE(mold.inside_cavity(p));
    if (!in_circle(p)) lattice_walls.push_back(p);
  }
  EXPECT_EQ(walls.size() - lattice_walls.size(),
            3 * circle_ring_particles(g.circle_holes[0], lattice.spacing, layers).size());
  // The walls are fitted to the edges (fitted_walls.hpp), not on the nodes where the comb's edges are
  // off the lattice's phase: a node's cell holds a wall particle (max-norm within half a spacing).
  double farthest = 0.0;
  auto is_wall = [&](Vec2 q) {
    double nearest = 1e300;
    for (const Vec2 p : lattice_walls) nearest = std::min(nearest, std::max(std::abs(p.x - q.x), std::abs(p.y - q.y)));
    farthest = std::max(farthest, nearest);
    return nearest <= 0.5 * mm;
  };
  auto in_opening = [&](Vec2 q) { return mold.gate_region(q, (layers + 1) * mm) >= 0 || mold.vent_region(q, (layers + 1) * mm) >= 0; };
  for (const Vec2 p : lattice_walls) ASSERT_FALSE(in_opening(p)) << "wall in an opening " << p.x << ", " << p.y;
  // Every lattice node outside the cavity but within `layers` spacings of it (Euclidean) and not
  // in a circle is a wall, unless it is in an opening region.
  const double depth = (layers + 1) * mm;
  int checked = 0, openings = 0;
  for (int j = -layers - 1; j <= 60 + layers; ++j) {
    for (int i = -layers - 1; i <= 80 + layers; ++i) {
      const Vec2 q = lattice.node(i, j);
      if (mold.inside_cavity(q) || in_circle(q) || mold.distance_to_boundary(q) > layers * mm) continue;
      if (mold.gate_region(q, depth) >= 0 || mold.vent_region(q, depth) >= 0) {
        ++openings;  // no wall particle in it (checked above)
      } else {
        EXPECT_TRUE(is_wall(q)) << "unsealed node " << q.x << ", " << q.y;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(openings, 100);
  std::printf("[ measured ] comb at 1 mm: a wall particle within %.3f dx (max-norm) of every node of the wall band\n",
              farthest / mm);
}

TEST(SeedingWalls, CircleRingsFollowTheCurve) {
  const int layers = 3;
  const double dx = 1 * mm;
  const Circle hole{kLo + Vec2{4 * cm, 1.5 * cm}, 0.6 * cm};
  MoldGeometry g = rectangle_geometry();
  g.circle_holes.push_back(hole);
  const Mold mold(g, {}, {});
  const auto rings = circle_ring_particles(hole, dx, layers);
  std::size_t expected = 0;
  for (int k = 0; k < layers; ++k) {
    const double r = hole.radius - (k + 0.5) * dx;
    const auto n = static_cast<long>(std::lround(2 * std::numbers::pi * r / dx));
    expected += static_cast<std::size_t>(n);
    EXPECT_EQ(count_if_points(rings, [&](Vec2 p) { return std::abs(norm(p - hole.centre) - r) < 1e-12; }), n)
        << "ring " << k;
  }
  EXPECT_EQ(rings.size(), expected);
  for (const Vec2 p : rings) EXPECT_FALSE(mold.inside_cavity(p));

  // By default the walls are the outline band plus exactly these rings; no lattice node inside
  // the circle is used.
  const Lattice lattice = make_lattice(mold, dx);
  const auto walls = seed_wall_particles(mold, lattice, layers);
  const std::size_t outline_band = (80 + 2 * layers) * (30 + 2 * layers) - 80 * 30;
  EXPECT_EQ(walls.size(), outline_band + rings.size());
  for (const Vec2 p : walls) EXPECT_FALSE(mold.inside_cavity(p));

  // The lattice variant uses the hole's lattice nodes within the band instead.
  const auto lattice_walls = seed_wall_particles(mold, lattice, layers, CircleWalls::lattice);
  long in_hole = 0;
  for (const Vec2 p : lattice_walls) {
    EXPECT_FALSE(mold.inside_cavity(p));
    const double depth_in_hole = hole.radius - norm(p - hole.centre);
    if (depth_in_hole >= 0.0) {
      EXPECT_LE(depth_in_hole, layers * dx * (1 + 1e-9));
      ++in_hole;
    }
  }
  EXPECT_EQ(lattice_walls.size(), outline_band + static_cast<std::size_t>(in_hole));
  EXPECT_GT(in_hole, 0);
}

TEST(SeedingWalls, SmallCircleRingsStopAtTheCentre) {
  const auto rings = circle_ring_particles({{0, 0}, 1.2 * mm}, 1 * mm, 4);
  // r = 0.7 mm -> 4 points; r = -0.3 mm: no more rings.
  EXPECT_EQ(rings.size(), 4u);
}

TEST(SeedingWalls, RingPointsAreNeverCloserThanHalfASpacing) {
  // Ring radius 0.245 dx: round(2 pi r / dx) = 2 points, 0.49 dx apart, so one point at the centre.
  const Circle hole{{0.3 * mm, -0.2 * mm}, 1.745 * mm};
  const auto rings = circle_ring_particles(hole, 1 * mm, 2);
  ASSERT_EQ(rings.size(), 8u + 1u);  // r = 1.245 mm: 8 points; r = 0.245 mm: the centre
  EXPECT_NEAR(norm(rings.back() - hole.centre), 0.0, 1e-15);
  for (std::size_t a = 0; a < rings.size(); ++a) {
    for (std::size_t b = a + 1; b < rings.size(); ++b) EXPECT_GE(norm(rings[a] - rings[b]), 0.5 * mm);
  }
  // Radius 0.26 dx keeps its 2 points (0.52 dx apart).
  EXPECT_EQ(circle_ring_particles({{0, 0}, 0.76 * mm}, 1 * mm, 1).size(), 2u);
}

TEST(SeedingGate, RowSpacingAndPositions) {
  Opening gate;
  gate.from = {0, 0};
  gate.to = {0, 1.05 * cm};
  gate.width = 1.05 * cm;
  gate.tangent = {0, 1};
  gate.inward_normal = {1, 0};
  const GateRow row = gate_row(gate, 1 * mm);
  ASSERT_EQ(row.points.size(), 11u);  // round(10.5) = 11
  EXPECT_NEAR(row.row_spacing, 1.05 * cm / 11, 1e-15);
  for (std::size_t k = 0; k < row.points.size(); ++k) {
    EXPECT_NEAR(row.points[k].x, 0.0, 1e-15);
    EXPECT_NEAR(row.points[k].y, (k + 0.5) * row.row_spacing, 1e-15);
  }
  gate.to = {0, 0.2 * mm};
  gate.width = 0.2 * mm;
  EXPECT_EQ(gate_row(gate, 1 * mm).points.size(), 1u);  // never empty
  const auto buffer = seed_gate_buffer(gate, 1 * mm, 2);
  ASSERT_EQ(buffer.size(), 2u);
  EXPECT_NEAR(buffer[0].x, -0.5 * mm, 1e-15);  // behind the gate: against the inward normal
  EXPECT_NEAR(buffer[1].x, -1.5 * mm, 1e-15);
}

// The row that continues the walls (fitted to the edges, spread evenly along them) is the uniform row
// whatever the lattice; the walls beside it: tests/unit/test_fitted_walls.cpp.
TEST(SeedingGate, RowBesideTheWallsIsTheUniformRow) {
  Opening gate;
  gate.from = {4.5 * cm, 6 * cm};  // right to left along the top edge, inward normal down
  gate.to = {3.5 * cm, 6 * cm};
  gate.width = 1 * cm;
  gate.tangent = {-1, 0};
  gate.inward_normal = {0, -1};
  for (const Lattice& lattice : {Lattice{{0.75 * mm, 0.0}, 1 * mm}, Lattice{{0.0, 0.0}, 1 * mm}}) {
    const GateRow row = gate_row(gate, lattice), uniform = gate_row(gate, 1 * mm);
    ASSERT_EQ(row.points.size(), uniform.points.size());
    EXPECT_EQ(row.row_spacing, uniform.row_spacing);
    for (std::size_t k = 0; k < uniform.points.size(); ++k) EXPECT_EQ(norm(row.points[k] - uniform.points[k]), 0.0);
  }
}

// ---------------------------------------------------------------------------------------------
// Gates round a circle hole

// The rectangle with two circle holes: the port (circle 0, a pressure gate) and a plain pin (circle 1).
struct PortCase {
  Circle port{kLo + Vec2{3 * cm, 1.5 * cm}, 0.6 * cm, "port"};
  Circle pin{kLo + Vec2{6 * cm, 1.5 * cm}, 0.4 * cm, "pin"};
  MoldGeometry geometry() const {
    MoldGeometry g = rectangle_geometry();
    g.circle_holes = {port, pin};
    return g;
  }
  std::vector<GateSpec> gates() const {
    GateSpec g;
    g.name = "port";
    g.hole = 0;
    g.drive = GateDrive::pressure;
    g.pressure = 1e5;
    return {g};
  }
};

TEST(SeedingHoleGate, NoWallsInsideTheGateHole) {
  const int layers = 3;
  const double dx = 1 * mm;
  const PortCase c;
  const Mold mold(c.geometry(), c.gates(), {});
  const Lattice lattice = make_lattice(mold, dx);
  const auto walls = seed_wall_particles(mold, lattice, layers);
  const std::size_t outline_band = (80 + 2 * layers) * (30 + 2 * layers) - 80 * 30;
  // The outline band and the pin's rings; the port is an opening.
  EXPECT_EQ(walls.size(), outline_band + circle_ring_particles(c.pin, dx, layers).size());
  EXPECT_EQ(count_if_points(walls, [&](Vec2 p) { return norm(p - c.port.centre) <= c.port.radius; }), 0);
  EXPECT_GT(count_if_points(walls, [&](Vec2 p) { return norm(p - c.pin.centre) <= c.pin.radius; }), 0);
  // The lattice variant leaves the port empty too.
  const auto lattice_walls = seed_wall_particles(mold, lattice, layers, CircleWalls::lattice);
  EXPECT_EQ(count_if_points(lattice_walls, [&](Vec2 p) { return norm(p - c.port.centre) <= c.port.radius; }), 0);
  EXPECT_GT(count_if_points(lattice_walls, [&](Vec2 p) { return norm(p - c.pin.centre) <= c.pin.radius; }), 0);
}

TEST(SeedingHoleGate, LatticeIgnoresHoleGates) {
  const PortCase c;
  const Lattice with_gate = make_lattice(Mold(c.geometry(), c.gates(), {}), 1 * mm);
  const Lattice without = make_lattice(Mold(c.geometry(), {}, {}), 1 * mm);
  EXPECT_EQ(with_gate.origin.x, without.origin.x);
  EXPECT_EQ(with_gate.origin.y, without.origin.y);
}

TEST(SeedingHoleGate, BufferRingsAtHalfSpacingsInsideTheHole) {
  const int layers = 3;
  const double dx = 1 * mm;
  const PortCase c;
  const Mold mold(c.geometry(), c.gates(), {});
  const Opening& gate = mold.gates().at(0);
  const auto buffer = seed_circle_gate_buffer(gate, dx, layers);
  std::size_t first = 0;
  for (int l = 0; l < layers; ++l) {
    const double r = c.port.radius - (l + 0.5) * dx;
    const auto n = static_cast<std::size_t>(std::lround(2 * std::numbers::pi * r / dx));
    ASSERT_LE(first + n, buffer.size());
    // Ring by ring from the gate inwards, evenly spaced about dx apart along the ring.
    for (std::size_t k = first; k < first + n; ++k) {
      EXPECT_NEAR(norm(buffer[k] - c.port.centre), r, 1e-12) << "ring " << l;
      EXPECT_NEAR(gate_depth(gate, buffer[k]), (l + 0.5) * dx, 1e-12);
      EXPECT_EQ(mold.gate_region(buffer[k], (layers + 1) * dx), 0);
      const Vec2 next = buffer[k + 1 < first + n ? k + 1 : first];
      EXPECT_NEAR(norm(next - buffer[k]), 2 * r * std::sin(std::numbers::pi / static_cast<double>(n)), 1e-12);
      EXPECT_NEAR(norm(next - buffer[k]), dx, 0.06 * dx);
    }
    first += n;
  }
  EXPECT_EQ(buffer.size(), first);
  // The same points as the rings a plain circle hole would have as walls, from either overload.
  const auto rings = circle_ring_particles(c.port, dx, layers);
  ASSERT_EQ(buffer.size(), rings.size());
  for (std::size_t k = 0; k < rings.size(); ++k) EXPECT_EQ(norm(buffer[k] - rings[k]), 0.0);
  EXPECT_EQ(seed_gate_buffer(gate, make_lattice(mold, dx), layers).size(), buffer.size());
  EXPECT_EQ(seed_gate_buffer(gate, dx, layers).size(), buffer.size());
  // A small hole: rings down to the centre, none at a radius <= 0.
  Opening small = gate;
  small.radius = 2 * mm;
  const auto few = seed_circle_gate_buffer(small, dx, 4);  // r = 1.5 mm (9 points), 0.5 mm (3 points)
  EXPECT_EQ(few.size(), 9u + 3u);
  EXPECT_THROW(seed_circle_gate_buffer(Opening{}, dx, 2), std::invalid_argument);
}

TEST(SeedingHoleGate, DepthAndInwardNormalOfBothKinds) {
  Opening segment;  // the left edge x = 0, resin to the right
  segment.from = {0, 0};
  segment.to = {0, 1 * cm};
  segment.tangent = {0, 1};
  segment.inward_normal = {1, 0};
  segment.width = 1 * cm;
  EXPECT_NEAR(gate_depth(segment, {-2 * mm, 5 * mm}), 2 * mm, 1e-15);
  EXPECT_NEAR(gate_depth(segment, {1 * mm, 50 * mm}), -1 * mm, 1e-15);  // ahead of the gate line
  EXPECT_EQ(gate_inward_normal(segment, {-2 * mm, 5 * mm}).x, 1.0);
  EXPECT_EQ(gate_inward_normal(segment, {-2 * mm, 5 * mm}).y, 0.0);

  Opening circle;
  circle.circle_hole = 0;
  circle.centre = {1 * cm, 1 * cm};
  circle.radius = 5 * mm;
  const Vec2 c = circle.centre;
  EXPECT_NEAR(gate_depth(circle, c + Vec2{3 * mm, 0}), 2 * mm, 1e-15);
  EXPECT_NEAR(gate_depth(circle, c + Vec2{0, 7 * mm}), -2 * mm, 1e-15);  // in the cavity
  EXPECT_NEAR(gate_depth(circle, c), 5 * mm, 1e-15);
  const Vec2 n = gate_inward_normal(circle, c + Vec2{3 * mm, 4 * mm});
  EXPECT_NEAR(n.x, 0.6, 1e-15);
  EXPECT_NEAR(n.y, 0.8, 1e-15);
  const Vec2 outside = gate_inward_normal(circle, c + Vec2{0, -9 * mm});  // radial, also beyond the circle
  EXPECT_NEAR(outside.x, 0.0, 1e-15);
  EXPECT_NEAR(outside.y, -1.0, 1e-15);
  EXPECT_EQ(gate_inward_normal(circle, c).x, 1.0);
  EXPECT_EQ(gate_inward_normal(circle, c).y, 0.0);
}

}  // namespace
}  // namespace lcmsph
