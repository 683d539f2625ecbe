// Zoned and anisotropic preforms (issue 6): reading [preform]'s K2 and angle and the [[zone]] entries,
// their checks, the PreformMap's regions (later zones win, holes are not the zone) and the walls'
// regions by their mirror image.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "case/case_loader.hpp"
#include "geometry/mold.hpp"
#include "geometry/preform_map.hpp"
#include "geometry/seeding.hpp"
#include "physics/particle_preform.hpp"
#include "physics/permeability_tensor.hpp"

namespace {

using namespace lcmsph;

// A 10 cm x 5 cm plate; `extra` is appended (zones).
std::string plate(const std::string& preform_extra, const std::string& extra) {
  return R"([simulation]
solver = "darcy"
end_time = 1
output_interval = 0.1

[resin]
viscosity = 0.1
density = 1000

[preform]
porosity = 0.5
permeability = 1e-9
)" + preform_extra + R"(

[sph]
spacing = 0.001

[mold]
outline = [[0, 0], [0.1, 0], [0.1, 0.05], [0, 0.05]]

[[gate]]
name = "in"
from = [0, 0]
to = [0, 0.05]
velocity = 0.1
)" + extra;
}

const std::string kTwoZones = R"(
[[zone]]
name = "patch"
points = [[0.02, 0.01], [0.06, 0.01], [0.06, 0.04], [0.02, 0.04]]
porosity = 0.4
permeability = 2e-10

[[zone.hole]]
points = [[0.03, 0.02], [0.04, 0.02], [0.04, 0.03], [0.03, 0.03]]

[[zone]]
name = "channel"
points = [[-0.01, 0.047], [0.11, 0.047], [0.11, 0.06], [-0.01, 0.06]]
permeability = 1e-8
)";

std::string load_error(const std::string& text) {
  try {
    load_case_from_string(text, "case.toml");
  } catch (const CaseError& e) {
    return e.what();
  }
  return "(no CaseError)";
}

TEST(PreformZones, PrincipalValuesAngleAndZonesAreRead) {
  const Case c = load_case_from_string(plate("permeability_2 = 2.5e-10\nangle = 30", kTwoZones), "case.toml");
  EXPECT_DOUBLE_EQ(c.preform.permeability, 1e-9);
  EXPECT_DOUBLE_EQ(c.preform.permeability_2, 2.5e-10);
  EXPECT_DOUBLE_EQ(c.preform.angle_deg, 30.0);
  EXPECT_FALSE(c.preform.isotropic());
  ASSERT_EQ(c.zones.size(), 2u);
  // The patch gives its own K1 and so is isotropic (K2 defaults to its K1, the angle to 0).
  EXPECT_EQ(c.zones[0].name, "patch");
  EXPECT_DOUBLE_EQ(c.zones[0].preform.porosity, 0.4);
  EXPECT_DOUBLE_EQ(c.zones[0].preform.permeability, 2e-10);
  EXPECT_TRUE(c.zones[0].preform.isotropic());
  ASSERT_EQ(c.zones[0].holes.size(), 1u);
  EXPECT_EQ(c.zones[0].holes[0].points.size(), 4u);
  EXPECT_EQ(c.zones[1].outline.points.size(), 4u);
  EXPECT_DOUBLE_EQ(c.zones[1].preform.porosity, 0.5);  // inherited
  // The case as run reads back to the same zones.
  const Case again = load_case_from_string(c.toml_text, "again.toml");
  ASSERT_EQ(again.zones.size(), 2u);
  EXPECT_DOUBLE_EQ(again.zones[1].preform.permeability, 1e-8);
  EXPECT_EQ(again.zones[0].holes.size(), 1u);
  EXPECT_DOUBLE_EQ(again.preform.angle_deg, 30.0);
}

