#include "solvers/run_part.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "common/atomic_file.hpp"
#include "common/output_error.hpp"
#include "output/progress.hpp"
#include "output/summary_writer.hpp"
#include "output/timeseries_writer.hpp"
#include "output/vtp_writer.hpp"

namespace lcmsph {

namespace {

constexpr double kMilestones[] = {0.5, 0.9, 0.95, 0.99};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class PartRun {
 public:
  PartRun(const Case& c, DarcyPartSolver& solver, const RunOptions& options)
      : case_(c), solver_(solver), options_(options), series_(options.out_dir / "timeseries.csv", part_timeseries_columns(c)),
        fill_times_(solver.particles(), DarcyPartSolver::kCavityTag, solver.spacing()),
        progress_(stderr, c.simulation.end_time, c.simulation.output_interval,
                  options.show_progress && stream_is_terminal(stderr)) {
    if (!c.sensors.empty()) {
      std::vector<std::string> columns = {"time_s"};  // as 2D's sensors.csv
      for (const SensorSpec& s : c.sensors) columns.push_back("p_" + s.name + "_Pa");
      for (const SensorSpec& s : c.sensors) columns.push_back("wet_" + s.name);
      sensors_.emplace(options.out_dir / "sensors.csv", columns);
    }
    if (c.output.snapshots) {
      std::filesystem::create_directories(options.out_dir / "particles");
      pvd_.emplace(options.out_dir / "particles.pvd");
    }
    snapshot_interval_ = c.output.snapshot_interval > 0.0 ? c.output.snapshot_interval : c.simulation.output_interval;
    max_gate_pressure_.assign(c.gates.size(), -1e300);
  }

  RunOutcome run() {
    sample();
    snapshot();
    std::optional<RunStatus> status;
    while (!status) status = advance();
    return finish(*status);
  }

 private:
  std::optional<RunStatus> advance() {
    const double before = solver_.filled_fraction();
    // The gates' ramps, times and sensors.
    std::vector<GateState> states;
    const auto first_wet = [this](const std::string& name) { return sensor_first_wet(name); };
    for (const GateSpec& g : case_.gates) states.push_back(gate_state(g, solver_.time(), first_wet));
    solver_.set_gates(states);
    close_vents_due();
    solver_.step();
    const std::string problem = solver_.check_health();
    if (!problem.empty()) {
      message_ = problem;
      return RunStatus::diverged;
    }
    const double t = solver_.time(), dt = solver_.time_step(), fraction = solver_.filled_fraction();
    fill_times_.update(solver_.particles(), t);
    auto crossing_time = [&](double target) {
      const double tau = (target - before) / std::max(fraction - before, 1e-300);
      return t - dt * (1.0 - std::clamp(tau, 0.0, 1.0));
    };
    while (milestones_.size() < std::size(kMilestones) && fraction >= kMilestones[milestones_.size()])
      milestones_.emplace_back(kMilestones[milestones_.size()], crossing_time(kMilestones[milestones_.size()]));
    std::optional<RunStatus> status;
    if (fraction >= case_.simulation.fill_threshold) {
      fill_time_ = crossing_time(case_.simulation.fill_threshold);
      status = RunStatus::filled;
    } else if (t >= case_.simulation.end_time * (1.0 - 1e-12)) {
      status = RunStatus::end_time;
    }
    if (status || t >= next_output_ * (1.0 - 1e-12)) sample();
    if (status || t >= next_snapshot_ * (1.0 - 1e-12)) snapshot();
    progress_.update(t, fraction, seconds_since(start_));
    if (!status && options_.interrupt && options_.interrupt->load() != 0) {
      signal_ = options_.interrupt->load();
      sample();
      return RunStatus::interrupted;
    }
    return status;
  }

  // A vent closes at its time, or after the step in which resin first left through it.
  void close_vents_due() {
    for (std::size_t v = 0; v < case_.vents.size(); ++v) {
      const VentSpec& spec = case_.vents[v];
      const VentRecord& record = solver_.vent_records()[v];
      if (!record.open()) continue;
      const bool at_time = spec.close_at && solver_.time() >= *spec.close_at * (1.0 - 1e-12);
      const bool on_arrival = spec.close_when == kVentArrival && !std::isnan(record.arrival);
      const bool on_sensor = !spec.close_when.empty() && spec.close_when != kVentArrival &&
                             !std::isnan(sensor_first_wet(spec.close_when));
      if (at_time || on_arrival || on_sensor) solver_.close_vent(v);
    }
  }

  // A sensor is wet once its node's fill passes 1/2 (the fill-time map's time); NaN before.
  double sensor_first_wet(const std::string& name) const {
    for (std::size_t s = 0; s < case_.sensors.size(); ++s)
      if (case_.sensors[s].name == name) return fill_times_.fill_time_of(solver_.sensor_nodes()[s]);
    return std::nan("");
  }
  double sensor_pressure(std::size_t s) const {
    const std::uint32_t node = solver_.sensor_nodes()[s];
    return std::isnan(fill_times_.fill_time_of(node)) ? std::nan("") : solver_.particles().p[node];
  }

  void sample() {
    if (sensors_) {
      std::vector<double> row = {solver_.time()};
      for (std::size_t s = 0; s < case_.sensors.size(); ++s) row.push_back(sensor_pressure(s));
      for (std::size_t s = 0; s < case_.sensors.size(); ++s)
        row.push_back(std::isnan(sensor_first_wet(case_.sensors[s].name)) ? 0.0 : 1.0);
      sensors_->append(row);
    }
    const PartDiagnostics d = solver_.diagnostics();
    std::vector<double> row = part_timeseries_row(d);
    for (std::size_t v = 0; v < case_.vents.size(); ++v)
      if (case_.vents[v].closes()) row.push_back(solver_.vent_records()[v].open() ? 1.0 : 0.0);
    series_.append(row);
    for (std::size_t g = 0; g < d.gate_pressures.size(); ++g)
      max_gate_pressure_[g] = std::max(max_gate_pressure_[g], d.gate_pressures[g]);
    while (next_output_ <= solver_.time() * (1.0 + 1e-12)) next_output_ += case_.simulation.output_interval;
  }

  void snapshot() {
    if (pvd_) {
      const std::string relative = fmt::format("particles/snapshot_{:05d}.vtp", snapshots_++);
      write_vtp(options_.out_dir / relative, solver_.particles(), solver_.time());
      pvd_->add(solver_.time(), relative);
    }
    while (next_snapshot_ <= solver_.time() * (1.0 + 1e-12)) next_snapshot_ += snapshot_interval_;
  }

  RunOutcome finish(RunStatus status) {
    series_.finish();
    if (sensors_) sensors_->finish();
    fill_times_.write(options_.out_dir);
    fill_times_.write_surface(options_.out_dir / "surface_fill_time.json", solver_.part().surface, solver_.part().lattice);
    RunOutcome outcome;
    RunSummary& s = outcome.summary;
    s.status = status;
    s.fill_time_s = fill_time_;
    s.fill_milestones = milestones_;
    s.steps = solver_.steps();
    s.particles_max = solver_.particles().size();
    s.wall_s = seconds_since(start_);
    s.dt_s = solver_.time_step();
    for (std::size_t g = 0; g < case_.gates.size(); ++g) s.gates.push_back({case_.gates[g].name, max_gate_pressure_[g]});
    s.message = message_;
    s.extra = extra_summary();
    write_summary_json(options_.out_dir / "summary.json", s);
    progress_.finish(fmt::format("{}: t = {:.4g} s, filled {:.2f} %, {} steps, {:.1f} s wall", status_name(status),
                                 solver_.time(), 100.0 * solver_.filled_fraction(), solver_.steps(), s.wall_s));
    outcome.exit_code = status == RunStatus::diverged ? 3 : status == RunStatus::interrupted ? 128 + signal_ : 0;
    return outcome;
  }

  nlohmann::json extra_summary() const {
    const PartDiagnostics d = solver_.diagnostics();
    nlohmann::json vents = nlohmann::json::object();
    auto number = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
    for (std::size_t v = 0; v < case_.vents.size(); ++v) {
      const VentRecord& r = solver_.vent_records()[v];
      vents[case_.vents[v].name] = {{"vented_volume_m3", r.vented_volume}, {"arrival_s", number(r.arrival)},
                                    {"closed_at_s", number(r.closed_at)}};
    }
    nlohmann::json sensors = nlohmann::json::object();
    for (std::size_t s = 0; s < case_.sensors.size(); ++s)
      sensors[case_.sensors[s].name] = {{"first_wet_s", number(sensor_first_wet(case_.sensors[s].name))},
                                        {"last_pressure_Pa", number(sensor_pressure(s))}};
    std::size_t cavity = 0;
    for (std::int32_t tag : solver_.particles().tag) cavity += tag == DarcyPartSolver::kCavityTag;
    const long long solves = solver_.pressure_solves();
    return {{"dimension", 3},
            {"solver", "darcy_cv"},
            {"linear_solver", solver_.linear_solver_name()},
            {"pressure_solves", solves},
            {"mean_linear_iterations", solves > 0 ? static_cast<double>(solver_.linear_iterations()) / solves : 0.0},
            {"phase_wall_s", solver_.phase_times().to_json()},
            {"cavity_volume_m3", solver_.cavity_volume()},
            {"cavity_particles", cavity},
            {"injected_volume_m3", d.injected_volume},
            {"vented_volume_m3", d.vented_volume},
            {"resin_volume_m3", d.resin_volume},
            {"filled_fraction", d.filled_fraction},
            {"vents", vents},
            {"sensors", sensors},
            {"dry_nodes", static_cast<std::size_t>(std::count_if(fill_times_.fill_times().begin(),
                                                                 fill_times_.fill_times().end(),
                                                                 [](double t) { return std::isnan(t); }))}};
  }

  const Case& case_;
  DarcyPartSolver& solver_;
  const RunOptions& options_;
  TimeseriesWriter series_;
  PartFillTimes fill_times_;
  ProgressReporter progress_;
  std::optional<PvdCollection> pvd_;
  std::optional<TimeseriesWriter> sensors_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double next_output_ = 0.0, next_snapshot_ = 0.0, snapshot_interval_ = 0.0;
  int snapshots_ = 0, signal_ = 0;
  std::vector<std::pair<double, double>> milestones_;
  std::optional<double> fill_time_;
  std::vector<double> max_gate_pressure_;
  std::string message_;
};

}  // namespace

RunOutcome run_part_simulation(const Case& c, DarcyPartSolver& solver, const RunOptions& options) {
  write_file_atomically(options.out_dir / "case.toml", c.toml_text);
  return PartRun(c, solver, options).run();
}

}  // namespace lcmsph
