#include "solvers/run_simulation.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "checkpoint/checkpoint_file.hpp"
#include "common/state_stream.hpp"
#include "common/atomic_file.hpp"
#include "output/geometry_json.hpp"
#include "output/progress.hpp"
#include "output/run_recorder.hpp"
#include "solvers/fill_solver.hpp"
#include "solvers/solver_registry.hpp"

namespace lcmsph {

namespace {

constexpr double kMilestones[] = {0.5, 0.9, 0.95, 0.99};
constexpr int kHealthCheckEvery = 20;  // steps between NaN / density checks (and good-state backups)
constexpr std::string_view kPayloadTag = "lcmsph-run";

// The loop's own state: what a checkpoint needs besides the solver's and the recorder's.
struct LoopState {
  std::vector<std::pair<double, double>> milestones;  // (fraction, time) reached
  std::uint64_t next_milestone = 0;
  long long next_output = 1, next_snapshot = 1, next_checkpoint = 1;
  double previous_fraction = 0.0;
  double particle_steps = 0.0;
  double wall_before = 0.0;  // wall time of the earlier parts of a resumed run
  int resumes = 0;
  // The solver's whole state at the last health check that passed (FillSolver::save_state): a run
  // that diverges goes back to it, counters and gates included.
  std::string last_good;

