#include "solvers/run_simulation.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "checkpoint/checkpoint_file.hpp"
#include "common/atomic_file.hpp"
#include "common/state_stream.hpp"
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

struct FillMilestone {
  double fraction = 0.0, time = 0.0;  // s: when the filled fraction first reached `fraction`
};

// Events at the first step at or past each multiple of an interval: output rows, snapshots,
// checkpoints by simulated time. An interval of 0 is never due.
struct Cadence {
  double interval = 0.0;
  long long next = 1;  // the multiple the next event waits for
  bool due(double t) const { return interval > 0.0 && t >= next * interval - 1e-9 * interval; }
  void pass(double t) {
    if (interval > 0.0)
      while (next * interval <= t + 1e-9 * interval) ++next;
  }
};

// The loop's own state: what a checkpoint needs besides the solver's and the recorder's.
struct LoopState {
  std::vector<FillMilestone> milestones;  // those reached, in the order of kMilestones
  Cadence output, snapshot, checkpoint;
  double previous_fraction = 0.0;
  double particle_steps = 0.0;
  double wall_before = 0.0;  // wall time of the earlier parts of a resumed run
  int resumes = 0;
  // The solver's whole state at the last health check that passed: a run that diverges goes back
  // to it, counters and gates included.
  std::string last_good;

  void serialise(StateArchive& a) {
    a.section("loop");
    a.values(milestones);
    a.require(milestones.size() <= std::size(kMilestones), "too many fill milestones");
    for (Cadence* c : {&output, &snapshot, &checkpoint}) a.value(c->next);
    a.value(resumes);
    for (double* v : {&previous_fraction, &particle_steps, &wall_before}) a.value(*v);
    a.text(last_good);
  }
};

// The solver's state to go back to if the run turns unsound, written over `previous` (the one it
// replaces). It is counted first: it goes into previous's storage where that holds it, and otherwise
// the old storage is freed before the new is taken at the state's size. A buffer that grew on the
// write (libstdc++ doubles a string's capacity even on reserve) had held, with the old one, three
// times the state: on the panel at 2 mm 32 MB at the run's peak, a fifth of it.
void keep_fallback_state(FillSolver& solver, std::string& previous) {
  StateArchive size = StateArchive::counter(StateArchive::Use::fallback);
  solver.serialise(size);
  if (previous.capacity() < size.written()) std::string().swap(previous);
  StateArchive out(StateArchive::Use::fallback, std::move(previous));
  out.reserve(size.written());
  solver.serialise(out);
  previous = out.release();
}

void restore_state(FillSolver& solver, const std::string& state) {
  StateArchive in(state);
  solver.serialise(in);
}

// A checkpoint's payload starts with the case as run and the thread count.
void checkpoint_header(StateArchive& a, const Case& c) {
  a.section(kPayloadTag);
  std::string case_text = c.toml_text;
  a.text(case_text);
  if (a.loading() && case_text != c.toml_text) throw CheckpointError("the checkpoint is of another case than case.toml");
  int threads = omp_get_max_threads();
  a.value(threads);
  if (threads != omp_get_max_threads())
    fmt::print(stderr, "note: the checkpoint was written on {} thread(s), this run has {} (both solvers give the "
               "same bits on 1 and 2 threads: tests/cli/test_determinism.cpp)\n", threads, omp_get_max_threads());
}

// The process's peak resident memory so far (getrusage; Linux gives it in KiB): with one run in the
// process, the run's. 0 where it cannot be read.
long long peak_resident_bytes() {
  rusage usage{};
  return getrusage(RUSAGE_SELF, &usage) == 0 ? 1024LL * usage.ru_maxrss : 0;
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
      {"peak_rss_bytes", peak_resident_bytes()},
  };
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One run: the solver stepped until the mold fills, the end time is reached, the state goes bad or a
// signal arrives, with the observers fed and checkpoints written on their cadences.
class RunLoop {
 public:
  RunLoop(const Case& c, const RunOptions& options)
      : case_(c), options_(options), solver_owner_(make_fill_solver(c)), solver_(*solver_owner_),
        recorder_(c, options.out_dir, solver_, options.resume_payload.has_value()),
        checkpoints_(options.out_dir / "checkpoints"),
        progress_(stderr, c.simulation.end_time, c.simulation.output_interval,
                  options.show_progress && stream_is_terminal(stderr)) {
    loop_.output.interval = c.simulation.output_interval;
    loop_.snapshot.interval = c.output.snapshot_interval > 0 ? c.output.snapshot_interval : loop_.output.interval;
    loop_.checkpoint.interval = c.output.checkpoint_interval;
  }

  RunOutcome run() {
    start();
    std::optional<RunStatus> status;
    while (!status) status = advance();
    return finish(*status);
  }

