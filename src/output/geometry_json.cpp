#include "output/geometry_json.hpp"

#include "common/atomic_file.hpp"

namespace lcmsph {

namespace {

constexpr int kVersion = 1;

nlohmann::json point(Vec2 p) { return nlohmann::json::array({p.x, p.y}); }

nlohmann::json points(const std::vector<Vec2>& list) {
  nlohmann::json out = nlohmann::json::array();
  for (Vec2 p : list) out.push_back(point(p));
  return out;
}

nlohmann::json preform_json(const PreformProperties& p) {
  return {{"porosity", p.porosity},
          {"permeability_m2", p.permeability},
          {"permeability_2_m2", p.permeability_2},
          {"angle_deg", p.angle_deg},
          {"forchheimer", p.forchheimer}};
}

// Polygons first, then circles, each in case order; a gate round a hole names its index here.
nlohmann::json holes_json(const MoldGeometry& mold) {
  nlohmann::json holes = nlohmann::json::array();
  for (const Polygon& hole : mold.polygon_holes) holes.push_back({{"kind", "polygon"}, {"points", points(hole.points)}});
  for (const Circle& hole : mold.circle_holes)
    holes.push_back({{"kind", "circle"},
                     {"centre", point(hole.centre)},
                     {"radius", hole.radius},
                     {"name", hole.name.empty() ? nlohmann::json(nullptr) : nlohmann::json(hole.name)}});
  return holes;
}

nlohmann::json gate_json(const GateSpec& g, const MoldGeometry& mold) {
  const bool constant = g.ramp.empty();
  const bool velocity = g.drive == GateDrive::velocity;
  const Vec2 centre = g.hole >= 0 ? mold.circle_holes[static_cast<std::size_t>(g.hole)].centre : Vec2{};
  nlohmann::json ramp = nlohmann::json::array();
  for (Vec2 p : g.ramp) ramp.push_back(point(p));
  return {{"name", g.name},
          {"from", point(g.hole >= 0 ? centre : g.from)},
          {"to", point(g.hole >= 0 ? centre : g.to)},
          {"hole", g.hole >= 0 ? nlohmann::json(mold.polygon_holes.size() + static_cast<std::size_t>(g.hole))
                               : nlohmann::json(nullptr)},
          {"drive", velocity ? "velocity" : "pressure"},
          {"velocity_m_s", velocity && constant ? nlohmann::json(g.velocity) : nlohmann::json(nullptr)},
          {"pressure_Pa", !velocity && constant ? nlohmann::json(g.pressure) : nlohmann::json(nullptr)},
          {"ramp", ramp}};
}

nlohmann::json zone_json(const ZoneSpec& z) {
  nlohmann::json holes = nlohmann::json::array();
  for (const Polygon& hole : z.holes) holes.push_back(points(hole.points));
  nlohmann::json zone = {{"name", z.name}, {"points", points(z.outline.points)}, {"holes", holes}};
  zone.update(preform_json(z.preform));
  return zone;
}

}  // namespace

nlohmann::json geometry_json(const Case& c) {
  nlohmann::json gates = nlohmann::json::array(), vents = nlohmann::json::array();
  nlohmann::json zones = nlohmann::json::array(), sensors = nlohmann::json::array();
  for (const GateSpec& g : c.gates) gates.push_back(gate_json(g, c.mold));
  for (const VentSpec& v : c.vents) vents.push_back({{"name", v.name}, {"from", point(v.from)}, {"to", point(v.to)}});
  for (const ZoneSpec& z : c.zones) zones.push_back(zone_json(z));
  for (const SensorSpec& s : c.sensors) sensors.push_back({{"name", s.name}, {"at", point(s.at)}});
  return {{"format", "lcmsph-geometry"},
          {"version", kVersion},
          {"spacing_m", c.sph.spacing},
          {"fill_threshold", c.simulation.fill_threshold},
          {"resin", {{"viscosity_Pa_s", c.resin.viscosity}, {"density_kg_m3", c.resin.density}}},
          {"preform", preform_json(c.preform)},
          {"outline", points(c.mold.outline.points)},
          {"holes", holes_json(c.mold)},
          {"gates", gates},
          {"vents", vents},
          {"zones", zones},
          {"sensors", sensors}};
}

void write_geometry_json(const std::filesystem::path& file, const Case& c) {
  write_file_atomically(file, geometry_json(c).dump(1) + "\n");
}

}  // namespace lcmsph
