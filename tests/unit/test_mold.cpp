#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geometry/mold.hpp"

namespace lcmsph {
namespace {

constexpr double cm = 0.01;
constexpr double mm = 0.001;

Polygon scaled(std::vector<Vec2> pts, double scale) {
  for (Vec2& p : pts) p = scale * p;
  return {pts};
}

Polygon reversed(Polygon p) {
  std::reverse(p.points.begin(), p.points.end());
  return p;
}

Polygon rectangle(Vec2 lo, Vec2 hi) { return {{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}}; }

// The comb of the task description (counter-clockwise, in cm): five teeth, three round holes in
// the top band, a gate on the top edge and a vent under every tooth.
struct CombCase {
  MoldGeometry geometry;
  std::vector<GateSpec> gates;
  std::vector<VentSpec> vents;
};

CombCase comb_case() {
  CombCase c;
  c.geometry.outline =
      scaled({{0, 0}, {1, 0}, {1, 2.5}, {1.75, 2.5}, {1.75, 0}, {2.75, 0}, {2.75, 2.5}, {3.5, 2.5},
              {3.5, 0}, {4.5, 0}, {4.5, 2.5}, {5.25, 2.5}, {5.25, 0}, {6.25, 0}, {6.25, 2.5},
              {7, 2.5}, {7, 0}, {8, 0}, {8, 6}, {0, 6}},
             cm);
  for (double x : {2.0, 4.0, 6.0}) c.geometry.circle_holes.push_back({Vec2{x, 4.25} * cm, 0.6 * cm});
  c.gates.push_back({"inlet", Vec2{3.5, 6} * cm, Vec2{4.5, 6} * cm, -1, GateDrive::velocity, 0.01});
  const double teeth[][2] = {{0, 1}, {1.75, 2.75}, {3.5, 4.5}, {5.25, 6.25}, {7, 8}};
  int i = 0;
  for (const auto& t : teeth) {
    c.vents.push_back({"vent" + std::to_string(i++), Vec2{t[0], 0} * cm, Vec2{t[1], 0} * cm});
  }
  return c;
}

MoldGeometry plain_rectangle() {
  MoldGeometry g;
  g.outline = rectangle({0, 0}, {8 * cm, 3 * cm});
  return g;
}

bool has_key(const std::vector<GeometryProblem>& problems, const std::string& key) {
  return std::any_of(problems.begin(), problems.end(),
                     [&](const GeometryProblem& p) { return p.key == key; });
}

// A problem with this key whose message starts with `text` (all holes share the key "mold.hole").
bool has_problem(const std::vector<GeometryProblem>& problems, const std::string& key,
                 const std::string& text) {
  return std::any_of(problems.begin(), problems.end(), [&](const GeometryProblem& p) {
    return p.key == key && p.message.rfind(text, 0) == 0;
  });
}

std::string all_messages(const std::vector<GeometryProblem>& problems) {
  std::string text;
  for (const auto& p : problems) text += p.key + ": " + p.message + "\n";
  return text;
}

// ---------------------------------------------------------------------------------------------
// Mold

TEST(Mold, CavityAreaOfRectangleMinusCircle) {
  MoldGeometry g = plain_rectangle();
  g.circle_holes.push_back({{4 * cm, 1.5 * cm}, 1 * cm});
  const Mold mold(g, {}, {});
  EXPECT_NEAR(mold.cavity_area(), 24 * cm * cm - std::numbers::pi * cm * cm, 1e-15);
}

TEST(Mold, CavityAreaSubtractsPolygonHolesOfEitherOrientation) {
  MoldGeometry g = plain_rectangle();
  g.polygon_holes.push_back(rectangle({1 * cm, 1 * cm}, {2 * cm, 2 * cm}));
  g.polygon_holes.push_back(reversed(rectangle({3 * cm, 1 * cm}, {5 * cm, 2 * cm})));
  const Mold mold(g, {}, {});
  EXPECT_NEAR(mold.cavity_area(), 21 * cm * cm, 1e-15);
}

TEST(Mold, InsideCavityExcludesHoles) {
  MoldGeometry g = plain_rectangle();
  g.circle_holes.push_back({{4 * cm, 1.5 * cm}, 1 * cm});
  g.polygon_holes.push_back(rectangle({0.5 * cm, 0.5 * cm}, {1.5 * cm, 1.5 * cm}));
  const Mold mold(g, {}, {});
  EXPECT_TRUE(mold.inside_cavity({2.5 * cm, 1.5 * cm}));
  EXPECT_FALSE(mold.inside_cavity({4 * cm, 1.5 * cm}));       // circle centre
  EXPECT_FALSE(mold.inside_cavity({4.9 * cm, 1.5 * cm}));     // just inside the circle
  EXPECT_TRUE(mold.inside_cavity({5.1 * cm, 1.5 * cm}));      // just outside it
  EXPECT_FALSE(mold.inside_cavity({1 * cm, 1 * cm}));         // in the square hole
  EXPECT_FALSE(mold.inside_cavity({-0.1 * cm, 1 * cm}));      // outside the outline
}

TEST(Mold, DistanceToBoundaryIncludesHolesExactly) {
  MoldGeometry g = plain_rectangle();
  g.circle_holes.push_back({{4 * cm, 1.5 * cm}, 1 * cm});
  const Mold mold(g, {}, {});
  EXPECT_NEAR(mold.distance_to_boundary({4 * cm, 1.5 * cm}), 1 * cm, 1e-15);    // centre
  EXPECT_NEAR(mold.distance_to_boundary({5.3 * cm, 1.5 * cm}), 0.3 * cm, 1e-15);  // near circle
  EXPECT_NEAR(mold.distance_to_boundary({7.9 * cm, 1.5 * cm}), 0.1 * cm, 1e-15);  // near x = 8
  EXPECT_NEAR(mold.distance_to_boundary({-0.3 * cm, -0.4 * cm}), 0.5 * cm, 1e-15);  // corner
}

TEST(Mold, BoundingBox) {
  const Mold mold(comb_case().geometry, {}, {});
  EXPECT_DOUBLE_EQ(mold.lower().x, 0.0);
  EXPECT_DOUBLE_EQ(mold.lower().y, 0.0);
  EXPECT_DOUBLE_EQ(mold.upper().x, 8 * cm);
  EXPECT_DOUBLE_EQ(mold.upper().y, 6 * cm);
}

// The inward normal must be right for both outline orientations and both from/to orders.
TEST(Mold, GateNormalsPointIntoTheCavityForAnyOrientation) {
  for (bool clockwise : {false, true}) {
    for (bool flip_gate : {false, true}) {
      MoldGeometry g = plain_rectangle();
      if (clockwise) g.outline = reversed(g.outline);
      Vec2 from{8 * cm, 1 * cm}, to{8 * cm, 2 * cm};  // on the right edge
      if (flip_gate) std::swap(from, to);
      const Mold mold(g, {{"inlet", from, to, -1, GateDrive::velocity, 0.01}}, {{"out", {0, 0}, {0, 3 * cm}}});
      const Opening& gate = mold.gates().front();
      EXPECT_NEAR(gate.inward_normal.x, -1.0, 1e-15);
      EXPECT_NEAR(gate.inward_normal.y, 0.0, 1e-15);
      EXPECT_NEAR(gate.width, 1 * cm, 1e-15);
      EXPECT_NEAR(gate.tangent.y, flip_gate ? -1.0 : 1.0, 1e-15);
      const Vec2 mid = 0.5 * (gate.from + gate.to);
      EXPECT_TRUE(mold.inside_cavity(mid + 1 * mm * gate.inward_normal));
      EXPECT_FALSE(mold.inside_cavity(mid - 1 * mm * gate.inward_normal));
      const Opening& vent = mold.vents().front();
      EXPECT_NEAR(vent.inward_normal.x, 1.0, 1e-15);
      EXPECT_TRUE(mold.inside_cavity(0.5 * (vent.from + vent.to) + 1 * mm * vent.inward_normal));
    }
  }
}

TEST(Mold, CombGateNormalPointsDown) {
  const CombCase c = comb_case();
  for (const MoldGeometry& g : {c.geometry, MoldGeometry{reversed(c.geometry.outline), {},
                                                         c.geometry.circle_holes}}) {
    const Mold mold(g, c.gates, c.vents);
    const Opening& gate = mold.gates().front();
    EXPECT_NEAR(gate.inward_normal.x, 0.0, 1e-15);
    EXPECT_NEAR(gate.inward_normal.y, -1.0, 1e-15);
    for (const Opening& vent : mold.vents()) {
      EXPECT_NEAR(vent.inward_normal.y, 1.0, 1e-15) << vent.name;
      EXPECT_TRUE(mold.inside_cavity(0.5 * (vent.from + vent.to) + 1 * mm * vent.inward_normal));
    }
  }
}

TEST(Mold, OpeningRegionIsTheStripBehindTheOpening) {
  const Mold mold(plain_rectangle(), {{"inlet", {0, 1 * cm}, {0, 2 * cm}, -1, GateDrive::velocity, 0.01}},
                  {{"out", {8 * cm, 0}, {8 * cm, 3 * cm}}});
  const double depth = 3 * mm;
  EXPECT_EQ(mold.gate_region({-1 * mm, 1.5 * cm}, depth), 0);
  EXPECT_EQ(mold.gate_region({-2.9 * mm, 1.01 * cm}, depth), 0);
  EXPECT_EQ(mold.gate_region({-3.1 * mm, 1.5 * cm}, depth), -1);   // too deep
  EXPECT_EQ(mold.gate_region({-1 * mm, 0.9 * cm}, depth), -1);     // beside the gate
  EXPECT_EQ(mold.gate_region({1 * mm, 1.5 * cm}, depth), -1);      // inside the cavity
  EXPECT_EQ(mold.vent_region({8.1 * cm, 0.5 * cm}, depth), 0);
  EXPECT_EQ(mold.vent_region({-1 * mm, 1.5 * cm}, depth), -1);     // that is the gate's
}

TEST(Mold, MaxFlowLengthReachesTheFarthestCorner) {
  const Mold mold(plain_rectangle(), {{"inlet", {0, 1 * cm}, {0, 2 * cm}, -1, GateDrive::velocity, 0.01}}, {});
  EXPECT_NEAR(mold.max_flow_length(), std::hypot(8 * cm, 1 * cm), 1e-15);
  MoldGeometry tall;
  tall.outline = rectangle({0, 0}, {1 * cm, 10 * cm});
  tall.circle_holes.push_back({{0.5 * cm, 9 * cm}, 0.2 * cm});
  const Mold with_hole(tall, {{"inlet", {0, 0}, {1 * cm, 0}, -1, GateDrive::velocity, 0.01}}, {});
  EXPECT_NEAR(with_hole.max_flow_length(), 10 * cm, 1e-15);
}

TEST(Mold, RejectsWhatCannotBeBuilt) {
  MoldGeometry line;
  line.outline = {{{0, 0}, {1, 0}, {0, 0}}};
  EXPECT_THROW(Mold(line, {}, {}), std::invalid_argument);
  EXPECT_THROW(Mold(plain_rectangle(), {{"g", {0, 0}, {0, 0}, -1, GateDrive::velocity, 0.01}}, {}),
               std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Gates round a circle hole (a central injection port)

GateSpec hole_gate(const std::string& name, int hole, double pressure = 1e5) {
  GateSpec g;
  g.name = name;
  g.hole = hole;
  g.drive = GateDrive::pressure;
  g.pressure = pressure;
  return g;
}

// 8 x 3 cm with the port (circle hole 0, radius 5 mm) in the middle and a pin (circle hole 1) to its right.
MoldGeometry rectangle_with_port() {
  MoldGeometry g = plain_rectangle();
  g.circle_holes.push_back({{4 * cm, 1.5 * cm}, 0.5 * cm, "port"});
  g.circle_holes.push_back({{6.5 * cm, 1.5 * cm}, 0.3 * cm, "pin"});
  return g;
}

TEST(MoldHoleGate, OpeningIsTheWholeCircle) {
  const Mold mold(rectangle_with_port(), {hole_gate("inject", 0)}, {{"out", {8 * cm, 0}, {8 * cm, 3 * cm}}});
  const Opening& gate = mold.gates().at(0);
  EXPECT_TRUE(gate.is_circle());
  EXPECT_EQ(gate.name, "inject");
  EXPECT_EQ(gate.circle_hole, 0);
  EXPECT_EQ(gate.centre.x, 4 * cm);
  EXPECT_EQ(gate.centre.y, 1.5 * cm);
  EXPECT_EQ(gate.radius, 0.5 * cm);
  EXPECT_NEAR(gate.width, 2 * std::numbers::pi * 0.5 * cm, 1e-15);
  // from = to: a point on the circle; no tangent or normal of its own.
  EXPECT_NEAR(norm(gate.from - gate.centre), gate.radius, 1e-15);
  EXPECT_EQ(gate.from.x, gate.to.x);
  EXPECT_EQ(gate.from.y, gate.to.y);
  EXPECT_EQ(norm(gate.tangent), 0.0);
  EXPECT_EQ(norm(gate.inward_normal), 0.0);
  EXPECT_FALSE(mold.vents().at(0).is_circle());
}

TEST(MoldHoleGate, RegionIsTheBandInsideTheHole) {
  const Mold mold(rectangle_with_port(), {hole_gate("inject", 0)}, {{"out", {8 * cm, 0}, {8 * cm, 3 * cm}}});
  const Vec2 c{4 * cm, 1.5 * cm};
  const double depth = 3 * mm;
  for (double angle : {0.0, 1.0, 2.5, 4.0}) {
    const Vec2 direction{std::cos(angle), std::sin(angle)};
    EXPECT_EQ(mold.gate_region(c + 4.9 * mm * direction, depth), 0) << angle;   // 0.1 mm in
    EXPECT_EQ(mold.gate_region(c + 2.1 * mm * direction, depth), 0) << angle;   // 2.9 mm in
    EXPECT_EQ(mold.gate_region(c + 1.9 * mm * direction, depth), -1) << angle;  // 3.1 mm in: too deep
    EXPECT_EQ(mold.gate_region(c + 5.1 * mm * direction, depth), -1) << angle;  // in the cavity
  }
  EXPECT_EQ(mold.gate_region(c, depth), -1);
  EXPECT_EQ(mold.gate_region(c, 5 * mm), 0);                                 // the centre, 5 mm deep
  EXPECT_EQ(mold.gate_region({6.5 * cm + 2.9 * mm, 1.5 * cm}, depth), -1);   // in the pin: a wall hole
  EXPECT_EQ(mold.gate_region({-1 * mm, 1.5 * cm}, depth), -1);               // behind the outline
  EXPECT_EQ(mold.vent_region({8.1 * cm, 1.5 * cm}, depth), 0);
  EXPECT_EQ(mold.vent_region(c + 4.9 * mm * Vec2{1, 0}, depth), -1);
}

TEST(MoldHoleGate, MaxFlowLengthIsMeasuredFromTheCircle) {
  // The far corners are hypot(4, 1.5) cm from the centre, the radius less from the gate.
  const Mold mold(rectangle_with_port(), {hole_gate("inject", 0)}, {});
  EXPECT_NEAR(mold.max_flow_length(), std::hypot(4 * cm, 1.5 * cm) - 0.5 * cm, 1e-15);
  // The gate's own hole does not count (it would give the radius, 1 cm, here more than the 5.6 mm to
  // the corners).
  MoldGeometry square;
  square.outline = rectangle({0, 0}, {2.2 * cm, 2.2 * cm});
  square.circle_holes.push_back({{1.1 * cm, 1.1 * cm}, 1 * cm, "port"});
  EXPECT_NEAR(Mold(square, {hole_gate("g", 0)}, {}).max_flow_length(), std::hypot(1.1, 1.1) * cm - 1 * cm, 1e-15);
  MoldGeometry tall;
  tall.outline = rectangle({0, 0}, {1 * cm, 10 * cm});
  tall.circle_holes.push_back({{0.5 * cm, 1 * cm}, 0.2 * cm, "port"});
  tall.circle_holes.push_back({{0.5 * cm, 9.5 * cm}, 0.2 * cm});
  // Top corners: hypot(0.5, 9) - 0.2 cm; the far side of the top hole, 8.5 - 0.2 + 0.2 cm, is nearer.
  EXPECT_NEAR(Mold(tall, {hole_gate("g", 0)}, {}).max_flow_length(), std::hypot(0.5, 9.0) * cm - 0.2 * cm, 1e-15);
}

TEST(MoldHoleGate, SegmentGatesAndHoleGatesTogether) {
  GateSpec side;
  side.name = "side";
  side.from = {0, 1 * cm};
  side.to = {0, 2 * cm};
  side.velocity = 0.01;
  const Mold mold(rectangle_with_port(), {side, hole_gate("inject", 0)}, {});
  ASSERT_EQ(mold.gates().size(), 2u);
  EXPECT_FALSE(mold.gates()[0].is_circle());
  EXPECT_NEAR(mold.gates()[0].width, 1 * cm, 1e-15);
  EXPECT_TRUE(mold.gates()[1].is_circle());
  EXPECT_EQ(mold.gate_region({-1 * mm, 1.5 * cm}, 3 * mm), 0);
  EXPECT_EQ(mold.gate_region({4 * cm + 4 * mm, 1.5 * cm}, 3 * mm), 1);
  // Each point's farthest gate distance, then the max: the right corners from the side gate.
  EXPECT_NEAR(mold.max_flow_length(), std::hypot(8 * cm, 1 * cm), 1e-15);
}

TEST(MoldHoleGate, RejectsAHoleThatDoesNotExist) {
  EXPECT_THROW(Mold(rectangle_with_port(), {hole_gate("g", 2)}, {}), std::invalid_argument);
}

TEST(CheckGeometry, HoleGateValidatesClean) {
  const std::vector<VentSpec> vents{{"out", {8 * cm, 0}, {8 * cm, 3 * cm}}};
  GateSpec side;
  side.name = "side";
  side.from = {0, 1 * cm};
  side.to = {0, 2 * cm};
  side.velocity = 0.01;
  const auto problems = check_geometry(rectangle_with_port(), {hole_gate("inject", 0), side}, vents, 1 * mm);
  EXPECT_TRUE(problems.empty()) << all_messages(problems);
}

TEST(CheckGeometry, HoleGateNeedsARadiusOfTwoSpacings) {
  // The pin: radius 3 mm, fine at 1.5 mm, too small at 1.6 mm (the hole itself is resolved).
  const std::vector<GateSpec> gates{hole_gate("pin", 1)};
  EXPECT_TRUE(check_geometry(rectangle_with_port(), gates, {}, 1.5 * mm).empty());
  const auto problems = check_geometry(rectangle_with_port(), gates, {}, 1.6 * mm);
  ASSERT_EQ(problems.size(), 1u) << all_messages(problems);
  EXPECT_EQ(problems[0].key, "gate.pin");
  EXPECT_EQ(problems[0].message,
            "gate 'pin' runs round circle hole 1 'pin' (centre (0.065, 0.015), radius 0.003), whose radius is "
            "less than 2 particle spacings (0.0032 m): refine sph.spacing or enlarge the hole");
}

TEST(CheckGeometry, AHoleIsTheGateOfOneGateOnly) {
  const auto problems =
      check_geometry(rectangle_with_port(), {hole_gate("a", 0), hole_gate("b", 1), hole_gate("c", 0)}, {}, 1 * mm);
  ASSERT_EQ(problems.size(), 1u) << all_messages(problems);
  EXPECT_EQ(problems[0].key, "gate.c");
  EXPECT_NE(problems[0].message.find("already the boundary of gate 'a'"), std::string::npos) << problems[0].message;
}

TEST(CheckGeometry, HoleGateOnAMissingOrBrokenHole) {
  auto problems = check_geometry(rectangle_with_port(), {hole_gate("g", 5)}, {}, 1 * mm);
  ASSERT_EQ(problems.size(), 1u) << all_messages(problems);
  EXPECT_EQ(problems[0].key, "gate.g");
  EXPECT_NE(problems[0].message.find("does not exist"), std::string::npos) << problems[0].message;
  // A hole outside the outline gets its own message, not a second one about the gate.
  MoldGeometry g = rectangle_with_port();
  g.circle_holes[0].centre.x = 20 * cm;
  problems = check_geometry(g, {hole_gate("g", 0)}, {}, 1 * mm);
  ASSERT_EQ(problems.size(), 1u) << all_messages(problems);
  EXPECT_EQ(problems[0].key, "mold.hole");
}

// ---------------------------------------------------------------------------------------------
// check_geometry

TEST(CheckGeometry, CombValidatesClean) {
  const CombCase c = comb_case();
  const auto problems = check_geometry(c.geometry, c.gates, c.vents, 1 * mm);
  EXPECT_TRUE(problems.empty()) << all_messages(problems);
}

TEST(CheckGeometry, RectangleWithCircleValidatesCleanInBothOrientations) {
  MoldGeometry g = plain_rectangle();
  g.circle_holes.push_back({{4 * cm, 1.5 * cm}, 1 * cm});
  const std::vector<GateSpec> gates{{"inlet", {0, 2 * cm}, {0, 1 * cm}, -1, GateDrive::velocity, 0.01}};
  const std::vector<VentSpec> vents{{"out", {8 * cm, 0}, {8 * cm, 3 * cm}}};
  EXPECT_TRUE(check_geometry(g, gates, vents, 1 * mm).empty());
  g.outline = reversed(g.outline);
  EXPECT_TRUE(check_geometry(g, gates, vents, 1 * mm).empty());
}

TEST(CheckGeometry, GateOffTheBoundary) {
  const CombCase c = comb_case();
  std::vector<GateSpec> gates{{"inlet", Vec2{3.5, 5.9} * cm, Vec2{4.5, 5.9} * cm, -1, GateDrive::velocity, 0.01}};
  auto problems = check_geometry(c.geometry, gates, c.vents, 1 * mm);
  ASSERT_EQ(problems.size(), 1u) << all_messages(problems);
  EXPECT_EQ(problems[0].key, "gate.inlet");
  // Across a corner: each end on an edge, but not on the same straight edge.
  gates = {{"corner", Vec2{7.5, 6} * cm, Vec2{8, 5.5} * cm, -1, GateDrive::velocity, 0.01}};
  problems = check_geometry(c.geometry, gates, c.vents, 1 * mm);
  EXPECT_TRUE(has_key(problems, "gate.corner")) << all_messages(problems);
  // A vent off the boundary too.
  std::vector<VentSpec> vents{{"hanging", Vec2{4, 1} * cm, Vec2{4, 2} * cm}};
  EXPECT_TRUE(has_key(check_geometry(c.geometry, c.gates, vents, 1 * mm), "vent.hanging"));
}

TEST(CheckGeometry, GateWithinToleranceOfTheEdgeIsAccepted) {
  const CombCase c = comb_case();
  const std::vector<GateSpec> gates{
      {"inlet", {3.5 * cm, 6 * cm + 1e-10}, {4.5 * cm, 6 * cm}, -1, GateDrive::velocity, 0.01}};
  EXPECT_TRUE(check_geometry(c.geometry, gates, c.vents, 1 * mm).empty());
}

TEST(CheckGeometry, SelfIntersectingOutlineNamesTheEdges) {
  MoldGeometry g;
  g.outline = {{{0, 0}, {0.05, 0.05}, {0.05, 0}, {0, 0.05}}};  // bow tie
  const auto problems = check_geometry(g, {}, {}, 1 * mm);
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems[0].key, "mold.outline");
  EXPECT_NE(problems[0].message.find("edge 0"), std::string::npos) << problems[0].message;
  EXPECT_NE(problems[0].message.find("edge 2"), std::string::npos) << problems[0].message;
}

TEST(CheckGeometry, DegenerateOutlines) {
  MoldGeometry two_points;
  two_points.outline = {{{0, 0}, {0.05, 0}, {0, 0}}};
  auto problems = check_geometry(two_points, {}, {}, 1 * mm);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].key, "mold.outline");
  MoldGeometry collinear;
  collinear.outline = {{{0, 0}, {0.05, 0}, {0.1, 0}}};
  problems = check_geometry(collinear, {}, {}, 1 * mm);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].message.find("no area"), std::string::npos);
}

