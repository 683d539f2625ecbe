// The gates, vents and boundary particles of a 3D part, on surfaces built in code whose areas and
// lattice counts are known exactly: a box's faces, a ball at its corner, a disc on a face, a spherical
// port inside it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/closed_surface.hpp"
#include "geometry/part_boundary.hpp"
#include "geometry/part_openings.hpp"
#include "test_surfaces.hpp"

namespace lcmsph {
namespace {

using test_surfaces::box;
using test_surfaces::sphere;

const LengthUnit kM{"m", 1.0};
constexpr double kPi = std::numbers::pi;

double signed_volume(const SurfaceMesh& m) {
  double six = 0.0;
  for (const auto& t : m.triangles) six += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]]));
  return six / 6.0;
}

GateSpec gate(const std::string& name, PartPlace place) {
  GateSpec g;
  g.name = name;
  g.part = place;
  g.velocity = 0.01;
  return g;
}

PartPlace ball(Vec3 centre, double radius) { return {PartPlaceShape::ball, "", centre, radius, {}}; }

// A box part of 20 x 12 x 8 spacings, seeded on its lattice.
SeededPart box_part(double dx, bool numbered_faces = false) {
  SeededPart part;
  part.surface = box({0, 0, 0}, {20 * dx, 12 * dx, 8 * dx}, numbered_faces);
  orient_outward(part.surface, kM);
  part.lattice = make_solid_lattice(part.surface, dx);
  part.nodes = solid_nodes(part.surface, part.lattice, kM);
  return part;
}

TEST(OrientOutward, TurnsEveryPieceOutOfTheMaterialAVoidsIntoTheVoid) {
  SurfaceMesh s = sphere({0.1, 0.2, 0.3}, 0.05, 3);
  for (std::size_t t = 0; t < s.triangles.size(); t += 3) std::swap(s.triangles[t][1], s.triangles[t][2]);  // scrambled
  check_closed(s, kM);
  orient_outward(s, kM);
  EXPECT_GT(signed_volume(s), 0.0);
  SurfaceMesh outer = box({0, 0, 0}, {8, 8, 8});
  SurfaceMesh inner = box({2, 2, 2}, {6, 6, 6});  // outward as a box of its own: wrong for a void
  const auto offset = static_cast<std::uint32_t>(outer.vertices.size());
  outer.vertices.insert(outer.vertices.end(), inner.vertices.begin(), inner.vertices.end());
  for (auto t : inner.triangles) outer.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  outer.face_of_triangle.assign(outer.triangles.size(), 1);
  orient_outward(outer, kM);
  EXPECT_DOUBLE_EQ(signed_volume(outer), 512.0 - 64.0);
}

TEST(PartOpenings, ADiscOnAFaceABallAtACornerAndANamedFaceCoverTheirExactAreas) {
  const double dx = 1e-3;
  SeededPart part = box_part(dx, true);
  part.surface.named_surfaces["x_high"] = {6};
  const double r = 3 * dx;
  std::vector<GateSpec> gates = {gate("disc", {PartPlaceShape::disc, "", {10 * dx, 6 * dx, 8 * dx}, r, {0, 0, 1}}),
                                 gate("corner", ball({0, 0, 0}, r))};
  std::vector<VentSpec> vents(1);
  vents[0].name = "end";
  vents[0].part.surface = "x_high";
  const PartOpenings openings(part.surface, gates, vents, kM, dx);
  ASSERT_EQ(openings.all().size(), 3u);
  EXPECT_NEAR(openings.all()[0].area / (kPi * r * r), 1.0, 2e-3);           // a disc inside the top face
  EXPECT_NEAR(openings.all()[1].area / (3.0 * kPi * r * r / 4.0), 1.0, 2e-3);  // three quarter discs
  EXPECT_DOUBLE_EQ(openings.all()[2].area, 12 * dx * 8 * dx);
  // The disc faces +z only: the ball of the same centre and radius would take nothing else here, but
  // a disc facing -z takes nothing at all.
  gates[0].part.normal = {0, 0, -1};
  try {
    PartOpenings wrong(part.surface, gates, {}, kM, dx);
    FAIL() << "a disc facing away from every face was accepted";
  } catch (const PartError& e) {
    EXPECT_EQ(e.key, "gate.disc.centre");
    EXPECT_NE(std::string(e.what()).find("no face facing its normal of the part's surface lies within"), std::string::npos)
        << e.what();
  }
  vents[0].part.surface = "x_hihg";
  try {
    PartOpenings wrong(part.surface, {gates[1]}, vents, kM, dx);
    FAIL() << "a surface the file does not name was accepted";
  } catch (const PartError& e) {
    EXPECT_EQ(e.key, "vent.end.surface");
    EXPECT_NE(std::string(e.what()).find("no surface named 'x_hihg' (it names 'x_high')"), std::string::npos) << e.what();
  }
}

