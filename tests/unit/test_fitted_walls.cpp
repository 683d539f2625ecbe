// Wall layers fitted to the axis-parallel edges (geometry/fitted_walls): on the comb of case 2 at 2 mm,
// whose vertical edges fall at four lattice phases, every point of an edge has a wall particle within
// 0.75 dx, no two are closer than dx/2, and the gate buffers continue the walls beside them; on a mold
// of whole spacings the walls are the lattice nodes as before, in the same order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "case/case_loader.hpp"
#include "geometry/polygon.hpp"
#include "geometry/seeding.hpp"

namespace lcmsph {
namespace {

constexpr double mm = 0.001;

// The comb of case 2 (examples/paper/case2_comb_*.toml): its outline, cavities and vents, with the one
// gate or the three.
std::string comb_case(bool three_gates) {
  std::string text = R"(
[simulation]
end_time = 1.0
output_interval = 0.1

[resin]
viscosity = 0.1
density = 1400.0

[preform]
porosity = 0.5
permeability = 1e-9

[mold]
outline = [
  [0.0, 0.0], [0.01, 0.0], [0.01, 0.025], [0.0175, 0.025], [0.0175, 0.0],
  [0.0275, 0.0], [0.0275, 0.025], [0.035, 0.025], [0.035, 0.0],
  [0.045, 0.0], [0.045, 0.025], [0.0525, 0.025], [0.0525, 0.0],
  [0.0625, 0.0], [0.0625, 0.025], [0.07, 0.025], [0.07, 0.0],
  [0.08, 0.0], [0.08, 0.06], [0.0, 0.06],
]

[[mold.hole]]
centre = [0.02, 0.0425]
radius = 0.006

[[mold.hole]]
centre = [0.04, 0.0425]
radius = 0.006

[[mold.hole]]
centre = [0.06, 0.0425]
radius = 0.006

[[gate]]
name = "centre"
from = [0.035, 0.06]
to = [0.045, 0.06]
velocity = 0.05
)";
  if (three_gates)
    text += R"(
[[gate]]
name = "left"
from = [0.015, 0.06]
to = [0.025, 0.06]
velocity = 0.05

[[gate]]
name = "right"
from = [0.055, 0.06]
to = [0.065, 0.06]
velocity = 0.05
)";
  const double vents[5][2] = {{0.0, 0.01}, {0.0175, 0.0275}, {0.035, 0.045}, {0.0525, 0.0625}, {0.07, 0.08}};
  for (int v = 0; v < 5; ++v)
    text += "\n[[vent]]\nname = \"branch" + std::to_string(v + 1) + "\"\nfrom = [" + std::to_string(vents[v][0]) +
            ", 0.0]\nto = [" + std::to_string(vents[v][1]) + ", 0.0]\n";
  return text;
}

Mold comb_mold(double spacing, bool three_gates = false) {
  const Case c = load_case_from_string(comb_case(three_gates), "comb.toml", {"sph.spacing=" + std::to_string(spacing)});
  return Mold(c.mold, c.gates, c.vents);
}

bool in_opening(const Mold& mold, Vec2 q, double tolerance) {
  auto on = [&](const Opening& o) {
    const double along = dot(q - o.from, o.tangent);
    return !o.is_circle() && std::abs(dot(q - o.from, o.inward_normal)) < tolerance && along > -tolerance &&
           along < o.width + tolerance;
  };
  return std::any_of(mold.gates().begin(), mold.gates().end(), on) ||
         std::any_of(mold.vents().begin(), mold.vents().end(), on);
}

double nearest(const std::vector<Vec2>& points, Vec2 q) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& p : points) best = std::min(best, norm(p - q));
  return best;
}

// Each point of an outline edge (except the openings) has a wall particle within 0.75 dx: the first
// layer lies at most dx/2 behind the edge with about a spacing between its particles, sqrt(2)/2 dx at
// a corner. Measured 0.707 dx, at corners, as on a mold of whole spacings; with the lattice's walls
// 1.008 dx, on the left face of the tooth between branches 3 and 4 just below its top corner, whose
// first layer lay 0.875 dx behind it (where case 2 with three gates leaked a particle).
TEST(FittedWalls, EveryEdgeOfTheCombAt2mmHasItsFirstLayerWithinHalfASpacing) {
  const double dx = 2 * mm;
  const Mold mold = comb_mold(dx);
  const std::vector<Vec2> walls = seed_wall_particles(mold, make_lattice(mold, dx), 3);
  const Polygon& outline = mold.outline();
  double worst = 0.0;
  Vec2 worst_at{0.0, 0.0};
  for (std::size_t e = 0; e < outline.points.size(); ++e) {
    const Vec2 a = edge_start(outline, e), b = edge_end(outline, e);
    const int samples = static_cast<int>(std::ceil(norm(b - a) / (0.05 * dx)));
    for (int s = 0; s <= samples; ++s) {
      const Vec2 q = a + (static_cast<double>(s) / samples) * (b - a);
      if (in_opening(mold, q, 0.5 * dx)) continue;  // and half a spacing beside it (the buffer's edge)
      const double d = nearest(walls, q);
      if (d > worst) worst = d, worst_at = q;
    }
  }
  std::printf("[ fitted walls ] comb at 2 mm: farthest wall particle from a point of an edge %.3f dx, at (%.4f, %.4f)\n",
              worst / dx, worst_at.x, worst_at.y);
  EXPECT_LE(worst, 0.75 * dx);
}