 private:
  // A resumed run reads the loop's, the recorder's and the solver's state; a new one records t = 0.
  void start() {
    if (options_.resume_payload) {
      StateArchive in(*options_.resume_payload);
      serialise(in);
      if (!in.at_end()) throw CheckpointError("checkpoint layout: bytes left after the state");
      ++loop_.resumes;
      return;
    }
    loop_.previous_fraction = solver_.filled_fraction();
    keep_fallback_state(solver_, loop_.last_good);
    recorder_.sample(solver_);
    recorder_.snapshot(solver_);
    recorder_.track_fill(solver_);
  }

  // The whole checkpoint: what the run was, then the loop, the observers and the solver.
  void serialise(StateArchive& a) {
    checkpoint_header(a, case_);
    loop_.serialise(a);
    recorder_.serialise(a);
    solver_.serialise(a);
  }

  // One step and what follows it; the status once the run has ended.
  std::optional<RunStatus> advance() {
    loop_.particle_steps += static_cast<double>(solver_.particles().size());
    apply_gate_schedule();
    apply_vent_schedule();
    solver_.step();
    recorder_.track_sensors(solver_);
    const bool filled = track_fill_fraction();
    // A closed mold fed by a velocity gate is checked every step: its end comes within a few steps.
    const bool closed_and_fed = gate_feeding_a_closed_mold() != nullptr;
    if ((closed_and_fed || solver_.steps() % kHealthCheckEvery == 0) && !passes_health_check()) {
      if (sealed_when_unsound(unsound_problem_)) return RunStatus::sealed;  // ends with its last sound state
      recorder_.sample(solver_);  // the series and maxima show the unsound state
      return RunStatus::diverged;
    }
    const double t = solver_.time();
    std::optional<RunStatus> status;
    if (filled) status = RunStatus::filled;
    else if (sealed()) status = RunStatus::sealed;
    else if (t >= case_.simulation.end_time - 1e-12 * case_.simulation.end_time) status = RunStatus::end_time;
    const bool sampled = record_outputs(t, status.has_value());
    const bool checkpoint_due = loop_.checkpoint.due(t) || (case_.output.checkpoint_wall_interval > 0.0 &&
                                                            seconds_since(last_checkpoint_wall_) >=
                                                                case_.output.checkpoint_wall_interval);
    loop_.checkpoint.pass(t);
    if (!status && options_.interrupt && options_.interrupt->load() != 0) return interrupt(sampled);
    if (!status && checkpoint_due) write_checkpoint();
    return status;
  }

  // Gates that open, close or ramp: their state for the coming step, from the time and the sensors.
  void apply_gate_schedule() {
    if (constant_gates_) return;
    const SensorRecorder& sensors = recorder_.sensors();
    auto first_wet = [&](const std::string& name) { return sensors.first_wet(name); };
    std::vector<GateState> states;
    for (const GateSpec& g : case_.gates) states.push_back(gate_state(g, solver_.time(), first_wet));
    solver_.set_gates(states);
  }

  // Vents that close at a time, when resin reaches them or when their sensor is wetted: walls from the
  // coming step on.
  void apply_vent_schedule() {
    if (!closing_vents_) return;
    const std::vector<VentRecord>& records = solver_.vent_records();
    bool closed = false;
    for (std::size_t v = 0; v < case_.vents.size(); ++v) {
      const VentSpec& spec = case_.vents[v];
      if (!spec.closes() || !records[v].open()) continue;
      const bool shut = spec.close_at ? solver_.time() >= *spec.close_at
                        : spec.close_when == kVentArrival ? !std::isnan(records[v].arrival)
                                                          : !std::isnan(recorder_.sensors().first_wet(spec.close_when));
      if (!shut) continue;
      solver_.close_vent(v);
      closed = true;
    }
    // The last sound state with the vents closed, once for all that closed: a solver's fallback may
    // hold only what changes within one layout of its particles (the fixed-particle Darcy solver's does).
    if (closed) keep_fallback_state(solver_, loop_.last_good);
  }

  // Every vent closed while a velocity gate feeds: the resin has nowhere to go once the air is gone (the
  // air left, trapped, only takes it by compressing without bound). The gate that feeds, or none.
  const GateSpec* gate_feeding_a_closed_mold() {
    if (!closing_vents_) return nullptr;
    const std::vector<VentRecord>& records = solver_.vent_records();
    if (std::any_of(records.begin(), records.end(), [](const VentRecord& r) { return r.open(); })) return nullptr;
    const SensorRecorder& sensors = recorder_.sensors();
    auto first_wet = [&](const std::string& name) { return sensors.first_wet(name); };
    for (const GateSpec& g : case_.gates) {
      const GateState s = gate_state(g, solver_.time(), first_wet);
      if (g.drive == GateDrive::velocity && s.open && s.value > 0.0) return &g;
    }
    return nullptr;
  }

