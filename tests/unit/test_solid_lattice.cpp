// The 3D part's geometry without its CAD file: surfaces built here (a box, an octahedron whose
// vertices and edges lie on the lattice's own lines, a triangulated sphere, a tilted slab), against
// counts and volumes known exactly or analytically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/closed_surface.hpp"
#include "geometry/solid_lattice.hpp"
#include "geometry/wall_thickness.hpp"
#include "test_surfaces.hpp"

namespace lcmsph {
namespace {

using test_surfaces::box;
using test_surfaces::enclosed_volume;
using test_surfaces::finished;
using test_surfaces::octahedron;
using test_surfaces::sphere;
using test_surfaces::tilted_slab;

const LengthUnit kMm{"mm", 1e-3};

TEST(SolidLattice, ABoxOfWholeSpacingsHoldsEveryNodeHalfASpacingFromItsFaces) {
  const double dx = 1e-3;
  const SurfaceMesh m = box({0.01, -0.02, 0.003}, {0.01 + 7 * dx, -0.02 + 5 * dx, 0.003 + 4 * dx});
  check_closed(m, kMm);
  const Lattice3 lattice = make_solid_lattice(m, dx);
  EXPECT_NEAR(lattice.node(0, 0, 0).x, 0.01 + 0.5 * dx, 1e-15);
  EXPECT_NEAR(lattice.node(0, 0, 0).y, -0.02 + 0.5 * dx, 1e-15);
  EXPECT_NEAR(lattice.node(0, 0, 0).z, 0.003 + 0.5 * dx, 1e-15);
  const auto nodes = solid_nodes(m, lattice, kMm);
  ASSERT_EQ(nodes.size(), 7u * 5u * 4u);
  EXPECT_EQ(nodes.front(), (std::array<int, 3>{0, 0, 0}));
  EXPECT_EQ(nodes[1], (std::array<int, 3>{1, 0, 0}));  // by k, then j, then i
  EXPECT_EQ(nodes.back(), (std::array<int, 3>{6, 4, 3}));
}

TEST(SolidLattice, LinesThroughEdgesAndVerticesCountEachCrossingOnce) {
  // Centred on a node, vertices 3.3 dx out on the lattice's own lines: the line through the centre
  // passes through two vertices where four faces meet, the lines at one spacing from it through edges.
  // Strictly inside are the offsets with |i| + |j| + |k| <= 3 (an integer is never 3.3).
  const double dx = 1.0;
  const Lattice3 lattice{{-0.5, -0.5, -0.5}, dx};
  for (const double r : {3.3, 3.0 + 1e-9}) {
    const auto nodes = solid_nodes(octahedron({0, 0, 0}, r * dx), lattice, {"m", 1.0});
    std::size_t expected = 0;
    for (int i = -3; i <= 3; ++i)
      for (int j = -3; j <= 3; ++j)
        for (int k = -3; k <= 3; ++k) expected += std::abs(i) + std::abs(j) + std::abs(k) <= 3;
    EXPECT_EQ(nodes.size(), expected) << "r = " << r;
    for (const auto& n : nodes) EXPECT_LE(std::abs(n[0]) + std::abs(n[1]) + std::abs(n[2]), 3);
  }
}

TEST(SolidLattice, ASphereSeedsToItsVolume) {
  // R = 12 dx: the lattice's count within 1 % of the polyhedron's volume (and of 4/3 pi R^3 within
  // the polyhedron's own 0.1 %), its orientation and position irrelevant.
  const double dx = 1e-3, r = 12 * dx;
  const SurfaceMesh m = sphere({0.0213, -0.0071, 0.0042}, r, 5);
  check_closed(m, kMm);
  const double exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  ASSERT_NEAR(enclosed_volume(m) / exact, 1.0, 1e-3);
  const auto nodes = solid_nodes(m, make_solid_lattice(m, dx), kMm);
  EXPECT_NEAR(static_cast<double>(nodes.size()) * dx * dx * dx / enclosed_volume(m), 1.0, 0.01);
  SurfaceMesh flipped = m;  // the inside test does not depend on the triangles' orientation
  for (auto& t : flipped.triangles) std::swap(t[1], t[2]);
  EXPECT_EQ(solid_nodes(flipped, make_solid_lattice(flipped, dx), kMm).size(), nodes.size());
}

TEST(SolidLattice, AVoidInsideThePartStaysEmpty) {
  const double dx = 1.0;
  SurfaceMesh outer = box({0, 0, 0}, {8, 8, 8});
  const SurfaceMesh inner = box({2, 2, 2}, {6, 6, 6});  // either orientation: parity, not winding
  const auto offset = static_cast<std::uint32_t>(outer.vertices.size());
  outer.vertices.insert(outer.vertices.end(), inner.vertices.begin(), inner.vertices.end());
  for (auto t : inner.triangles) outer.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  outer.face_of_triangle.assign(outer.triangles.size(), 1);
  check_closed(outer, {"m", 1.0});
  EXPECT_EQ(solid_nodes(outer, make_solid_lattice(outer, dx), {"m", 1.0}).size(), 512u - 64u);
}

TEST(ClosedSurface, AGapAndANonManifoldEdgeAreNamedWithWhereTheyAre) {
  SurfaceMesh open = box({0, 0, 0}, {0.01, 0.01, 0.01});
  open.triangles.pop_back();
  open.face_of_triangle.pop_back();
  try {
    check_closed(open, kMm);
    FAIL() << "an open box passed";
  } catch (const CadError& e) {
    EXPECT_NE(std::string(e.what()).find("not closed: 3 edge(s) belong to one triangle only"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(" mm"), std::string::npos) << e.what();
  }
  SurfaceMesh doubled = box({0, 0, 0}, {0.01, 0.01, 0.01});
  doubled.triangles.push_back(doubled.triangles.front());
  doubled.face_of_triangle.push_back(1);
  EXPECT_THROW(check_closed(doubled, kMm), CadError);
}

TEST(ClosedSurface, ATriangleSoupWeldsIntoAClosedSurface) {
  const SurfaceMesh shared = sphere({0, 0, 0}, 0.01, 2);
  SurfaceMesh soup;  // as an STL file holds it: three vertices of its own per triangle
  for (const auto& t : shared.triangles) {
    const auto base = static_cast<std::uint32_t>(soup.vertices.size());
    for (int v = 0; v < 3; ++v) soup.vertices.push_back(shared.vertices[t[v]]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  soup = finished(soup);
  EXPECT_THROW(check_closed(soup, kMm), CadError);
  weld_vertices(soup);
  EXPECT_EQ(soup.vertices.size(), shared.vertices.size());
  EXPECT_NO_THROW(check_closed(soup, kMm));
}

TEST(WallThickness, ATiltedSlabThinnerThanThreeSpacingsIsFoundWithItsThickness) {
  const double dx = 1e-3;
  const Vec3 n = (1.0 / std::sqrt(1.0 + 0.49 + 0.09)) * Vec3{1.0, 0.7, 0.3};
  for (const double spacings : {2.5, 1.7}) {
    const SurfaceMesh m = tilted_slab(spacings * dx, n, dx);
    const Lattice3 lattice = make_solid_lattice(m, dx);
    std::vector<Vec3> nodes;
    for (const auto& node : solid_nodes(m, lattice, kMm)) nodes.push_back(lattice.node(node));
    ASSERT_FALSE(nodes.empty());
    const auto thin = thinnest_wall(m, nodes, 3 * dx);
    ASSERT_TRUE(thin.has_value()) << spacings;
    EXPECT_NEAR(thin->thickness / (spacings * dx), 1.0, 1e-9);
  }
  const SurfaceMesh thick = tilted_slab(3.2 * dx, n, dx);
  const Lattice3 lattice = make_solid_lattice(thick, dx);
  std::vector<Vec3> nodes;
  for (const auto& node : solid_nodes(thick, lattice, kMm)) nodes.push_back(lattice.node(node));
  EXPECT_FALSE(thinnest_wall(thick, nodes, 3 * dx).has_value());
}

TEST(WallThickness, TheRightAngledEdgesOfABoxAreNotThin) {
  const double dx = 1.0;
  const SurfaceMesh m = box({0, 0, 0}, {10, 4, 3});
  const Lattice3 lattice = make_solid_lattice(m, dx);
  std::vector<Vec3> nodes;
  for (const auto& node : solid_nodes(m, lattice, {"m", 1.0})) nodes.push_back(lattice.node(node));
  EXPECT_FALSE(thinnest_wall(m, nodes, 3 * dx).has_value());
  const auto thin = thinnest_wall(m, nodes, 3.5 * dx);  // 3 thick through z
  ASSERT_TRUE(thin.has_value());
  EXPECT_NEAR(thin->thickness, 3.0, 1e-12);
}

TEST(SurfaceDocument, ReadsTheHelpersAnswerInMetresAndRefusesMalformedOnes) {
  const std::string good = R"({"format":"lcmsph-surface","version":1,"kind":"mesh","solids":0,
    "nodes":[0,0,0, 10,0,0, 0,10,0, 0,0,10],"triangles":[0,2,1, 0,1,3, 0,3,2, 1,2,3],
    "face_of_triangle":[1,1,1,1],"named_surfaces":{"inlet":[1]},"cad_volume":null})";
  const SurfaceMesh m = parse_surface_document(good, kMm);
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(m.vertices[1].x, 0.01);
  EXPECT_EQ(m.named_surfaces.at("inlet"), std::vector<int>{1});
  EXPECT_FALSE(m.cad_volume.has_value());
  EXPECT_NO_THROW(check_closed(m, kMm));
  const auto refused = [](const std::string& text) {
    try {
      (void)parse_surface_document(text, kMm);
    } catch (const CadError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused(R"json({"error":"not a solid: it holds 1 surface(s)"})json"), "not a solid: it holds 1 surface(s)");
  EXPECT_NE(refused("{"), "accepted");
  std::string bad_index = good;
  bad_index.replace(bad_index.find("1,2,3]"), 6, "1,2,4]");
  EXPECT_NE(refused(bad_index).find("names a node that does not exist"), std::string::npos);
  std::string short_faces = good;
  short_faces.replace(short_faces.find("[1,1,1,1]"), 9, "[1,1]");
  EXPECT_NE(refused(short_faces).find("one entry per triangle"), std::string::npos);
}

}  // namespace
}  // namespace lcmsph