TEST(PartOpenings, ARectangleOnAFaceCoversItsAreaAndOnlyTheFaceItFaces) {
  const double dx = 1e-3;
  SeededPart part = box_part(dx);
  // 8 x 3 spacings turned 30 degrees about z, in the middle of the top face.
  const Vec3 along{std::cos(kPi / 6), std::sin(kPi / 6), 0.0};
  PartPlace rectangle{PartPlaceShape::rectangle, "", {10 * dx, 6 * dx, 8 * dx}, 0.0, {0, 0, 1}};
  rectangle.along = along;
  rectangle.length = 8 * dx;
  rectangle.width = 3 * dx;
  const PartOpenings inside(part.surface, {gate("r", rectangle)}, {}, kM, dx);
  EXPECT_NEAR(inside.all()[0].area / (8 * dx * 3 * dx), 1.0, 2e-3);
  // Across the top face's edge at x = 20 dx: only its half on the top face, not the side face.
  rectangle.centre = {20 * dx, 6.5 * dx, 8 * dx};
  rectangle.along = {1, 0, 0};
  const PartOpenings edge(part.surface, {gate("r", rectangle)}, {}, kM, dx);
  EXPECT_NEAR(edge.all()[0].area / (4 * dx * 3 * dx), 1.0, 2e-3);
  std::size_t buffer = 0;
  for (const BoundaryNode& b : seed_part_boundary(part, edge, 3)) {
    if (b.opening != 0) continue;
    ++buffer;
    const Vec3 p = part.lattice.node(b.node);
    EXPECT_TRUE(p.z > 8 * dx && p.x > 16 * dx && p.x < 20 * dx && std::abs(p.y - 6.5 * dx) < 1.5 * dx) << p.x << " " << p.y;
  }
  EXPECT_EQ(buffer, 4u * 3u * 3u);  // the 4 x 3 lines of nodes straight above its half on the face, 3 deep
}

// The Euclidean distance from p to the box [0, hi].
double distance_to_box(Vec3 p, Vec3 hi) {
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double out = std::max({0.0 - p[a], p[a] - hi[a], 0.0});
    d2 += out * out;
  }
  return std::sqrt(d2);
}