TEST(FittedWalls, NoTwoWallParticlesOfTheCombCloserThanHalfASpacing) {
  for (const double dx : {1 * mm, 2 * mm, 2.5 * mm}) {
    const Mold mold = comb_mold(dx);
    const std::vector<Vec2> walls = seed_wall_particles(mold, make_lattice(mold, dx), 3, CircleWalls::lattice);
    double closest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < walls.size(); ++i) {
      ASSERT_FALSE(mold.inside_cavity(walls[i])) << walls[i].x << ", " << walls[i].y;
      for (std::size_t j = i + 1; j < walls.size(); ++j) closest = std::min(closest, norm(walls[i] - walls[j]));
    }
    EXPECT_GE(closest, 0.5 * dx) << "dx = " << dx;
  }
}

// At 2.5 mm every edge of the comb lies on whole spacings: the walls are the lattice band's nodes,
// bit for bit and in the lattice's row order, as the validation of tests/validation/test_comb_mold
// has them.
TEST(FittedWalls, OnAMoldOfWholeSpacingsTheWallsAreTheLatticeNodes) {
  const double dx = 2.5 * mm;
  const Mold mold = comb_mold(dx);
  const Lattice lattice = make_lattice(mold, dx);
  const std::vector<Vec2> walls = seed_wall_particles(mold, lattice, 3, CircleWalls::lattice);
  // The lattice band, counted here: nodes outside the cavity within 3 dx (max-norm) of an outline edge
  // or (inside a hole) of its circle, less those within 4 dx behind an opening.
  const double band = 3 * dx * (1 + 1e-9);
  std::size_t band_nodes = 0;
  for (int j = -6; j * dx < 0.07; ++j)
    for (int i = -6; i * dx < 0.09; ++i) {
      const Vec2 p = lattice.node(i, j);
      if (mold.inside_cavity(p) || mold.gate_region(p, 4 * dx) >= 0 || mold.vent_region(p, 4 * dx) >= 0) continue;
      bool wall = std::any_of(mold.circle_holes().begin(), mold.circle_holes().end(), [&](const Circle& c) {
        return norm(p - c.centre) <= c.radius && c.radius - norm(p - c.centre) <= band;
      });
      for (std::size_t e = 0; e < mold.outline().points.size() && !wall; ++e)
        wall = max_norm_distance_point_segment(p, edge_start(mold.outline(), e), edge_end(mold.outline(), e)) <= band;
      band_nodes += wall ? 1 : 0;
    }
  EXPECT_EQ(walls.size(), band_nodes);
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const Vec2 p = walls[k];
    const double i = (p.x - lattice.origin.x) / dx - 0.5, j = (p.y - lattice.origin.y) / dx - 0.5;
    const Vec2 node = lattice.node(static_cast<int>(std::lround(i)), static_cast<int>(std::lround(j)));
    ASSERT_EQ(p.x, node.x) << "wall " << k;
    ASSERT_EQ(p.y, node.y) << "wall " << k;
    if (k > 0) {
      const Vec2 q = walls[k - 1];
      EXPECT_TRUE(q.y < p.y || (q.y == p.y && q.x < p.x)) << "wall " << k << " out of the lattice's row order";
    }
  }
}

// The gate buffer's columns continue the first wall layer beside each gate: at both ends of each of
// the comb's gates at 2 mm, the last column and the nearest wall particle of the layer beside it are
// about a spacing apart along the edge.
TEST(FittedWalls, GateColumnsContinueTheWallsBesideTheGate) {
  const double dx = 2 * mm;
  for (const bool three_gates : {false, true}) {
    const Mold mold = comb_mold(dx, three_gates);
    const char* file = three_gates ? "three gates" : "one gate";
    const Lattice lattice = make_lattice(mold, dx);
    const std::vector<Vec2> walls = seed_wall_particles(mold, lattice, 3);
    for (const Opening& gate : mold.gates()) {
      const GateRow row = gate_row(gate, lattice);
      for (const bool at_start : {true, false}) {
        const Vec2 column = at_start ? row.points.front() : row.points.back();
        double gap = std::numeric_limits<double>::infinity();
        for (const Vec2& w : walls) {
          const double behind = -dot(w - gate.from, gate.inward_normal), along = dot(w - column, gate.tangent);
          if (behind > 0.0 && behind < dx && (at_start ? along < 0.0 : along > 0.0)) gap = std::min(gap, std::abs(along));
        }
        std::printf("[ fitted walls ] comb, %s: gate %s, %s end: last column to the wall beside it %.3f dx\n", file,
                    gate.name.c_str(), at_start ? "first" : "last", gap / dx);
        EXPECT_NEAR(gap, dx, 0.05 * dx) << file << " gate " << gate.name;
      }
    }
  }
}

}  // namespace
}  // namespace lcmsph