TEST(PreformZones, AZoneWithoutK1TakesTheWholeTensorOfThePreform) {
  const Case c = load_case_from_string(plate("permeability_2 = 2.5e-10\nangle = 30", R"(
[[zone]]
name = "dense"
points = [[0.02, 0.01], [0.06, 0.01], [0.06, 0.04]]
porosity = 0.45
)"), "case.toml");
  ASSERT_EQ(c.zones.size(), 1u);
  EXPECT_DOUBLE_EQ(c.zones[0].preform.permeability_2, 2.5e-10);
  EXPECT_DOUBLE_EQ(c.zones[0].preform.angle_deg, 30.0);
  EXPECT_DOUBLE_EQ(c.zones[0].preform.porosity, 0.45);
}

TEST(PreformZones, BadZonesAreOneLineNamingTheKey) {
  const std::string zone = "\n[[zone]]\nname = \"z\"\npoints = [[0.02, 0.01], [0.06, 0.01], [0.06, 0.04]]\n";
  struct Row {
    std::string text, expected;
  };
  const Row rows[] = {
      {plate("", zone + "permeability_2 = 1e-10\n"), "key 'zone.z.permeability_2': give permeability (K1) too"},
      {plate("", zone + "angle = 10\n"), "key 'zone.z.angle': give permeability (K1) too"},
      {plate("", zone + "porosity = 1.5\n"), "key 'zone.z.porosity': must be in (0, 1], got 1.5"},
      {plate("", zone + "permeabilty = 1e-9\n"), "key 'zone.z.permeabilty': unknown key"},
      {plate("", zone + zone), "key 'zone.z.name': duplicate name 'z', names must be unique among zones"},
      {plate("", "\n[[zone]]\nname = \"z\"\npoints = [[0, 0], [1, 1]]\n"), "key 'zone.z.points': a polygon needs at least 3 points"},
      {plate("", zone + "[[zone.hole]]\npoints = [[0.03, 0.02]]\n"), "a polygon needs at least 3 points"},
      {plate("permeability_2 = -1e-10", ""), "key 'preform.permeability_2': must be > 0"},
      {plate("angle = 400", ""), "key 'preform.angle': must be in [-360, 360], got 400"},
  };
  for (const Row& row : rows) {
    const std::string message = load_error(row.text);
    EXPECT_NE(message.find(row.expected), std::string::npos) << "expected: " << row.expected << "\n  got: " << message;
    EXPECT_NE(message.find("case.toml:"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(PreformZones, ZoneGeometryIsChecked) {
  const Case c = load_case_from_string(plate("", R"(
[[zone]]
name = "bow"
points = [[0.02, 0.01], [0.06, 0.04], [0.06, 0.01], [0.02, 0.04]]

[[zone]]
name = "away"
points = [[0.5, 0.5], [0.6, 0.5], [0.6, 0.6]]

[[zone]]
name = "stray-hole"
points = [[0.02, 0.01], [0.06, 0.01], [0.06, 0.04], [0.02, 0.04]]

[[zone.hole]]
points = [[0.07, 0.02], [0.08, 0.02], [0.08, 0.03]]

[[zone]]
name = "across"
points = [[-0.1, 0.02], [0.2, 0.02], [0.2, 0.03], [-0.1, 0.03]]
)"), "case.toml");
  const Mold mold(c.mold, c.gates, c.vents);
  const std::vector<GeometryProblem> problems = check_zones(c.zones, mold);
  ASSERT_EQ(problems.size(), 3u);  // "across" has no vertex in the mold but crosses it: fine
  EXPECT_EQ(problems[0].key, "zone.bow");
  EXPECT_NE(problems[0].message.find("intersects itself"), std::string::npos) << problems[0].message;
  EXPECT_EQ(problems[1].key, "zone.away");
  EXPECT_NE(problems[1].message.find("does not overlap"), std::string::npos) << problems[1].message;
  EXPECT_EQ(problems[2].key, "zone.stray-hole");
  EXPECT_NE(problems[2].message.find("lies outside the zone"), std::string::npos) << problems[2].message;
}

TEST(PreformZones, RegionsLaterZoneWinsAndHolesAreNotTheZone) {
  const Case c = load_case_from_string(plate("", kTwoZones + R"(
[[zone]]
name = "over"
points = [[0.05, 0.0], [0.07, 0.0], [0.07, 0.05], [0.05, 0.05]]
permeability = 3e-9
)"), "case.toml");
  const PreformMap map(c.preform, c.zones);
  ASSERT_EQ(map.region_count(), 4u);
  EXPECT_EQ(map.region_at({0.01, 0.01}), 0);     // bulk
  EXPECT_EQ(map.region_at({0.025, 0.015}), 1);   // patch
  EXPECT_EQ(map.region_at({0.035, 0.025}), 0);   // the patch's hole: bulk
  EXPECT_EQ(map.region_at({0.055, 0.02}), 3);    // patch and "over": the later one
  EXPECT_EQ(map.region_at({0.02, 0.049}), 2);    // channel
  EXPECT_EQ(map.region_at({0.06, 0.049}), 3);    // channel and "over": "over"
  EXPECT_EQ(map.name(2), "channel");
  EXPECT_DOUBLE_EQ(map.properties(1).porosity, 0.4);
}

TEST(PreformZones, WallsTakeTheRegionOfTheirMirrorImage) {
  // A channel drawn only inside the outline (0.047 < y < 0.05): the walls above it are outside the
  // zone's polygon but stand for the channel continued beyond the wall.
  const Case c = load_case_from_string(plate("", R"(
[[zone]]
name = "channel"
points = [[0.0, 0.047], [0.1, 0.047], [0.1, 0.05], [0.0, 0.05]]
permeability = 1e-8
)"), "case.toml");
  const Mold mold(c.mold, c.gates, c.vents);
  Particles P;
  const Lattice lattice = make_lattice(mold, c.sph.spacing);
  for (const Vec2& w : seed_wall_particles(mold, lattice, 2)) P.push_back(w.x, w.y, 0, 0, 1000, 1, ParticleKind::wall, -1);
  P.push_back(0.05, 0.0485, 0, 0, 1000, 1, ParticleKind::resin, 0);
  P.push_back(0.05, 0.0105, 0, 0, 1000, 1, ParticleKind::resin, 0);
  ParticlePreform preform(c.preform, c.zones, c.resin.viscosity);
  preform.set_walls(P, mold);
  ParticlePreformFields f;
  preform.update(P, f);
  int top_walls = 0, bottom_walls = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::wall || P.x[i] < 0.01 || P.x[i] > 0.09) continue;
    if (P.y[i] > 0.05 && P.y[i] < 0.05 + 0.003) {  // mirrors in 0.047 < y < 0.05
      EXPECT_EQ(f.region[i], 1) << P.x[i] << " " << P.y[i];
      ++top_walls;
    }
    if (P.y[i] < 0.0) {
      EXPECT_EQ(f.region[i], 0);
      ++bottom_walls;
    }
  }
  EXPECT_GT(top_walls, 100);
  EXPECT_GT(bottom_walls, 100);
  EXPECT_EQ(f.region[P.size() - 2], 1);
  EXPECT_EQ(f.region[P.size() - 1], 0);
  EXPECT_DOUBLE_EQ(f.mobility[P.size() - 2], 1e-8 / 0.1);
}

TEST(PreformZones, PrincipalTensorAndItsInverse) {
  const Tensor2 K = principal_tensor(4e-9, 1e-9, 30.0);
  // Along K1 the quadratic form is K1, across it K2.
  const double a = 30.0 * 3.14159265358979323846 / 180.0;
  EXPECT_NEAR(quadratic_form(K, std::cos(a), std::sin(a)), 4e-9, 1e-21);
  EXPECT_NEAR(quadratic_form(K, -std::sin(a), std::cos(a)), 1e-9, 1e-21);
  EXPECT_NEAR(determinant(K), 4e-18, 1e-30);
  const Tensor2 R = inverse(K);
  const Vec2 v = R * (K * Vec2{0.3, -0.7});
  EXPECT_NEAR(v.x, 0.3, 1e-12);
  EXPECT_NEAR(v.y, -0.7, 1e-12);
}

}  // namespace