  void save(StateWriter& out) const {
    out.section("loop");
    out.value<std::uint64_t>(milestones.size());
    for (const auto& [fraction, time] : milestones) {
      out.value(fraction);
      out.value(time);
    }
    for (long long v : {static_cast<long long>(next_milestone), next_output, next_snapshot, next_checkpoint,
                        static_cast<long long>(resumes)})
      out.value(v);
    for (double v : {previous_fraction, particle_steps, wall_before}) out.value(v);
    out.text(last_good);
  }
  void load(StateReader& in) {
    in.section("loop");
    const auto count = in.value<std::uint64_t>();
    if (count > std::size(kMilestones)) throw CheckpointError("checkpoint layout: too many fill milestones");
    milestones.resize(count);
    for (auto& [fraction, time] : milestones) {
      in.value(fraction);
      in.value(time);
    }
    long long milestone = 0, resumed = 0;
    for (long long* v : {&milestone, &next_output, &next_snapshot, &next_checkpoint, &resumed}) in.value(*v);
    next_milestone = static_cast<std::uint64_t>(milestone);
    resumes = static_cast<int>(resumed);
    for (double* v : {&previous_fraction, &particle_steps, &wall_before}) in.value(*v);
    last_good = in.text();
  }
};

std::string state_of(const FillSolver& solver) {
  StateWriter out;
  solver.save_state(out);
  return out.take();
}

nlohmann::json derived_json(const FillSolver& solver, double wall_s, double particle_steps) {
  const DerivedParameters& d = solver.derived();
  return {
      {"smoothing_length_m", d.model.smoothing_length},
      {"spacing_m", d.model.spacing},
      {"fill_time_lower_bound_s", d.fill_time_lower_bound},
      {"capillary_pressure_Pa", d.model.capillary_pressure},
      {"threads", omp_get_max_threads()},
      {"particle_steps", particle_steps},  // sum over steps of all particles (resin, wall, gate buffer)
      {"particle_steps_per_s", wall_s > 0 ? particle_steps / wall_s : 0.0},
      {"final_time_s", solver.time()},
  };
}

// A checkpoint's payload starts with the case as run and the thread count.
void write_checkpoint_header(StateWriter& out, const Case& c) {
  out.section(kPayloadTag);
  out.text(c.toml_text);
  out.value<int>(omp_get_max_threads());
}

void read_checkpoint_header(StateReader& in, const Case& c) {
  in.section(kPayloadTag);
  if (in.text() != c.toml_text) throw CheckpointError("the checkpoint is of another case than case.toml");
  const int threads = in.value<int>();
  if (threads != omp_get_max_threads())
    fmt::print(stderr, "note: the checkpoint was written on {} thread(s), this run has {} (both solvers give the "
               "same bits on 1 and 2 threads: tests/cli/test_determinism.cpp)\n", threads, omp_get_max_threads());
}

// summary.json's numbers; the caller adds the status, the message and the fill time.
RunSummary final_summary(const RunRecorder& recorder, const FillSolver& solver, const LoopState& loop, double wall_s) {
  RunSummary s = recorder.summary(solver);
  s.wall_s = wall_s;
  s.fill_milestones = loop.milestones;
  s.extra = derived_json(solver, wall_s, loop.particle_steps);
  s.extra.update(solver.summary_json());
  s.extra["resumes"] = loop.resumes;
  if (!recorder.sensors().empty()) s.extra["sensors"] = recorder.sensors().summary_json();
  s.extra["dry_spots"] = recorder.dry_spots().summary_json();
  if (solver.trapped_air().enabled()) s.extra["trapped_air"] = solver.trapped_air().summary_json();
  return s;
}

}  // namespace

RunOutcome run_simulation(const Case& c, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto wall_elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  const std::filesystem::path& dir = options.out_dir;
  write_file_atomically(dir / "case.toml", c.toml_text);
  write_geometry_json(dir / "geometry.json", c);

  const std::unique_ptr<FillSolver> solver_owner = make_fill_solver(c);
  FillSolver& solver = *solver_owner;
  LoopState loop;
  std::optional<StateReader> resume;
  if (options.resume_payload) {
    resume.emplace(*options.resume_payload);
    read_checkpoint_header(*resume, c);
    loop.load(*resume);
  }
  RunRecorder recorder(c, dir, solver, resume ? &*resume : nullptr);
  if (resume) {
    solver.load_state(*resume);
    if (!resume->at_end()) throw CheckpointError("checkpoint layout: bytes left after the state");
    ++loop.resumes;
  } else {
    loop.previous_fraction = solver.filled_fraction();
    loop.last_good = state_of(solver);
    recorder.sample(solver);
    recorder.snapshot(solver);
    recorder.track_fill(solver);
  }

  const CheckpointDirectory checkpoints(dir / "checkpoints");
  std::filesystem::path last_checkpoint = options.resumed_from;
  auto last_checkpoint_wall = std::chrono::steady_clock::now();
  auto write_checkpoint = [&] {
    StateWriter out;
    write_checkpoint_header(out, c);
    const double wall_before = loop.wall_before;
    loop.wall_before += wall_elapsed();  // what a resume adds its own wall time to
    loop.save(out);
    loop.wall_before = wall_before;
    recorder.save_state(out);
    solver.save_state(out);
    last_checkpoint = checkpoints.write(solver.steps(), out.bytes());
    last_checkpoint_wall = std::chrono::steady_clock::now();
  };

  ProgressReporter progress(stderr, c.simulation.end_time, c.simulation.output_interval,
                            options.show_progress && stream_is_terminal(stderr));
  const double output_interval = c.simulation.output_interval;
  const double snapshot_interval = c.output.snapshot_interval > 0 ? c.output.snapshot_interval : output_interval;
  const double checkpoint_interval = c.output.checkpoint_interval;
  const double checkpoint_wall_interval = c.output.checkpoint_wall_interval;
  const double density_limit = 5.0 * c.sph.max_density_variation;
  auto due = [](double t, long long next, double interval) { return t >= next * interval - 1e-9 * interval; };
  auto advance = [](double t, long long& next, double interval) {
    while (next * interval <= t + 1e-9 * interval) ++next;
  };

  RunOutcome outcome;
  RunSummary& s = outcome.summary;
  std::optional<double> fill_time;
  std::string status, message;
  int signal_number = 0;
  const bool scheduled_gates = !gates_are_constant(c.gates);
  while (status.empty()) {
    loop.particle_steps += static_cast<double>(solver.particles().size());
    if (scheduled_gates) {
      const SensorRecorder& sensors = recorder.sensors();
      auto first_wet = [&](const std::string& name) { return sensors.first_wet(name); };
      std::vector<GateState> states;
      for (const GateSpec& g : c.gates) states.push_back(gate_state(g, solver.time(), first_wet));
      solver.set_gates(states);
    }
    solver.step();
    recorder.track_sensors(solver);
    const double t = solver.time();
    const double fraction = solver.filled_fraction();
    recorder.integrate(0.5 * (fraction + loop.previous_fraction), solver.time_step());
    // Times of crossing by linear interpolation within the step.
    auto crossing_time = [&](double target) {
      const double tau = (target - loop.previous_fraction) / std::max(fraction - loop.previous_fraction, 1e-300);
      return t - solver.time_step() * (1.0 - std::clamp(tau, 0.0, 1.0));
    };
    while (loop.next_milestone < std::size(kMilestones) && fraction >= kMilestones[loop.next_milestone]) {
      loop.milestones.emplace_back(kMilestones[loop.next_milestone], crossing_time(kMilestones[loop.next_milestone]));
      ++loop.next_milestone;
    }
    const bool filled = fraction >= c.simulation.fill_threshold;
    if (filled) fill_time = crossing_time(c.simulation.fill_threshold);
    loop.previous_fraction = fraction;

    if (solver.steps() % kHealthCheckEvery == 0) {
      const std::string problem = solver.check_health(density_limit);
      if (!problem.empty()) {
        status = "diverged";
        message = solver_entry(c.simulation.solver).divergence_advice(c, solver, problem);
        recorder.sample(solver);  // the state that failed, so the series and maxima show it
        break;
      }
      recorder.track_fill(solver);
      loop.last_good = state_of(solver);
    }
    const bool at_end = t >= c.simulation.end_time - 1e-12 * c.simulation.end_time;
    if (filled) status = "filled";
    else if (at_end) status = "end_time";

    const bool sample_now = due(t, loop.next_output, output_interval) || !status.empty();
    if (sample_now) {
      recorder.sample(solver);
      advance(t, loop.next_output, output_interval);
      progress.update(t, fraction, wall_elapsed());
    }
    const bool snapshot_now = due(t, loop.next_snapshot, snapshot_interval) || !status.empty();
    if (snapshot_now) {
      recorder.snapshot(solver);
      advance(t, loop.next_snapshot, snapshot_interval);
    }
    const bool checkpoint_due =
        (checkpoint_interval > 0.0 && due(t, loop.next_checkpoint, checkpoint_interval)) ||
        (checkpoint_wall_interval > 0.0 &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_wall).count() >=
             checkpoint_wall_interval);
    if (checkpoint_interval > 0.0) advance(t, loop.next_checkpoint, checkpoint_interval);
    if (status.empty() && options.interrupt && options.interrupt->load() != 0) {
      // The checkpoint holds the state after this step's regular outputs; the last row and snapshot
      // below are for the user's view only (a resume cuts the series back to the checkpoint's rows).
      signal_number = options.interrupt->load();
      write_checkpoint();
      status = "interrupted";
      if (!sample_now) recorder.sample(solver);
      if (!snapshot_now) recorder.snapshot(solver);
    } else if (status.empty() && checkpoint_due) {
      write_checkpoint();
    }
  }