  // No air left: the filled fraction within half a particle's cell of the cavity, or every node of the
  // fill-time map wetted (the weakly compressible resin, compressed by the gate, fills the mold with
  // less than the cavity's volume m / rho).
  bool no_air_left() const {
    const double cell = solver_.model().spacing * solver_.model().spacing;
    if (solver_.filled_fraction() >= 1.0 - 0.5 * cell / solver_.derived().cavity_area) return true;
    const FillTimeMap& map = recorder_.fill_map();
    return map.wetted_nodes() == map.size();
  }

  std::string sealed_message(const GateSpec& gate, const std::string& what) const {
    const std::vector<VentRecord>& records = solver_.vent_records();
    auto last = std::max_element(records.begin(), records.end(),
                                 [](const VentRecord& a, const VentRecord& b) { return a.closed_at < b.closed_at; });
    const double speed = gate_state(gate, solver_.time(), [&](const std::string& name) {
                           return recorder_.sensors().first_wet(name);
                         }).value;
    return fmt::format("sealed at t = {:.4g} s: every vent is closed (the last, '{}', at {:.4g} s) and gate '{}' still "
                       "feeds {:.4g} m/s {}; give the gate a close_at or close_when, or leave a vent open",
                       solver_.time(), case_.vents[static_cast<std::size_t>(last - records.begin())].name,
                       last->closed_at, gate.name, speed, what);
  }

  // The run ends sealed when the air is gone.
  bool sealed() {
    const GateSpec* gate = gate_feeding_a_closed_mold();
    if (gate == nullptr || !no_air_left()) return false;
    message_ = sealed_message(*gate, "into a mold with no air left");
    return true;
  }

  // A state gone bad in a closed mold that a velocity gate feeds is that mold's end, not an instability
  // of the numerics: the trapped air's pressure rises without bound as the gate squeezes it (the weakly
  // compressible resin's density then runs away), or the last of the air is below what the Darcy
  // solver resolves and its pressure system has no free surface left. Named sealed, with what went.
  bool sealed_when_unsound(const std::string& problem) {
    const GateSpec* gate = gate_feeding_a_closed_mold();
    if (gate == nullptr) return false;
    restore_state(solver_, loop_.last_good);  // its numbers, not those of the state gone bad
    message_ = sealed_message(*gate, fmt::format("into a mold {:.4g} % filled, whose air takes no more ({})",
                                                 100.0 * solver_.filled_fraction(), problem));
    return true;
  }

  // The milestones the step crossed and the time the fill threshold was reached (linear within the
  // step); whether the mold is filled.
  bool track_fill_fraction() {
    const double t = solver_.time(), dt = solver_.time_step();
    const double fraction = solver_.filled_fraction(), before = loop_.previous_fraction;
    recorder_.integrate(0.5 * (fraction + before), dt);
    auto crossing_time = [&](double target) {
      const double tau = (target - before) / std::max(fraction - before, 1e-300);
      return t - dt * (1.0 - std::clamp(tau, 0.0, 1.0));
    };
    for (std::size_t next = loop_.milestones.size(); next < std::size(kMilestones) && fraction >= kMilestones[next];
         ++next)
      loop_.milestones.push_back({kMilestones[next], crossing_time(kMilestones[next])});
    loop_.previous_fraction = fraction;
    const bool filled = fraction >= case_.simulation.fill_threshold;
    if (filled) fill_time_ = crossing_time(case_.simulation.fill_threshold);
    return filled;
  }

  // A sound state is the new last good one; an unsound one leaves the reason and what to change.
  bool passes_health_check() {
    const std::string problem = solver_.check_health(5.0 * case_.sph.max_density_variation);
    if (!problem.empty()) {
      unsound_problem_ = problem;
      message_ = solver_entry(case_.simulation.solver).divergence_advice(case_, solver_, problem);
      return false;
    }
    recorder_.track_fill(solver_);
    keep_fallback_state(solver_, loop_.last_good);
    return true;
  }

  // The rows and snapshots due at t (all of them at the end of the run); whether a row was written.
  bool record_outputs(double t, bool at_end) {
    const bool sample = loop_.output.due(t) || at_end;
    if (sample) {
      recorder_.sample(solver_);
      loop_.output.pass(t);
      progress_.update(t, loop_.previous_fraction, seconds_since(wall_start_));  // this step's fraction
    }
    snapshot_written_ = loop_.snapshot.due(t) || at_end;
    if (snapshot_written_) {
      recorder_.snapshot(solver_);
      loop_.snapshot.pass(t);
    }
    return sample;
  }

