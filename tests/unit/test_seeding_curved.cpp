// Seeding of curved walls and of polygons with holes: the cavity nodes fill the cavity, nothing
// overlaps, and the wall band has neither gaps nor a shallow spot anywhere along the boundary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "geometry/polygon.hpp"
#include "geometry/seeding.hpp"

namespace lcmsph {
namespace {

constexpr double cm = 0.01;
constexpr double mm = 0.001;
constexpr double dx = 1 * mm;
constexpr int kLayers = 3;  // ceil(2h / dx) for h = 1.5 dx, the default
constexpr double kInf = std::numeric_limits<double>::infinity();

Polygon polygon_cm(const std::vector<Vec2>& points) {
  Polygon p;
  for (const Vec2 q : points) p.points.push_back(cm * q);
  return p;
}

// Points binned in square cells of one spacing, for nearest-neighbour queries within a few cells.
class PointIndex {
 public:
  explicit PointIndex(const std::vector<Vec2>& points) : points_(points) {
    for (std::size_t k = 0; k < points.size(); ++k) cells_[cell_of(points[k])].push_back(k);
  }
  // Distance from q to the nearest point within `reach` (kInf if none), skipping index `skip`.
  double nearest(Vec2 q, double reach, std::size_t skip = kNone) const {
    double best = kInf;
    const auto [ci, cj] = cell_of(q);
    const long n = static_cast<long>(std::ceil(reach / dx));
    for (long j = cj - n; j <= cj + n; ++j) {
      for (long i = ci - n; i <= ci + n; ++i) {
        const auto found = cells_.find({i, j});
        if (found == cells_.end()) continue;
        for (const std::size_t k : found->second) {
          if (k != skip) best = std::min(best, norm(points_[k] - q));
        }
      }
    }
    return best <= reach ? best : kInf;
  }
  // The smallest distance between two of the points.
  double min_pair_distance() const {
    double best = kInf;
    for (std::size_t k = 0; k < points_.size(); ++k) best = std::min(best, nearest(points_[k], 2 * dx, k));
    return best;
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  static std::pair<long, long> cell_of(Vec2 p) {
    return {static_cast<long>(std::floor(p.x / dx)), static_cast<long>(std::floor(p.y / dx))};
  }
  std::vector<Vec2> points_;
  std::map<std::pair<long, long>, std::vector<std::size_t>> cells_;
};

// A point on the cavity boundary, with the unit normal pointing out of the cavity into the wall
// (the solid behind it) and how far the solid reaches along it at most.
struct BoundarySample {
  Vec2 point;
  Vec2 into_wall;
  double solid_depth = kInf;
  bool near_acute_tip = false;  // within 1.5 dx of a corner where the solid is narrower than 90 deg
};

constexpr double kSampleStep = 0.05 * dx;

// Corners where the solid comes to a point sharper than a right angle: convex corners of a hole,
// reflex corners of the outline, with the two edges making an angle below 90 degrees.
std::vector<Vec2> acute_solid_tips(const Polygon& polygon, bool is_hole) {
  std::vector<Vec2> tips;
  const double orientation = signed_area(polygon) > 0.0 ? 1.0 : -1.0;
  const std::size_t n = polygon.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 before = polygon.points[(i + n - 1) % n], at = polygon.points[i], after = polygon.points[(i + 1) % n];
    const bool convex = orientation * cross(at - before, after - at) > 0.0;
    if (dot(before - at, after - at) > 0.0 && convex == is_hole) tips.push_back(at);
  }
  return tips;
}

void sample_polygon(const Polygon& polygon, bool is_hole, std::vector<BoundarySample>& out) {
  const double orientation = signed_area(polygon) > 0.0 ? 1.0 : -1.0;  // interior left of the edges
  const std::vector<Vec2> tips = acute_solid_tips(polygon, is_hole);
  auto near_tip = [&](Vec2 p) {
    return std::any_of(tips.begin(), tips.end(), [&](Vec2 t) { return norm(p - t) <= 1.5 * dx; });
  };
  for (std::size_t e = 0; e < polygon.points.size(); ++e) {
    const Vec2 a = edge_start(polygon, e), b = edge_end(polygon, e);
    const double length = norm(b - a);
    const Vec2 t = (1.0 / length) * (b - a);
    const Vec2 into_polygon = orientation * Vec2{-t.y, t.x};
    const Vec2 into_wall = is_hole ? into_polygon : -1.0 * into_polygon;
    const int n = static_cast<int>(std::ceil(length / kSampleStep));
    for (int k = 0; k <= n; ++k) {
      const Vec2 p = a + (length * k / n) * t;
      out.push_back({p, into_wall, kInf, near_tip(p)});
    }
  }
}

void sample_circle(const Circle& c, std::vector<BoundarySample>& out) {
  const int n = static_cast<int>(std::ceil(2 * std::numbers::pi * c.radius / kSampleStep));
  for (int k = 0; k < n; ++k) {
    const double angle = 2 * std::numbers::pi * k / n;
    const Vec2 outward{std::cos(angle), std::sin(angle)};
    out.push_back({c.centre + c.radius * outward, -1.0 * outward, c.radius});
  }
}

std::vector<BoundarySample> sample_boundary(const Mold& mold) {
  std::vector<BoundarySample> samples;
  sample_polygon(mold.outline(), false, samples);
  for (const Polygon& hole : mold.polygon_holes()) sample_polygon(hole, true, samples);
  for (const Circle& c : mold.circle_holes()) sample_circle(c, samples);
  return samples;
}

bool on_opening(const Mold& mold, Vec2 p) {
  auto on = [&](const Opening& o) { return distance_point_segment(p, o.from, o.to) < 1e-9 * dx; };
  return std::any_of(mold.gates().begin(), mold.gates().end(), on) ||
         std::any_of(mold.vents().begin(), mold.vents().end(), on);
}

bool in_opening_region(const Mold& mold, Vec2 p) {
  const double depth = (kLayers + 1) * dx;
  return mold.gate_region(p, depth) >= 0 || mold.vent_region(p, depth) >= 0;
}

// Everything the tests below assert on, measured once per mold.
struct SeedingMeasures {
  double node_area = 0.0;           // cavity nodes * dx^2
  double cavity_area = 0.0;         // Mold::cavity_area()
  double min_cavity_to_wall = kInf;
  double min_wall_to_wall = kInf;
  double max_wall_gap = 0.0;        // boundary point (off the openings) -> nearest wall particle
  double max_cavity_gap = 0.0;      // boundary point -> nearest cavity node
  double max_band_gap = 0.0;        // point (k + 0.5) dx behind the boundary -> nearest wall particle
  double max_tip_wall_gap = 0.0;    // the wall gap within 1.5 dx of acute solid tips (not in the above)
  Vec2 wall_gap_at, cavity_gap_at, band_gap_at;  // where the maxima are
  long band_probes = 0;
  long samples = 0;
  long walls_in_circles_off_rings = 0;  // wall particles in a circle hole not on one of its rings
  long ring_particles_in_cavity = 0;

