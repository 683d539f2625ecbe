// Readers of the non-geometric sections: [simulation], [resin], [preform], [capillary], [sph], [darcy],
// [output].
#include <fmt/format.h>

#include "case/case_readers.hpp"
#include "case/case_schema.hpp"
#include "case/did_you_mean.hpp"
#include "case/toml_writer.hpp"

namespace lcmsph::case_detail {

SimulationSettings read_simulation(const TableReader& simulation) {
  simulation.reject_unknown_keys(schema_keys("simulation"));
  SimulationSettings settings;
  std::vector<Choice<SolverKind>> solvers;
  for (const SolverName& s : kSolverNames) solvers.push_back({s.name, s.kind});
  settings.solver = simulation.choice_or("solver", solvers, settings.solver);
  settings.dimension = simulation.integer_or("dimension", settings.dimension, 1);
  if (settings.dimension != 2 && settings.dimension != 3) {
    simulation.fail("dimension", fmt::format("must be 2 or 3, got {}", settings.dimension));
  }
  settings.end_time = simulation.number("end_time", Interval::positive());
  settings.output_interval = simulation.number("output_interval", Interval::positive());
  if (settings.output_interval > settings.end_time) {
    simulation.fail("output_interval",
                    fmt::format("must be <= {} ({}), got {}", simulation.dotted("end_time"),
                                settings.end_time, settings.output_interval));
  }
  settings.fill_threshold =
      simulation.number_or("fill_threshold", settings.fill_threshold, Interval::open_closed(0.0, 1.0));
  settings.gravity = simulation.point_or("gravity", settings.gravity);
  return settings;
}

ResinProperties read_resin(const TableReader& resin) {
  resin.reject_unknown_keys(schema_keys("resin"));
  ResinProperties properties;
  properties.viscosity = resin.number("viscosity", Interval::positive());
  properties.density = resin.number("density", Interval::positive());
  properties.surface_tension = resin.number_or("surface_tension", 0.0, Interval::non_negative());
  properties.contact_angle_deg = resin.number_or("contact_angle", 0.0, Interval::closed(0.0, 180.0));
  return properties;
}

namespace {

// permeability (K1), permeability_2 (K2) and angle of a [preform] or a [[zone]]; what a zone leaves out
// comes from `inherited` (K2 defaults to K1 and the angle to 0 once the zone gives its own K1).
void read_permeability(const TableReader& table, PreformProperties& properties, const PreformProperties* inherited) {
  if (const TomlValue* value = table.find("permeability"); value && value->is_array()) {
    table.fail("permeability", "give K1 in m^2 as one number, and K2 and the angle of K1 as permeability_2 and "
                               "angle (degrees from x)");
  }
  if (inherited != nullptr && table.find("permeability") == nullptr) {
    if (table.find("permeability_2") != nullptr)
      table.fail("permeability_2", "give permeability (K1) too: a zone that leaves it out takes the whole "
                                   "tensor of [preform]");
    if (table.find("angle") != nullptr)
      table.fail("angle", "give permeability (K1) too: a zone that leaves it out takes the whole tensor of "
                          "[preform]");
    properties.permeability = inherited->permeability;
    properties.permeability_2 = inherited->permeability_2;
    properties.angle_deg = inherited->angle_deg;
    return;
  }
  properties.permeability = table.number("permeability", Interval::positive());
  properties.permeability_2 = table.number_or("permeability_2", properties.permeability, Interval::positive());
  properties.angle_deg = table.number_or("angle", 0.0, Interval::closed(-360.0, 360.0));
}

// A 3D preform's K3 and principal frame: axis_1 along K1, axis_2 along K2, each normalised, and the two
// at right angles (within 1e-6).
void read_principal_frame(const TableReader& preform, PreformProperties& properties) {
  if (preform.find("angle") != nullptr)
    preform.fail("angle", "a 3D preform's K1 lies along axis_1 = [x, y, z] (and K2 along axis_2), not at an angle");
  properties.permeability_3 = preform.number_or("permeability_3", properties.permeability_2, Interval::positive());
  auto axis = [&](const char* key, Vec3 fallback) {
    if (preform.find(key) == nullptr) return fallback;
    const Vec3 a = preform.point3(key);
    if (!(norm(a) > 0.0)) preform.fail(key, "must not be the zero vector");
    return (1.0 / norm(a)) * a;
  };
  properties.axis_1 = axis("axis_1", {1.0, 0.0, 0.0});
  properties.axis_2 = axis("axis_2", {0.0, 1.0, 0.0});
  if (std::abs(dot(properties.axis_1, properties.axis_2)) > 1e-6)
    preform.fail(preform.find("axis_2") != nullptr ? "axis_2" : "axis_1",
                 fmt::format("must be at right angles to axis_1 (K1's) and axis_2 (K2's): their cosine is {:.3g}",
                             dot(properties.axis_1, properties.axis_2)));
}

}  // namespace

PreformProperties read_preform(const TableReader& preform, int dimension) {
  preform.reject_unknown_keys(schema_keys("preform"));
  PreformProperties properties;
  properties.porosity = preform.number("porosity", Interval::open_closed(0.0, 1.0));
  read_permeability(preform, properties, nullptr);
  properties.permeability_3 = properties.permeability_2;
  if (dimension == 3) {
    read_principal_frame(preform, properties);
  } else {
    for (const char* key : {"permeability_3", "axis_1", "axis_2"})
      if (preform.find(key) != nullptr) preform.fail(key, "is a 3D part's (simulation.dimension = 3); a 2D preform's K1 lies along angle");
  }
  properties.forchheimer = preform.number_or("forchheimer", 0.0, Interval::non_negative());
  return properties;
}

PreformProperties read_zone_preform(const TableReader& zone, const PreformProperties& bulk) {
  PreformProperties properties = bulk;
  properties.porosity = zone.number_or("porosity", bulk.porosity, Interval::open_closed(0.0, 1.0));
  read_permeability(zone, properties, &bulk);
  properties.forchheimer = zone.number_or("forchheimer", bulk.forchheimer, Interval::non_negative());
  return properties;
}

namespace {

CapillarySettings read_capillary_pressure(const TableReader& capillary, const ResinProperties& resin) {
  const TomlValue* pressure = capillary.find("pressure");
  if (pressure == nullptr) return {};
  if (pressure->is_integer() || pressure->is_floating()) {
    // Any sign: eq. (3) makes the capillary pressure negative for a wetting resin.
    return {CapillaryMode::fixed, capillary.number("pressure", Interval::any())};
  }
  const std::vector<std::string> modes = {"off", "auto"};
  if (!pressure->is_string()) {
    capillary.fail("pressure",
                   "expected \"off\", \"auto\" or a pressure in Pa, found " + describe_value(*pressure));
  }
  const std::string& mode = pressure->as_string().str;
  if (mode == "off") return {};
  if (mode == "auto") {
    // Eqs. (3)-(4) scale with the surface tension: zero would silently mean "off".
    if (resin.surface_tension <= 0.0) {
      capillary.fail("pressure", "\"auto\" requires resin.surface_tension > 0");
    }
    return {CapillaryMode::automatic, 0.0};
  }
  capillary.fail("pressure",
                 fmt::format("unknown value {}, accepted values: \"off\", \"auto\" or a pressure in Pa{}",
                             quote_toml_string(mode), did_you_mean(mode, modes)));
}

}  // namespace

CapillarySettings read_capillary(const TableReader& capillary, const ResinProperties& resin) {
  capillary.reject_unknown_keys(schema_keys("capillary"));
  CapillarySettings settings = read_capillary_pressure(capillary, resin);
  settings.method = capillary.choice_or<CapillaryMethod>(
      "method", {{"background", CapillaryMethod::background}, {"csf", CapillaryMethod::csf}}, settings.method);
  return settings;
}

SphSettings read_sph(const TableReader& sph) {
  sph.reject_unknown_keys(schema_keys("sph"));
  SphSettings settings;
  settings.spacing = sph.number("spacing", Interval::positive());
  settings.smoothing_ratio =
      sph.number_or("smoothing_ratio", settings.smoothing_ratio, Interval::closed(1.0, 3.0));
  settings.kernel = sph.choice_or<KernelType>(
      "kernel", {{"quartic", KernelType::quartic}, {"wendland_c2", KernelType::wendland_c2}},
      settings.kernel);
  settings.max_density_variation =
      sph.number_or("max_density_variation", settings.max_density_variation, Interval::open_closed(0.0, 0.1));
  settings.sound_speed = sph.optional_number("sound_speed", Interval::positive());
  settings.time_step = sph.optional_number("time_step", Interval::positive());
  settings.cfl = sph.number_or("cfl", settings.cfl, Interval::open_closed(0.0, 1.0));
  settings.darcy = sph.choice_or<DarcyForm>(
      "darcy", {{"local", DarcyForm::local}, {"smoothed", DarcyForm::smoothed}}, settings.darcy);
  settings.viscosity = sph.choice_or<ViscosityForm>(
      "viscosity", {{"strain_rate", ViscosityForm::strain_rate}, {"off", ViscosityForm::off}},
      settings.viscosity);
  settings.wall_layers = sph.integer_or("wall_layers", settings.wall_layers, 0);
  settings.shifting = sph.number_or("shifting", settings.shifting, Interval::closed(0.0, 20.0));
  settings.pressure_gradient = sph.choice_or<PressureGradientForm>(
      "pressure_gradient",
      {{"auto", PressureGradientForm::automatic}, {"symmetric", PressureGradientForm::symmetric}, {"consistent", PressureGradientForm::consistent}},
      settings.pressure_gradient);
  settings.density_diffusion = sph.optional_number("density_diffusion", Interval::closed(0.0, 0.5));
  settings.density_filter = sph.choice_or<DensityFilter>(
      "density_filter", {{"off", DensityFilter::off}, {"shepard", DensityFilter::shepard}, {"mls", DensityFilter::mls}},
      settings.density_filter);
  settings.density_filter_every = sph.integer_or("density_filter_every", settings.density_filter_every, 1);
  return settings;
}

// Read whatever the solver: a case can switch solvers with --set simulation.solver=... and keep its table.
DarcySettings read_darcy(const TableReader& darcy) {
  darcy.reject_unknown_keys(schema_keys("darcy"));
  DarcySettings settings;
  settings.courant = darcy.number_or("courant", settings.courant, Interval::open_closed(0.0, 1.0));
  settings.linear_solver = darcy.choice_or<LinearSolverKind>(
      "linear_solver",
      {{"auto", LinearSolverKind::automatic}, {"cg", LinearSolverKind::cg}, {"amg", LinearSolverKind::amg}},
      settings.linear_solver);
  // Looser than 1e-2 and the pressure, hence the front speed, is off by more than the discretisation.
  settings.tolerance = darcy.number_or("tolerance", settings.tolerance, Interval::open_closed(0.0, 1e-2));
  settings.shifting = darcy.number_or("shifting", settings.shifting, Interval::closed(0.0, 10.0));
  settings.max_time_step = darcy.optional_number("max_time_step", Interval::positive());
  return settings;
}

AirSettings read_air(const TableReader& air) {
  air.reject_unknown_keys(schema_keys("air"));
  AirSettings settings;
  // Absolute: at 0 (a perfect vacuum, as in vacuum infusion's limit) trapped air holds nothing back.
  settings.ambient_pressure = air.number_or("ambient_pressure", settings.ambient_pressure, Interval::closed(0.0, 1e8));
  settings.trapped = air.choice_or<TrappedAirModel>(
      "trapped", {{"isothermal", TrappedAirModel::isothermal}, {"escapes", TrappedAirModel::escapes}}, settings.trapped);
  return settings;
}

OutputSettings read_output(const TableReader& output) {
  output.reject_unknown_keys(schema_keys("output"));
  OutputSettings settings;
  settings.snapshots = output.boolean_or("snapshots", settings.snapshots);
  settings.snapshot_interval =
      output.number_or("snapshot_interval", settings.snapshot_interval, Interval::non_negative());
  settings.checkpoint_interval =
      output.number_or("checkpoint_interval", settings.checkpoint_interval, Interval::non_negative());
  settings.checkpoint_wall_interval =
      output.number_or("checkpoint_wall_interval", settings.checkpoint_wall_interval, Interval::non_negative());
  return settings;
}

}  // namespace lcmsph::case_detail