  if (status == "diverged") {
    StateReader good(loop.last_good);
    solver.load_state(good);
    recorder.snapshot(solver.particles(), solver.time(), solver.output_pressure_datum(), "last_good");
  }
  if (status != "diverged" && status != "interrupted") recorder.track_fill(solver);
  // An interrupted run keeps timeseries.csv.partial for its resume; the others end their files.
  if (status != "interrupted") recorder.finish();
  const double wall_s = loop.wall_before + wall_elapsed();
  s = final_summary(recorder, solver, loop, wall_s);
  s.fill_time_s = fill_time;
  s.status = status;
  s.message = message;
  if (status == "interrupted") {
    s.message = fmt::format("stopped by signal {}; continue with: lcmsph run --resume {}", signal_number, dir.string());
    s.extra["checkpoint"] = std::filesystem::relative(last_checkpoint, dir).string();
  }
  write_summary_json(dir / "summary.json", s);
  progress.finish(fmt::format("{}: t = {:.4g} s, filled {:.2f} %, {} steps, {:.1f} s wall{}", status, solver.time(),
                              100.0 * solver.filled_fraction(), solver.steps(), wall_s,
                              s.message.empty() ? "" : " - " + s.message));
  outcome.exit_code = status == "diverged" ? 3 : status == "interrupted" ? 128 + signal_number : 0;
  return outcome;
}

}  // namespace lcmsph