TEST(CheckGeometry, HolesOutsideOrCrossing) {
  MoldGeometry g = plain_rectangle();
  g.circle_holes.push_back({{10 * cm, 1.5 * cm}, 0.5 * cm});  // outside
  g.circle_holes.push_back({{7.8 * cm, 1.5 * cm}, 0.5 * cm}); // crosses x = 8
  g.circle_holes.push_back({{4 * cm, 1.5 * cm}, 0.5 * cm});   // fine
  g.polygon_holes.push_back(rectangle({9 * cm, 1 * cm}, {10 * cm, 2 * cm}));    // outside
  g.polygon_holes.push_back(rectangle({-1 * cm, 1 * cm}, {1 * cm, 2 * cm}));    // crosses x = 0
  g.polygon_holes.push_back(rectangle({1.5 * cm, 1 * cm}, {2.5 * cm, 2 * cm})); // fine
  const auto problems = check_geometry(g, {}, {}, 1 * mm);
  EXPECT_EQ(problems.size(), 4u) << all_messages(problems);
  EXPECT_TRUE(has_problem(problems, "mold.hole", "circle hole 0"));
  EXPECT_TRUE(has_problem(problems, "mold.hole", "circle hole 1"));
  EXPECT_TRUE(has_problem(problems, "mold.hole", "polygon hole 0"));
  EXPECT_TRUE(has_problem(problems, "mold.hole", "polygon hole 1"));
}