TEST(PartBoundary, TheBandOutsideABoxIsEveryNodeWithinItAndTheDiscsBufferIsBehindTheDisc) {
  const double dx = 1e-3;
  SeededPart part = box_part(dx);
  const Vec3 hi{20 * dx, 12 * dx, 8 * dx};
  const Vec3 centre{10 * dx, 6 * dx, 8 * dx};
  const double r = 3 * dx;
  const PartOpenings openings(part.surface, {gate("disc", {PartPlaceShape::disc, "", centre, r, {0, 0, 1}})}, {}, kM, dx);
  const int layers = 3;
  const std::vector<BoundaryNode> boundary = seed_part_boundary(part, openings, layers);
  std::size_t expected = 0, expected_buffer = 0;
  for (int k = -5; k < 13; ++k)
    for (int j = -5; j < 17; ++j)
      for (int i = -5; i < 25; ++i) {
        const Vec3 p = part.lattice.node(i, j, k);
        const double d = distance_to_box(p, hi);
        if (d <= 0.0 || d > layers * dx) continue;
        ++expected;
        // Above the top face, its foot within r of the disc's centre.
        const Vec3 foot{std::clamp(p.x, 0.0, hi.x), std::clamp(p.y, 0.0, hi.y), std::clamp(p.z, 0.0, hi.z)};
        if (p.z > hi.z && p.x > 0 && p.x < hi.x && p.y > 0 && p.y < hi.y && norm(foot - centre) <= r) ++expected_buffer;
      }
  EXPECT_EQ(boundary.size(), expected);
  std::size_t buffer = 0;
  for (const BoundaryNode& b : boundary) {
    const Vec3 p = part.lattice.node(b.node);
    EXPECT_NEAR(b.depth, distance_to_box(p, hi), 1e-12);
    if (b.opening == 0) {
      ++buffer;
      EXPECT_NEAR(b.inward.z, -1.0, 1e-12);
    }
  }
  EXPECT_EQ(buffer, expected_buffer);
  EXPECT_EQ(part.nodes.size(), 20u * 12u * 8u);  // no port: the cavity keeps every node
}

TEST(PartBoundary, ANamedFacesAirIsTheNodesStraightBehindItNotThoseBesideItsRim) {
  const double dx = 1e-3;
  SeededPart part = box_part(dx, true);
  part.surface.named_surfaces["x_high"] = {6};
  std::vector<VentSpec> vents(1);
  vents[0].name = "end";
  vents[0].part.surface = "x_high";
  const PartOpenings openings(part.surface, {gate("corner", ball({0, 0, 0}, 2 * dx))}, vents, kM, dx);
  std::size_t ambient = 0;
  for (const BoundaryNode& b : seed_part_boundary(part, openings, 3)) {
    if (b.opening != 1) continue;
    ++ambient;
    const Vec3 p = part.lattice.node(b.node);
    EXPECT_GT(p.x, 20 * dx);
    EXPECT_TRUE(p.y > 0 && p.y < 12 * dx && p.z > 0 && p.z < 8 * dx) << p.y << " " << p.z;
  }
  EXPECT_EQ(ambient, 12u * 8u * 3u);  // the face's 12 x 8 lines of nodes, 3 deep
}

TEST(PartBoundary, ASphericalPortIsAHoleWhoseShellOfNodesIsItsBuffer) {
  const double dx = 1e-3;
  SeededPart part = box_part(dx);
  const Vec3 centre{10 * dx, 6 * dx, 4 * dx};
  const double r = 2.5 * dx;
  const PartOpenings openings(part.surface, {gate("port", {PartPlaceShape::sphere_port, "", centre, r, {}})}, {}, kM, dx);
  EXPECT_DOUBLE_EQ(openings.all()[0].area, 4.0 * kPi * r * r);
  std::size_t in_sphere = 0, in_shell = 0;
  for (const auto& n : part.nodes) {
    const double d = norm(part.lattice.node(n) - centre);
    in_sphere += d < r;
    in_shell += d < r && r - d <= 3 * dx;
  }
  const std::size_t cavity = part.nodes.size();
  const std::vector<BoundaryNode> boundary = seed_part_boundary(part, openings, 3);
  EXPECT_EQ(part.nodes.size(), cavity - in_sphere);
  std::size_t buffer = 0;
  for (const BoundaryNode& b : boundary) {
    if (b.opening != 0) continue;
    ++buffer;
    const Vec3 p = part.lattice.node(b.node);
    EXPECT_NEAR(b.depth, r - norm(p - centre), 1e-15);
  }
  EXPECT_EQ(buffer, in_shell);
  // A sphere that pokes out of the part is refused.
  EXPECT_THROW(PartOpenings(part.surface, {gate("port", {PartPlaceShape::sphere_port, "", {dx, 6 * dx, 4 * dx}, r, {}})}, {}, kM, dx),
               PartError);
}

}  // namespace
}  // namespace lcmsph
