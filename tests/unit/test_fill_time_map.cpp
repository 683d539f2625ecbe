// The fill-time map: first-wetting times per cavity node, interpolated between updates.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "geometry/mold.hpp"
#include "geometry/seeding.hpp"
#include "output/fill_time_map.hpp"
#include "sph/particles.hpp"

using namespace lcmsph;

namespace {

constexpr double kDx = 1e-3;

Mold square_mold() {  // 10 x 10 nodes
  MoldGeometry g;
  g.outline.points = {{0.0, 0.0}, {0.01, 0.0}, {0.01, 0.01}, {0.0, 0.01}};
  return Mold(g, {}, {});
}

void add_resin(Particles& P, Vec2 x) {
  P.push_back(x.x, x.y, 0.0, 0.0, 1000.0, 1000.0 * kDx * kDx, ParticleKind::resin, 0);
}

TEST(FillTimeMap, HasOneNodePerCavityNodeAndNoneWettedAtFirst) {
  const Mold mold = square_mold();
  FillTimeMap map(mold, make_lattice(mold, kDx));
  EXPECT_EQ(map.size(), 100u);
  EXPECT_EQ(map.wetted_nodes(), 0u);
  for (double t : map.fill_times()) EXPECT_TRUE(std::isnan(t));
}

TEST(FillTimeMap, CrossingTimeIsInterpolatedBetweenUpdates) {
  const Mold mold = square_mold();
  const Lattice lattice = make_lattice(mold, kDx);
  FillTimeMap map(mold, lattice);
  Particles P;
  map.update(P, 0.0);
  // Resin on the nodes of the left column: occupancy jumps 0 -> 1 between t = 1 and t = 2, so the
  // half-occupancy crossing is put half-way; a wall particle is not resin and wets nothing.
  map.update(P, 1.0);
  for (int j = 0; j < 10; ++j) add_resin(P, lattice.node(0, j));
  P.push_back(lattice.node(5, 5).x, lattice.node(5, 5).y, 0, 0, 1000.0, 1e-3, ParticleKind::wall, -1);
  map.update(P, 2.0);
  EXPECT_EQ(map.wetted_nodes(), 10u);
  for (std::size_t k = 0; k < map.size(); ++k) {
    if (std::abs(map.node(k).x - lattice.node(0, 0).x) < 1e-12) EXPECT_DOUBLE_EQ(map.fill_times()[k], 1.5);
    else EXPECT_TRUE(std::isnan(map.fill_times()[k]));
  }
  // A particle 0.3 dx right of node (1, 3) gives it occupancy 0.7 (wetted, crossing at 5/7 of the
  // interval) and node (2, 3) 0.3 (still dry); a later update never moves a recorded time.
  add_resin(P, 0.7 * lattice.node(1, 3) + 0.3 * lattice.node(2, 3));
  map.update(P, 3.0);
  map.update(P, 4.0);
  EXPECT_EQ(map.wetted_nodes(), 11u);
  for (std::size_t k = 0; k < map.size(); ++k)
    if (norm(map.node(k) - lattice.node(1, 3)) < 1e-12) { EXPECT_NEAR(map.fill_times()[k], 2.0 + 5.0 / 7.0, 1e-12); }
}

TEST(FillTimeMap, WritesOneCsvRowPerNodeWithNanForDryNodes) {
  const Mold mold = square_mold();
  const Lattice lattice = make_lattice(mold, kDx);
  FillTimeMap map(mold, lattice);
  Particles P;
  add_resin(P, lattice.node(3, 4));
  map.update(P, 0.25);  // occupancy 0 at t = 0, 1 at 0.25: wetted at 0.125
  const auto file = std::filesystem::temp_directory_path() / "lcmsph_fill_time_map_test.csv";
  map.write_csv(file);
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x_m,y_m,fill_time_s");
  int rows = 0, wet = 0, dry = 0;
  while (std::getline(in, line)) {
    ++rows;
    if (line.ends_with(",nan")) ++dry;
    else if (std::abs(std::stod(line.substr(line.rfind(',') + 1)) - 0.125) < 1e-12) ++wet;
  }
  EXPECT_EQ(rows, 100);
  EXPECT_EQ(wet, 1);
  EXPECT_EQ(dry, 99);
  std::filesystem::remove(file);
}

}  // namespace