TEST(CheckGeometry, HolesOverlappingEachOther) {
  MoldGeometry g = plain_rectangle();
  g.circle_holes.push_back({{2 * cm, 1.5 * cm}, 0.5 * cm});
  g.circle_holes.push_back({{2.8 * cm, 1.5 * cm}, 0.5 * cm});   // overlaps circle 0
  g.circle_holes.push_back({{6 * cm, 1.5 * cm}, 0.2 * cm});     // inside polygon hole 0
  g.polygon_holes.push_back(rectangle({5 * cm, 1 * cm}, {7 * cm, 2 * cm}));
  g.polygon_holes.push_back(rectangle({6.5 * cm, 0.5 * cm}, {7.5 * cm, 1.5 * cm}));  // crosses 0
  const auto problems = check_geometry(g, {}, {}, 1 * mm);
  EXPECT_EQ(problems.size(), 3u) << all_messages(problems);
  EXPECT_TRUE(has_problem(problems, "mold.hole", "circle hole 1"));
  EXPECT_TRUE(has_problem(problems, "mold.hole", "circle hole 2"));
  EXPECT_TRUE(has_problem(problems, "mold.hole", "polygon hole 1"));
}

TEST(CheckGeometry, GateTooNarrowForTheSpacing) {
  const CombCase c = comb_case();
  // 1.5 mm wide
  std::vector<GateSpec> gates{{"inlet", Vec2{3.9, 6} * cm, Vec2{4.05, 6} * cm, -1, GateDrive::velocity, 0.01}};
  const auto problems = check_geometry(c.geometry, gates, c.vents, 1 * mm);
  ASSERT_EQ(problems.size(), 1u) << all_messages(problems);
  EXPECT_EQ(problems[0].key, "gate.inlet");
  EXPECT_TRUE(check_geometry(c.geometry, gates, c.vents, 0.5 * mm).empty());
}

