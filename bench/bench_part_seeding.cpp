// Seeding a 3D part, stage by stage, on the shipped curved panel (examples/cad/curved_panel.step) at
// the spacing in micrometres given as the argument (1300: the example's, 99,319 nodes; 500: 1.73
// million):
//   part_read:        the CAD reader (lcmsph-cad: Gmsh meshes the faces) and reading its answer;
//   part_inside:      the lattice's nodes inside the surface (solid_nodes), counter nodes_per_s;
//   part_walls:       the wall-thickness check through every node (thinnest_wall);
//   part_boundary:    the gates, the vent and the boundary nodes (PartOpenings, seed_part_boundary).
// Run: build/bench/lcmsph_bench --benchmark_filter=part_
#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>

#include "case/case_loader.hpp"
#include "geometry/closed_surface.hpp"
#include "geometry/part_boundary.hpp"
#include "geometry/wall_thickness.hpp"

namespace {

const std::string kCase = std::string(LCMSPH_EXAMPLES) + "/cad/curved_panel.toml";

double spacing_of(const benchmark::State& state) { return static_cast<double>(state.range(0)) * 1e-6; }

lcmsph::SurfaceMesh read_surface(const lcmsph::Case& c, double dx) {
  lcmsph::SurfaceMesh mesh = lcmsph::read_cad_surface(c.mold.file_path, c.mold.unit, lcmsph::kSurfaceMeshSpacings * dx);
  lcmsph::weld_vertices(mesh);
  lcmsph::check_closed(mesh, c.mold.unit);
  lcmsph::orient_outward(mesh, c.mold.unit);
  return mesh;
}

void part_read(benchmark::State& state) {
  const lcmsph::Case c = lcmsph::load_case(kCase);
  for (auto _ : state) {
    const lcmsph::SurfaceMesh mesh = read_surface(c, spacing_of(state));
    state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
  }
}

void part_inside(benchmark::State& state) {
  const lcmsph::Case c = lcmsph::load_case(kCase);
  const double dx = spacing_of(state);
  const lcmsph::SurfaceMesh mesh = read_surface(c, dx);
  const lcmsph::Lattice3 lattice = lcmsph::make_solid_lattice(mesh, dx);
  std::size_t nodes = 0;
  for (auto _ : state) nodes = lcmsph::solid_nodes(mesh, lattice, c.mold.unit).size();
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["nodes_per_s"] = benchmark::Counter(static_cast<double>(nodes), benchmark::Counter::kIsIterationInvariantRate);
}

void part_walls(benchmark::State& state) {
  omp_set_num_threads(2);
  const lcmsph::Case c = lcmsph::load_case(kCase);
  const lcmsph::SeededPart part = lcmsph::seed_part(c.mold, spacing_of(state));
  std::vector<lcmsph::Vec3> nodes;
  for (const auto& n : part.nodes) nodes.push_back(part.lattice.node(n));
  for (auto _ : state) benchmark::DoNotOptimize(lcmsph::thinnest_wall(part.surface, nodes, 3.0 * part.lattice.spacing));
  state.counters["nodes_per_s"] =
      benchmark::Counter(static_cast<double>(nodes.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void part_boundary(benchmark::State& state) {
  const lcmsph::Case c = lcmsph::load_case(kCase);
  const lcmsph::SeededPart seeded = lcmsph::seed_part(c.mold, spacing_of(state));
  const lcmsph::PartOpenings openings(seeded.surface, c.gates, c.vents, c.mold.unit, seeded.lattice.spacing);
  std::size_t boundary = 0;
  for (auto _ : state) {
    lcmsph::SeededPart part = seeded;
    boundary = lcmsph::seed_part_boundary(part, openings, 3).size();
  }
  state.counters["boundary_nodes"] = static_cast<double>(boundary);
}

}  // namespace

BENCHMARK(part_read)->Arg(1300)->Arg(500)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(part_inside)->Arg(1300)->Arg(500)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(part_walls)->Arg(1300)->Arg(500)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(part_boundary)->Arg(1300)->Arg(500)->UseRealTime()->Unit(benchmark::kMillisecond);