  // The checkpoint holds the state after this step's regular outputs; the last row and snapshot are
  // for the user's view only (a resume cuts the series back to the checkpoint's rows).
  RunStatus interrupt(bool sampled) {
    signal_ = options_.interrupt->load();
    write_checkpoint();
    if (!sampled) recorder_.sample(solver_);
    if (!snapshot_written_) recorder_.snapshot(solver_);
    return RunStatus::interrupted;
  }

  // The state is streamed into the file (counted and checksummed first): a copy of it in memory
  // was a large run's peak (the panel at 1 mm: 150 MB, a fifth of the run's).
  void write_checkpoint() {
    const double wall_before = loop_.wall_before;
    loop_.wall_before += seconds_since(wall_start_);  // what a resume adds its own wall time to
    last_checkpoint_ = checkpoints_.write(solver_.steps(), [this](StateArchive& a) { serialise(a); });
    loop_.wall_before = wall_before;
    last_checkpoint_wall_ = std::chrono::steady_clock::now();
  }

  RunOutcome finish(RunStatus status) {
    if (status == RunStatus::diverged || !unsound_problem_.empty()) {
      restore_state(solver_, loop_.last_good);
      recorder_.snapshot(solver_.particles(), solver_.time(), solver_.output_pressure_datum(), "last_good");
      if (status == RunStatus::sealed) recorder_.sample(solver_);  // its last row: the last sound state
    } else if (status != RunStatus::interrupted) {
      recorder_.track_fill(solver_);
    }
    // An interrupted run keeps timeseries.csv.partial for its resume; the others end their files.
    if (status != RunStatus::interrupted) recorder_.finish();
    RunOutcome outcome;
    outcome.summary = summary(status, loop_.wall_before + seconds_since(wall_start_));
    write_summary_json(options_.out_dir / "summary.json", outcome.summary);
    const RunSummary& s = outcome.summary;
    progress_.finish(fmt::format("{}: t = {:.4g} s, filled {:.2f} %, {} steps, {:.1f} s wall{}", status_name(status),
                                 solver_.time(), 100.0 * solver_.filled_fraction(), solver_.steps(), s.wall_s,
                                 s.message.empty() ? "" : " - " + s.message));
    outcome.exit_code = status == RunStatus::diverged ? 3 : status == RunStatus::sealed ? 5
                        : status == RunStatus::interrupted ? 128 + signal_ : 0;
    return outcome;
  }

  // summary.json's numbers.
  RunSummary summary(RunStatus status, double wall_s) const {
    RunSummary s = recorder_.summary(solver_);
    s.status = status;
    s.fill_time_s = fill_time_;
    s.message = message_;
    s.wall_s = wall_s;
    for (const FillMilestone& m : loop_.milestones) s.fill_milestones.emplace_back(m.fraction, m.time);
    s.extra = derived_json(solver_, wall_s, loop_.particle_steps);
    s.extra.update(solver_.summary_json());
    s.extra["resumes"] = loop_.resumes;
    if (!recorder_.sensors().empty()) s.extra["sensors"] = recorder_.sensors().summary_json();
    s.extra["dry_spots"] = recorder_.dry_spots().summary_json();
    if (!case_.vents.empty()) s.extra["vents"] = vents_summary_json(case_, solver_.vent_records());
    if (solver_.trapped_air().enabled()) s.extra["trapped_air"] = solver_.trapped_air().summary_json();
    if (status == RunStatus::interrupted) {
      s.message = fmt::format("stopped by signal {}; continue with: lcmsph run --resume {}", signal_,
                              options_.out_dir.string());
      s.extra["checkpoint"] = std::filesystem::relative(last_checkpoint_, options_.out_dir).string();
    }
    return s;
  }

  const Case& case_;
  const RunOptions& options_;
  const bool constant_gates_ = gates_are_constant(case_.gates);  // no gate opens, closes or ramps
  const bool closing_vents_ = std::any_of(case_.vents.begin(), case_.vents.end(), [](const VentSpec& v) { return v.closes(); });
  const std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
  std::unique_ptr<FillSolver> solver_owner_;
  FillSolver& solver_;
  RunRecorder recorder_;
  const CheckpointDirectory checkpoints_;
  ProgressReporter progress_;
  LoopState loop_;
  std::filesystem::path last_checkpoint_ = options_.resumed_from;
  std::chrono::steady_clock::time_point last_checkpoint_wall_ = std::chrono::steady_clock::now();
  std::optional<double> fill_time_;
  std::string message_;
  std::string unsound_problem_;  // what the failed health check found (empty while the state is sound)
  bool snapshot_written_ = false;  // by the last step
  int signal_ = 0;
};

}  // namespace

RunOutcome run_simulation(const Case& c, const RunOptions& options) {
  write_file_atomically(options.out_dir / "case.toml", c.toml_text);
  write_geometry_json(options.out_dir / "geometry.json", c);
  return RunLoop(c, options).run();
}

}  // namespace lcmsph
