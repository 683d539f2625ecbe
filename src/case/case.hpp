#pragma once
// The validated case: plain data, SI units, everything the solver needs and nothing from TOML.
// Produced by load_case() (case_loader.hpp); every field has already been checked.
#include <optional>
#include <string>
#include <vector>

#include "case/solver_kind.hpp"
#include "common/vec2.hpp"
#include "common/vec3.hpp"

namespace lcmsph {

enum class KernelType { quartic, wendland_c2 };
enum class DarcyForm { local, smoothed };          // local: -eps mu v_i/(K rho_i); smoothed: eq. (10) 3rd term
enum class ViscosityForm { strain_rate, off };     // strain_rate: eq. (10) 2nd term with eq. (12)
// symmetric: eq. (10) 1st term as the paper writes it; consistent: physics/pressure_gradient's form for
// zoned porosity; automatic: consistent where a zone's porosity differs and no capillary jump is at the front.
enum class PressureGradientForm { automatic, symmetric, consistent };
// The periodic re-initialisation of the resin's density (physics/density_filter.hpp).
enum class DensityFilter { off, shepard, mls };
enum class CapillaryMode { off, automatic, fixed };  // automatic: eqs. (3)-(4)

struct Polygon {
  std::vector<Vec2> points;                // closed implicitly, either orientation
};

struct SimulationSettings {
  SolverKind solver = SolverKind::wcsph;
  int dimension = 2;               // 3: a part from a CAD file ([mold] file); read and seeded, not yet run
  double end_time = 0.0;           // s
  double output_interval = 0.0;    // s
  double fill_threshold = 0.99;    // wetted fraction at which the mold counts as filled
  Vec2 gravity{0.0, 0.0};          // m/s^2
};

struct ResinProperties {
  double viscosity = 0.0;          // Pa s
  double density = 0.0;            // kg/m^3
  double surface_tension = 0.0;    // N/m
  double contact_angle_deg = 0.0;  // degrees
};

// A preform's permeability tensor by its principal values: K1 along the direction at `angle_deg` to the
// x axis, K2 across it (a fabric's warp and weft, or a draped ply's fibre direction).
struct PreformProperties {
  double porosity = 0.0;           // (0, 1]
  double permeability = 0.0;       // K1, m^2
  double permeability_2 = 0.0;     // K2, m^2 (= K1: isotropic)
  double angle_deg = 0.0;          // direction of K1, degrees counter-clockwise from x
  double forchheimer = 0.0;        // F_iner of eq. (2), dimensionless; 0 switches the term off
  // 3D (simulation.dimension = 3): K3, m^2 (default K2), and the principal frame, K1 along axis_1 and K2
  // along axis_2 (unit and orthogonal; default x and y), K3 along axis_1 x axis_2.
  double permeability_3 = 0.0;
  Vec3 axis_1{1.0, 0.0, 0.0}, axis_2{0.0, 1.0, 0.0};
  bool isotropic() const { return permeability_2 == permeability; }
};

// A region of the mold with its own preform (a denser patch, a ply drop, a race-tracking channel along
// an edge): a polygon less its holes. Zones may overlap; where they do, the later one in the file wins.
struct ZoneSpec {
  std::string name;
  Polygon outline;
  std::vector<Polygon> holes;
  PreformProperties preform;       // the keys the zone leaves out are the [preform]'s
};

// How the capillary jump at the front enters the weakly compressible solver (docs/model.md, "The weakly
// compressible closure"): `background` measures the solver's pressure from p_c, so the front is at zero
// solver pressure, the resin is never put in tension by p_c and c_s need not cover |p_c|; `csf` is the
// paper's literal form (pressure from 0, CSF force 2 p_c n at the front, c_s covering |p_c|).
enum class CapillaryMethod { background, csf };

struct CapillarySettings {
  CapillaryMode mode = CapillaryMode::off;
  double pressure = 0.0;           // Pa, only for mode == fixed (sign as eq. 3: negative when wetting)
  CapillaryMethod method = CapillaryMethod::background;
};

struct SphSettings {
  double spacing = 0.0;                    // m, lattice spacing of the particles
  double smoothing_ratio = 1.5;            // h / spacing
  KernelType kernel = KernelType::quartic;
  double max_density_variation = 0.01;     // zeta of eq. (14)
  std::optional<double> sound_speed;       // m/s; eq. (14) when absent
  std::optional<double> time_step;         // s; CFL/viscous/drag limits when absent
  double cfl = 0.25;                       // C of dt = C h / (c_s + |v|max)
  DarcyForm darcy = DarcyForm::local;
  PressureGradientForm pressure_gradient = PressureGradientForm::automatic;
  ViscosityForm viscosity = ViscosityForm::strain_rate;
  int wall_layers = 0;                     // 0: enough layers to cover the kernel support
  double shifting = 0.0;                   // A of the particle shifting dr = -A h |v| dt grad C; 0: off
  // delta of delta-SPH's density diffusion (physics/density_diffusion); 0: off. Absent: 0.1 where a
  // zone's porosity differs from the bulk's (its consistent pressure gradient needs it), else off.
  std::optional<double> density_diffusion;
  DensityFilter density_filter = DensityFilter::off;
  int density_filter_every = 30;           // steps between two re-initialisations
};

struct Circle {
  Vec2 centre;
  double radius = 0.0;
  std::string name = {};                   // optional; a gate names the hole it runs round by it
};

// A length unit of [mold] unit: its name as the case gives it and its size in metres.
struct LengthUnit {
  std::string name = "m";
  double metres = 1.0;
};

struct MoldGeometry {
  Polygon outline;                         // 2D
  std::vector<Polygon> polygon_holes;
  std::vector<Circle> circle_holes;
  // 3D: the part's CAD or mesh file (the path as the case gives it, relative to the case file's
  // directory, and resolved) and the unit its lengths are in.
  std::string file = {};
  std::string file_path = {};
  LengthUnit unit = {};
};

// Where a gate or vent of a 3D part is (simulation.dimension = 3): a named surface of the part's file;
// the part's surface within a ball (a point with a radius), or within it and facing `normal` (a disc on
// a face), or facing `normal` within a rectangle (`length` along `along`, `width` across it, centred on
// `centre`, as deep as it is long); or, for a gate, a port cut out of the part: a sphere inside it, or a
// hemisphere on a wall (the sphere centred on the wall's surface, its half inside the part).
enum class PartPlaceShape { surface, ball, disc, rectangle, sphere_port, hemisphere_port };
struct PartPlace {
  PartPlaceShape shape = PartPlaceShape::surface;
  std::string surface = {};                // shape surface: the name
  Vec3 centre = {};                        // m
  double radius = 0.0;                     // m
  Vec3 normal = {};                        // unit; shapes disc and rectangle: the face's outward normal
  Vec3 along = {};                         // unit, normal to `normal`; shape rectangle: its length's direction
  double length = 0.0, width = 0.0;        // m; shape rectangle
  bool is_port() const { return shape == PartPlaceShape::sphere_port || shape == PartPlaceShape::hemisphere_port; }
};

// How a gate drives the resin: a constant interstitial velocity U normal to the gate (the paper's; the
// resin flow rate is eps U w), or a constant pressure relative to ambient (the usual industrial mode).
enum class GateDrive { velocity, pressure };

struct GateSpec {
  std::string name;
  Vec2 from, to;                           // a segment of the outline (when hole < 0)
  int hole = -1;                           // >= 0: the whole boundary of circle hole `hole` (index into
                                           // MoldGeometry::circle_holes), a central injection port
  GateDrive drive = GateDrive::velocity;
  double velocity = 0.0;                   // m/s, interstitial velocity normal to the gate, into the mold
                                           // (the largest of a ramp)
  double pressure = 0.0;                   // Pa relative to ambient, for drive == pressure (the largest
                                           // of a ramp)
  // A ramp of the drive: (time s, velocity m/s or pressure Pa), times increasing, linear between them
  // and held beyond the ends; empty: the constant velocity or pressure above.
  std::vector<Vec2> ramp = {};
  // When the gate opens and closes (sequential injection): at a time, or when resin first reaches a
  // named [[sensor]] ("" for none). Without either it is open from the start; without a close it
  // stays open. A closed gate is a wall.
  std::optional<double> open_at = {}, close_at = {};  // s
  std::string open_when = {}, close_when = {};        // sensor names
  PartPlace part = {};                     // 3D: where it is (from, to and hole are 2D's)
};

struct VentSpec {
  std::string name;
  Vec2 from, to;
  // When the vent is clamped shut (a closed vent is a wall from then on): at a time, or when resin
  // reaches it (close_when = "arrival": the first resin through it) or a named [[sensor]]. Neither: open
  // throughout.
  std::optional<double> close_at = {};  // s
  std::string close_when = {};          // "arrival" or a sensor's name
  PartPlace part = {};                  // 3D: where it is (from and to are 2D's)
  bool closes() const { return close_at.has_value() || !close_when.empty(); }
};
inline constexpr const char* kVentArrival = "arrival";  // close_when: when resin first leaves through it

// A named point of the cavity (a pressure transducer or a dielectric flow sensor in the mold): the run
// records when resin first reaches it and its pressure over time (sensors.csv, summary.json).
struct SensorSpec {
  std::string name;
  Vec2 at;
  Vec3 at_3d = {};  // 3D: where it is (at is 2D's)
};

// The Darcy-projection solver (simulation.solver = "darcy"): one pressure solve per step.
enum class LinearSolverKind { automatic, cg, amg };  // automatic: per solve, CG up to 25,000 unknowns, else AMG

struct DarcySettings {
  double courant = 0.25;                   // C of dt = C h / |v|max
  LinearSolverKind linear_solver = LinearSolverKind::automatic;
  double tolerance = 1e-6;                 // relative residual of the pressure solve (docs/darcy-solver.md)
  double shifting = 2.0;                   // A of the particle shifting; 0: off
  std::optional<double> max_time_step;     // s; none: only the Courant limit
};

// The air in the preform. Pressures elsewhere are gauge (relative to ambient); this is the absolute
// pressure of the ambient air, which a dry spot's air starts at when it is trapped (issue 6).
enum class TrappedAirModel { isothermal, escapes };  // escapes: a dry spot fills as if it were vented
struct AirSettings {
  double ambient_pressure = 101325.0;      // Pa absolute; 0: a vacuum (trapped air holds nothing)
  TrappedAirModel trapped = TrappedAirModel::isothermal;
  bool models_trapped_air() const { return trapped == TrappedAirModel::isothermal && ambient_pressure > 0.0; }
};

struct OutputSettings {
  bool snapshots = true;                   // particles.pvd + particles/*.vtp
  double snapshot_interval = 0.0;          // s; 0 means every output interval
  double checkpoint_interval = 0.0;        // simulated s between checkpoints; 0: none by simulated time
  double checkpoint_wall_interval = 600.0; // wall-clock s between checkpoints; 0: none by wall time
};

struct Case {
  std::string source_path;                 // the file it came from (for messages)
  std::string toml_text;                   // the case as run (overrides applied), written as case.toml
  SimulationSettings simulation;
  ResinProperties resin;
  PreformProperties preform;
  std::vector<ZoneSpec> zones;             // in file order: a later zone wins where they overlap
  CapillarySettings capillary;
  SphSettings sph;
  DarcySettings darcy;
  AirSettings air;
  MoldGeometry mold;
  std::vector<GateSpec> gates;
  std::vector<VentSpec> vents;
  std::vector<SensorSpec> sensors;
  OutputSettings output;
};

}  // namespace lcmsph