TEST(CheckGeometry, SpacingTooCoarseForHolesAndCavity) {
  const CombCase c = comb_case();
  // 7 mm: holes of radius 6 mm are not resolved, nor is the 1 cm gate (needs 14 mm).
  auto problems = check_geometry(c.geometry, c.gates, c.vents, 7 * mm);
  EXPECT_TRUE(has_problem(problems, "mold.hole", "circle hole 0")) << all_messages(problems);
  EXPECT_TRUE(has_key(problems, "gate.inlet"));
  MoldGeometry tiny;
  tiny.outline = rectangle({0, 0}, {3 * mm, 3 * mm});  // 9 particles at 1 mm
  problems = check_geometry(tiny, {}, {}, 1 * mm);
  EXPECT_TRUE(has_key(problems, "sph.spacing")) << all_messages(problems);
  EXPECT_TRUE(has_key(check_geometry(c.geometry, c.gates, c.vents, 0.0), "sph.spacing"));
}

TEST(CheckGeometry, ZeroLengthAndOverlappingOpenings) {
  const CombCase c = comb_case();
  std::vector<GateSpec> gates = c.gates;
  gates.push_back({"dot", Vec2{1, 6} * cm, Vec2{1, 6} * cm, -1, GateDrive::velocity, 0.01});
  // "overlap" shares 1 mm with the inlet; "adjacent" touches it at a point.
  gates.push_back({"overlap", Vec2{4.4, 6} * cm, Vec2{5, 6} * cm, -1, GateDrive::velocity, 0.01});
  gates.push_back({"adjacent", Vec2{5, 6} * cm, Vec2{6, 6} * cm, -1, GateDrive::velocity, 0.01});
  std::vector<VentSpec> vents = c.vents;
  vents.push_back({"dup", Vec2{0.5, 0} * cm, Vec2{0.2, 0} * cm});          // inside vent0
  const auto problems = check_geometry(c.geometry, gates, vents, 1 * mm);
  EXPECT_EQ(problems.size(), 3u) << all_messages(problems);
  EXPECT_TRUE(has_key(problems, "gate.dot"));
  EXPECT_TRUE(has_key(problems, "gate.overlap"));
  EXPECT_TRUE(has_key(problems, "vent.dup"));
}

}  // namespace
}  // namespace lcmsph