  void print(const char* name) const {
    std::printf("[ measured ] %s: nodes*dx^2/area = %.5f, min cavity-wall %.4f dx, min wall-wall %.4f dx, "
                "max wall gap %.4f dx, max cavity gap %.4f dx, max band gap %.4f dx (%ld probes, %ld samples), "
                "max wall gap at acute tips %.4f dx\n",
                name, node_area / cavity_area, min_cavity_to_wall / dx, min_wall_to_wall / dx, max_wall_gap / dx,
                max_cavity_gap / dx, max_band_gap / dx, band_probes, samples, max_tip_wall_gap / dx);
    std::printf("[ measured ] %s: worst wall gap at (%.4f, %.4f) mm, cavity gap at (%.4f, %.4f) mm, band gap at "
                "(%.4f, %.4f) mm\n", name, wall_gap_at.x / mm, wall_gap_at.y / mm, cavity_gap_at.x / mm,
                cavity_gap_at.y / mm, band_gap_at.x / mm, band_gap_at.y / mm);
  }
};

void keep_max(double& max, Vec2& at, double value, Vec2 where) {
  if (value > max) max = value, at = where;
}

bool on_a_ring(const Circle& c, Vec2 p) {
  const double rho = norm(p - c.centre);
  if (rho < 1e-12) return true;  // a ring of one point, at the centre
  for (int k = 0; k < kLayers; ++k) {
    if (std::abs(rho - (c.radius - (k + 0.5) * dx)) < 1e-9 * dx) return true;
  }
  return false;
}

void measure_circles(const Mold& mold, const std::vector<Vec2>& walls, SeedingMeasures& m) {
  for (const Vec2 p : walls) {
    for (const Circle& c : mold.circle_holes()) {
      if (norm(p - c.centre) <= c.radius && !on_a_ring(c, p)) ++m.walls_in_circles_off_rings;
    }
  }
  for (const Circle& c : mold.circle_holes()) {
    for (const Vec2 p : circle_ring_particles(c, dx, kLayers)) {
      if (mold.inside_cavity(p) || norm(p - c.centre) >= c.radius) ++m.ring_particles_in_cavity;
    }
  }
}

// The probes behind a boundary point: depths (k + 0.5) dx, k < layers, that lie in the solid
// (outside the cavity, off the openings, and for a circle at least half a spacing from the centre:
// the rings leave at most a disc of radius dx / 2 there, less than one particle's area).
void measure_band(const Mold& mold, const BoundarySample& s, const PointIndex& walls, SeedingMeasures& m) {
  for (int k = 0; k < kLayers; ++k) {
    const double depth = (k + 0.5) * dx;
    if (depth > s.solid_depth - 0.5 * dx) break;
    const Vec2 probe = s.point + depth * s.into_wall;
    // Only probes that are `depth` from the whole boundary (not those near a corner that run
    // along another edge) and in the solid.
    if (mold.distance_to_boundary(probe) < depth * (1 - 1e-9)) continue;
    if (mold.inside_cavity(probe) || in_opening_region(mold, probe)) continue;
    keep_max(m.max_band_gap, m.band_gap_at, walls.nearest(probe, 3 * dx), probe);
    ++m.band_probes;
  }
}

SeedingMeasures measure_seeding(const Mold& mold) {
  SeedingMeasures m;
  const Lattice lattice = make_lattice(mold, dx);
  const std::vector<Vec2> nodes = seed_cavity_nodes(mold, lattice);
  const std::vector<Vec2> walls = seed_wall_particles(mold, lattice, kLayers);
  m.node_area = static_cast<double>(nodes.size()) * dx * dx;
  m.cavity_area = mold.cavity_area();
  const PointIndex wall_index(walls), node_index(nodes);
  for (const Vec2 p : nodes) m.min_cavity_to_wall = std::min(m.min_cavity_to_wall, wall_index.nearest(p, 2 * dx));
  m.min_wall_to_wall = wall_index.min_pair_distance();
  for (const BoundarySample& s : sample_boundary(mold)) {
    ++m.samples;
    keep_max(m.max_cavity_gap, m.cavity_gap_at, node_index.nearest(s.point, 3 * dx), s.point);
    if (on_opening(mold, s.point)) continue;
    if (s.near_acute_tip) {
      m.max_tip_wall_gap = std::max(m.max_tip_wall_gap, wall_index.nearest(s.point, 3 * dx));
      continue;
    }
    keep_max(m.max_wall_gap, m.wall_gap_at, wall_index.nearest(s.point, 3 * dx), s.point);
    measure_band(mold, s, wall_index, m);
  }
  measure_circles(mold, walls, m);
  return m;
}

// Largest distance from the circle to the nearest point of its outermost ring (radius r0 = R - dx/2,
// n0 points): half-way between two ring points, sqrt(R^2 + r0^2 - 2 R r0 cos(pi / n0)).
double ring_gap_bound(const Circle& c) {
  const double r0 = c.radius - 0.5 * dx;
  const double n0 = std::max(1.0, std::round(2 * std::numbers::pi * r0 / dx));
  return std::sqrt(c.radius * c.radius + r0 * r0 - 2 * c.radius * r0 * std::cos(std::numbers::pi / n0));
}

// The bounds every mold must meet:
// - cavity nodes at least dx / 2 from any wall particle: lattice walls are other lattice nodes (dx
//   away), and ring k lies (k + 0.5) dx inside its circle, so at least dx / 2 from any point outside;
// - wall particles at least dx / 2 apart: lattice nodes are dx apart, rings dx apart radially, the
//   points of one ring at least dx / 2 apart (circle_ring_particles), and lattice walls lie outside
//   the circles, at least dx / 2 from the rings;
// - every point k + 1/2 spacings behind the boundary (k < layers) within 0.75 dx of a wall particle:
//   behind an axis-parallel edge the nearest lattice node is at most dx / 2 off in each direction
//   (sqrt(2) / 2 dx) and still behind the edge and in the band; on a ring the probe lies on the ring,
//   at most half a point spacing (about 0.52 dx at most) from a ring point; behind the slanted edges
//   of the polygon test it is measured (0.72 dx), not proven.
void expect_common_bounds(const SeedingMeasures& m) {
  EXPECT_NEAR(m.node_area / m.cavity_area, 1.0, 0.01);
  EXPECT_GE(m.min_cavity_to_wall, 0.5 * dx * (1 - 1e-9));
  EXPECT_GE(m.min_wall_to_wall, 0.5 * dx * (1 - 1e-9));
  EXPECT_LE(m.max_band_gap, 0.75 * dx);
  EXPECT_GT(m.band_probes, m.samples);
  EXPECT_EQ(m.walls_in_circles_off_rings, 0);
  EXPECT_EQ(m.ring_particles_in_cavity, 0);
}

// A lattice whose first wall row lies delta behind an axis-parallel edge leaves the edge within
// sqrt(delta^2 + (dx/2)^2) of a wall node (the node is at most half a spacing off along the edge).
double axis_edge_gap_bound(double delta) { return std::sqrt(delta * delta + 0.25 * dx * dx); }

// The cavity side of a curved or slanted boundary: the cavity nodes are lattice nodes in front of
// the boundary, and the lattice cell around a boundary point has a corner strictly in front of the
// tangent line there (a line through a square has corners on both sides), which for a circle hole
// lies outside the circle; the farthest such a corner can be is sqrt(5)/2 dx (the line crossing two
// opposite sides of the cell, the point in the middle of the far crossing).
const double kCurvedCavityGap = std::sqrt(5.0) / 2 * dx;

TEST(SeedingCurved, SquareWithOneCircleHole) {
  MoldGeometry g;
  g.outline = polygon_cm({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  g.circle_holes.push_back({Vec2{19.37, 21.13} * mm, 7.3 * dx});
  const Mold mold(g, {}, {});
  const SeedingMeasures m = measure_seeding(mold);
  m.print("square, one circle r = 7.3 dx");
  expect_common_bounds(m);
  // Nodes half a spacing from the edges; the ring gap of a 7.3 dx circle is about 0.71 dx.
  EXPECT_LE(m.max_wall_gap, std::max(axis_edge_gap_bound(0.5 * dx), ring_gap_bound(g.circle_holes[0])) + 1e-12);
  EXPECT_LE(m.max_cavity_gap, kCurvedCavityGap);
}

TEST(SeedingCurved, SquareWithCircleHolesOfSeveralSizesCloseTogether) {
  MoldGeometry g;
  g.outline = polygon_cm({{0, 0}, {6, 0}, {6, 4}, {0, 4}});
  const Circle big{Vec2{20.37, 20.11} * mm, 12.7 * dx};
  const Circle mid{big.centre + Vec2{12.7 + 1.3 + 6.0, 0.4} * mm, 6.0 * dx};  // 1.3 dx from big
  const Circle small_near_edge{Vec2{60 - 1.4 - 2.3, 9.71} * mm, 2.3 * dx};    // 1.4 dx from the edge
  const Circle small_free{Vec2{10.43, 33.62} * mm, 2.3 * dx};
  g.circle_holes = {big, mid, small_near_edge, small_free};
  ASSERT_TRUE(check_geometry(g, {}, {}, dx).empty());
  const Mold mold(g, {}, {});
  const SeedingMeasures m = measure_seeding(mold);
  m.print("square, circles r = 12.7, 6, 2.3, 2.3 dx");
  expect_common_bounds(m);
  double ring_bound = 0.0;
  for (const Circle& c : g.circle_holes) ring_bound = std::max(ring_bound, ring_gap_bound(c));
  EXPECT_LE(m.max_wall_gap, std::max(axis_edge_gap_bound(0.5 * dx), ring_bound) + 1e-12);  // 0.77 dx
  EXPECT_LE(m.max_cavity_gap, kCurvedCavityGap);
}

TEST(SeedingCurved, PolygonWithSlantedPolygonHoles) {
  MoldGeometry g;
  g.outline = polygon_cm({{0, 0}, {6, 0}, {6, 3}, {3, 3}, {3, 5}, {0, 5}});  // an L
  // A square of side 1.2 cm turned by 30 degrees, and a triangle.
  Polygon square;
  const Vec2 centre = Vec2{1.53, 1.47} * cm;
  for (int k = 0; k < 4; ++k) {
    const double angle = std::numbers::pi / 6 + k * std::numbers::pi / 2;
    square.points.push_back(centre + (0.6 * std::sqrt(2.0) * cm) * Vec2{std::cos(angle + std::numbers::pi / 4),
                                                                        std::sin(angle + std::numbers::pi / 4)});
  }
  g.polygon_holes = {square, polygon_cm({{4.0, 0.6}, {5.4, 0.9}, {4.6, 2.2}}), polygon_cm({{1.0, 3.4}, {1.0, 4.3}, {2.1, 3.4}})};
  ASSERT_TRUE(check_geometry(g, {}, {}, dx).empty());
  const Mold mold(g, {}, {});
  const SeedingMeasures m = measure_seeding(mold);
  m.print("L outline, slanted polygon holes");
  expect_common_bounds(m);
  // Slanted edges: the lattice cell around a boundary point has a corner behind the edge and one in
  // front of it, at most sqrt(5)/2 dx away (kCurvedCavityGap's argument, on both sides).
  EXPECT_LE(m.max_wall_gap, kCurvedCavityGap);
  EXPECT_LE(m.max_cavity_gap, kCurvedCavityGap);
  // A limitation of lattice walls: a tip of the solid sharper than a right angle (here the triangles'
  // corners, 39 to 70 degrees) holds no lattice node near its point; the nearest wall node can be
  // more than a spacing away from the point (1.58 dx at the 52 degree corner).
  EXPECT_GT(m.max_tip_wall_gap, 0.0);
  EXPECT_LE(m.max_tip_wall_gap, 2.0 * dx);
}

MoldGeometry comb_geometry() {
  MoldGeometry g;
  g.outline = polygon_cm({{0, 0}, {1, 0}, {1, 2.5}, {1.75, 2.5}, {1.75, 0}, {2.75, 0}, {2.75, 2.5}, {3.5, 2.5},
                          {3.5, 0}, {4.5, 0}, {4.5, 2.5}, {5.25, 2.5}, {5.25, 0}, {6.25, 0}, {6.25, 2.5},
                          {7, 2.5}, {7, 0}, {8, 0}, {8, 6}, {0, 6}});
  for (double x : {2.0, 4.0, 6.0}) g.circle_holes.push_back({Vec2{x, 4.25} * cm, 0.6 * cm});
  return g;
}

std::vector<VentSpec> comb_vents() {
  std::vector<VentSpec> vents;
  int k = 1;
  for (double x0 : {0.0, 1.75, 3.5, 5.25, 7.0}) {
    vents.push_back({"branch" + std::to_string(k++), Vec2{x0, 0} * cm, Vec2{x0 + 1, 0} * cm});
  }
  return vents;
}

TEST(SeedingCurved, CombMold) {
  const MoldGeometry g = comb_geometry();
  const Mold mold(g, {{"centre", Vec2{3.5, 6} * cm, Vec2{4.5, 6} * cm, -1, GateDrive::velocity, 0.05}}, comb_vents());
  const SeedingMeasures m = measure_seeding(mold);
  m.print("comb mold");
  expect_common_bounds(m);
  // The vertical edges lie on whole and half millimetres: the nodes sit a quarter spacing from all
  // of them, so the first wall row is dx/4 or 3dx/4 behind an edge.
  EXPECT_LE(m.max_wall_gap, std::max(axis_edge_gap_bound(0.75 * dx), ring_gap_bound(g.circle_holes[0])) + 1e-12);
  EXPECT_LE(m.max_cavity_gap, kCurvedCavityGap);  // at the circles; axis_edge_gap_bound(0.75 dx) at the edges
}

// The lattice phase: every branch of the comb (1 cm wide) holds exactly 10 columns of nodes, and
// no node lies on or within a quarter spacing of a vertical edge.
TEST(SeedingCurved, CombBranchesHoldTenColumns) {
  const Mold mold(comb_geometry(), {}, comb_vents());
  const Lattice lattice = make_lattice(mold, dx);
  const std::vector<Vec2> nodes = seed_cavity_nodes(mold, lattice);
  for (double x0 : {0.0, 1.75, 3.5, 5.25, 7.0}) {
    const long in_branch = std::count_if(nodes.begin(), nodes.end(), [&](Vec2 p) {
      return p.y < 2.5 * cm && p.x > x0 * cm && p.x < (x0 + 1) * cm;
    });
    EXPECT_EQ(in_branch, 10 * 25) << "branch at x = " << x0 << " cm";
  }
  for (double x : {0.0, 1.0, 1.75, 2.75, 3.5, 4.5, 5.25, 6.25, 7.0, 8.0}) {
    for (int i = -2; i < 90; ++i) {
      EXPECT_GE(std::abs(lattice.node(i, 0).x - x * cm), 0.25 * dx * (1 - 1e-6));
    }
  }
}

}  // namespace
}  // namespace lcmsph
