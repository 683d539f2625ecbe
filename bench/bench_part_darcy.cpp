// The 3D part's Darcy step (solvers/darcy_part_solver) on a cube of N spacings a side (the argument)
// with a spherical port of 3 spacings at its centre held at 1 bar, timed from a quarter full on:
// N = 22, 46 and 100 give about 10^4, 10^5 and 10^6 cavity nodes. Counters: particles (every one the
// step loops over: cavity, walls, the port's buffer), filled_fraction, us_per_particle_step.
// Run: build/bench/lcmsph_bench --benchmark_filter=part_darcy
#include <benchmark/benchmark.h>

#include <chrono>

#include "geometry/closed_surface.hpp"
#include "solvers/darcy_part_solver.hpp"

namespace {

using namespace lcmsph;

// The cube [-s/2, s/2]^3, outward.
SurfaceMesh cube(double side) {
  SurfaceMesh m;
  const double h = 0.5 * side;
  for (int k = 0; k < 8; ++k) m.vertices.push_back({k & 1 ? h : -h, k & 2 ? h : -h, k & 4 ? h : -h});
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({static_cast<std::uint32_t>(q[0]), static_cast<std::uint32_t>(q[1]), static_cast<std::uint32_t>(q[2])});
    m.triangles.push_back({static_cast<std::uint32_t>(q[0]), static_cast<std::uint32_t>(q[2]), static_cast<std::uint32_t>(q[3])});
  }
  m.face_of_triangle.assign(m.triangles.size(), 1);
  return m;
}

void part_darcy_step(benchmark::State& state) {
  const double dx = 1e-3;
  const LengthUnit metres{"m", 1.0};
  Case c;
  c.simulation.solver = SolverKind::darcy_cv;
  c.simulation.dimension = 3;
  c.simulation.end_time = 1e6;
  c.resin.viscosity = 0.1;
  c.resin.density = 1000.0;
  c.preform.porosity = 0.5;
  c.preform.permeability = c.preform.permeability_2 = c.preform.permeability_3 = 1e-10;
  c.sph.spacing = dx;
  c.mold.unit = metres;
  GateSpec port;
  port.name = "port";
  port.drive = GateDrive::pressure;
  port.pressure = 1e5;
  port.part = {PartPlaceShape::sphere_port, "", {0.0, 0.0, 0.0}, 3.0 * dx};
  c.gates = {port};
  SeededPart part;
  part.surface = cube(static_cast<double>(state.range(0)) * dx);
  orient_outward(part.surface, metres);
  part.lattice = make_solid_lattice(part.surface, dx);
  part.nodes = solid_nodes(part.surface, part.lattice, metres);
  DarcyPartSolver s(c, std::move(part));
  while (s.filled_fraction() < 0.25) s.step();
  long long steps = 0;
  double seconds = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    s.step();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++steps;
  }
  const double n = static_cast<double>(s.particles().size());
  state.counters["particles"] = n;
  state.counters["filled_fraction"] = s.filled_fraction();
  state.counters["us_per_particle_step"] = 1e6 * seconds / (n * static_cast<double>(steps));
}

}  // namespace

BENCHMARK(part_darcy_step)->Arg(22)->Arg(46)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(20);
