// The Darcy-projection solver against the weakly compressible one on the paper's case 1 (single gate,
// 1 mm, 0.05 m/s), in one run of this binary:
//   case1_darcy_fill:   the whole fill to the case's 99 % with the Darcy solver (wall time = the
//                       benchmark's real time; counter steps);
//   case1_window/darcy, case1_window/wcsph: both solvers over the same first 0.1 s of simulated time
//                       (the WCSPH fill takes 30 min here, see docs/performance.md): counter sim_s_per_wall_s, whose
//                       ratio is the speed-up on equal work.
//   panel_darcy_10s:    the 1 m x 0.5 m panel (2 mm, 125,000 particles when full, AMG) for its first
//                       10 s of simulated time (the whole fill: `lcmsph run examples/darcy/panel_1m_2bar.toml`).
// Run: build/bench/lcmsph_bench --benchmark_filter='case1|panel'
#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>

#include "case/case_loader.hpp"
#include "solvers/fill_solver.hpp"
#include "solvers/solver_registry.hpp"

namespace {

lcmsph::Case case1(const std::string& solver) {
  return lcmsph::load_case(std::string(LCMSPH_EXAMPLES) + "/paper/case1_single_gate.toml",
                           {"simulation.solver=\"" + solver + "\""});
}

void case1_darcy_fill(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  long long steps = 0;
  for (auto _ : state) {
    // The README's main job: case 1 by the Darcy solver, to 99 % filled (about 4.3 s simulated).
    const lcmsph::Case c = lcmsph::load_case(std::string(LCMSPH_EXAMPLES) + "/darcy/case1_single_gate.toml");
    const auto solver = lcmsph::make_fill_solver(c);
    while (solver->filled_fraction() < c.simulation.fill_threshold && solver->time() < c.simulation.end_time)
      solver->step();
    steps = solver->steps();
    state.counters["fill_time_s"] = solver->time();
  }
  state.counters["steps"] = static_cast<double>(steps);
}

void case1_window(benchmark::State& state, const std::string& name) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  constexpr double kWindow = 0.1;  // s of simulated time
  for (auto _ : state) {
    const auto solver = lcmsph::make_fill_solver(case1(name));
    while (solver->time() < kWindow) solver->step();
    state.counters["steps"] = static_cast<double>(solver->steps());
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(kWindow, benchmark::Counter::kIsIterationInvariantRate);
}

void panel_darcy_10s(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const auto solver = lcmsph::make_fill_solver(
        lcmsph::load_case(std::string(LCMSPH_EXAMPLES) + "/darcy/panel_1m_2bar.toml"));
    while (solver->time() < 10.0) solver->step();
    state.counters["steps"] = static_cast<double>(solver->steps());
    state.counters["filled_fraction"] = solver->filled_fraction();
  }
}

}  // namespace

BENCHMARK(case1_darcy_fill)->Arg(1)->Arg(2)->Iterations(1)->Repetitions(3)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(case1_window, darcy, std::string("darcy"))->Arg(1)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(case1_window, wcsph, std::string("wcsph"))->Arg(1)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(panel_darcy_10s)->Arg(1)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
