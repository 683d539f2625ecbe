#include "solvers/run_simulation.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "output/atomic_file.hpp"
#include "output/fill_time_map.hpp"
#include "output/progress.hpp"
#include "output/timeseries_writer.hpp"
#include "output/vtp_writer.hpp"
#include "solvers/fill_solver.hpp"

namespace lcmsph {

namespace {

constexpr double kMilestones[] = {0.5, 0.9, 0.95, 0.99};
constexpr int kHealthCheckEvery = 20;  // steps between NaN / density checks (and good-state backups)

std::vector<std::string> timeseries_columns(const Case& c) {
  // filled_fraction_mean: the time average of the filled fraction since the previous row. The gate turns
  // a whole row of buffer particles into resin at once, every dx / U, so the filled fraction itself is a
  // staircase about U w t / A; its mean over an output interval of a row period or more is not.
  std::vector<std::string> columns = {"time_s",        "filled_fraction", "filled_fraction_mean", "front_xmin_m",
                                      "front_xmax_m",  "front_ymin_m",    "front_ymax_m",
                                      "max_density_variation"};
  // Each gate's pressure and, beside it, its resin flow rate (volume per unit depth and time).
  for (const GateSpec& g : c.gates) {
    columns.push_back("p_" + g.name + "_Pa");
    columns.push_back("q_" + g.name + "_m2_s");
  }
  for (const char* extra : {"injected_volume_m2", "vented_volume_m2", "resin_particles", "total_particles",
                            "leaked_particles", "max_speed_m_s", "steps", "injected_mass_kg_m", "resin_mass_kg_m",
                            "vented_mass_kg_m", "leaked_mass_kg_m", "mass_balance_error"})
    columns.emplace_back(extra);
  return columns;
}

std::vector<double> timeseries_row(const FlowDiagnostics& d, double mean_fraction, long long steps) {
  std::vector<double> row = {d.time, d.filled_fraction, mean_fraction, d.front_xmin, d.front_xmax,
                             d.front_ymin, d.front_ymax, d.max_density_variation};
  for (std::size_t g = 0; g < d.gate_pressures.size(); ++g) {
    row.push_back(d.gate_pressures[g]);
    row.push_back(g < d.gate_flow_rates.size() ? d.gate_flow_rates[g] : std::nan(""));
  }
  for (double v : {d.injected_volume, d.vented_volume, static_cast<double>(d.resin_particles),
                   static_cast<double>(d.total_particles), static_cast<double>(d.leaked_particles), d.max_speed,
                   static_cast<double>(steps), d.initial_resin_mass + d.injected_mass, d.resin_mass, d.vented_mass,
                   d.leaked_mass, d.mass_balance_error()})
    row.push_back(v);
  return row;
}

// Observers of one run: everything written to the output directory.
class RunRecorder {
 public:
  RunRecorder(const Case& c, const std::filesystem::path& dir, const FillSolver& solver)
      : case_(c), dir_(dir), series_(dir / "timeseries.csv", timeseries_columns(c)),
        fill_map_(solver.mold(), make_lattice(solver.mold(), solver.derived().model.spacing)) {
    if (c.output.snapshots) {
      std::filesystem::create_directories(dir / "particles");
      pvd_.emplace(dir / "particles.pvd");
    }
    max_gate_pressure_.assign(c.gates.size(), -1e300);
  }

  // Called after every step: accumulates the time integral of the filled fraction for the next row.
  void integrate(double fraction, double dt) {
    fraction_integral_ += fraction * dt;
    integrated_time_ += dt;
  }

  void sample(const FillSolver& solver) {
    const FlowDiagnostics d = solver.diagnostics();
    const double mean = integrated_time_ > 0.0 ? fraction_integral_ / integrated_time_ : d.filled_fraction;
    fraction_integral_ = integrated_time_ = 0.0;
    series_.append(timeseries_row(d, mean, solver.steps()));
    if (d.leaked_particles > leaked_reported_) {
      fmt::print(stderr, "warning: t = {:.4g} s: {} resin particle(s) found outside the cavity away from any "
                 "opening and removed (the last at x = {:.5g} m, y = {:.5g} m); the walls did not hold there\n",
                 d.time, d.leaked_particles - leaked_reported_, d.last_leak.x, d.last_leak.y);
      leaked_reported_ = d.leaked_particles;
    }
    max_density_variation_ = std::max(max_density_variation_, d.max_density_variation);
    for (std::size_t g = 0; g < d.gate_pressures.size(); ++g)
      max_gate_pressure_[g] = std::max(max_gate_pressure_[g], d.gate_pressures[g]);
    particles_max_ = std::max(particles_max_, d.total_particles);
  }

  void track_fill(const FillSolver& solver) { fill_map_.update(solver.particles(), solver.time()); }
  void write_fill_map() const { fill_map_.write_csv(dir_ / "fill_time.csv"); }

  void snapshot(const Particles& particles, double time, double pressure_datum, const std::string& name) {
    if (!pvd_) return;
    const std::string relative = "particles/" + name + ".vtp";
    write_vtp(dir_ / relative, particles, time, pressure_datum);
    pvd_->add(time, relative);
  }

  void snapshot(const FillSolver& solver) {
    snapshot(solver.particles(), solver.time(), solver.output_pressure_datum(),
             fmt::format("snapshot_{:05d}", snapshots_++));
  }

  RunSummary summary(const FillSolver& solver) const {
    RunSummary s;
    s.steps = solver.steps();
    s.particles_max = particles_max_;
    s.dt_s = solver.time_step();
    s.sound_speed_m_s = solver.derived().model.sound_speed;
    s.max_density_variation = max_density_variation_;
    for (std::size_t g = 0; g < case_.gates.size(); ++g) s.gates.push_back({case_.gates[g].name, max_gate_pressure_[g]});
    return s;
  }

 private:
  const Case& case_;
  std::filesystem::path dir_;
  TimeseriesWriter series_;
  FillTimeMap fill_map_;
  std::optional<PvdCollection> pvd_;
  int snapshots_ = 0;
  double max_density_variation_ = 0.0;
  std::vector<double> max_gate_pressure_;
  std::size_t particles_max_ = 0;
  double fraction_integral_ = 0.0, integrated_time_ = 0.0;
  std::size_t leaked_reported_ = 0;
};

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

}  // namespace

RunOutcome run_simulation(const Case& c, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto wall_elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  std::filesystem::create_directories(options.out_dir);
  write_file_atomically(options.out_dir / "case.toml", c.toml_text);

  const std::unique_ptr<FillSolver> solver_owner = make_fill_solver(c);
  FillSolver& solver = *solver_owner;
  RunRecorder recorder(c, options.out_dir, solver);
  ProgressReporter progress(stderr, c.simulation.end_time, c.simulation.output_interval,
                            options.show_progress && stream_is_terminal(stderr));
  const double output_interval = c.simulation.output_interval;
  const double snapshot_interval = c.output.snapshot_interval > 0 ? c.output.snapshot_interval : output_interval;
  const double density_limit = 5.0 * c.sph.max_density_variation;

  RunOutcome outcome;
  RunSummary& s = outcome.summary;
  std::vector<std::pair<double, double>> milestones;
  std::size_t next_milestone = 0;
  long long next_output = 1, next_snapshot = 1;
  double previous_fraction = solver.filled_fraction();
  Particles last_good = solver.particles();
  double last_good_time = 0.0;
  long long last_good_steps = 0;
  std::string status, message;

  recorder.sample(solver);
  recorder.snapshot(solver);
  recorder.track_fill(solver);
  double particle_steps = 0.0;
  while (status.empty()) {
    particle_steps += static_cast<double>(solver.particles().size());
    solver.step();
    const double t = solver.time();
    const double fraction = solver.filled_fraction();
    recorder.integrate(0.5 * (fraction + previous_fraction), solver.time_step());
    // Times of crossing by linear interpolation within the step.
    auto crossing_time = [&](double target) {
      const double tau = (target - previous_fraction) / std::max(fraction - previous_fraction, 1e-300);
      return t - solver.time_step() * (1.0 - std::clamp(tau, 0.0, 1.0));
    };
    while (next_milestone < std::size(kMilestones) && fraction >= kMilestones[next_milestone]) {
      milestones.emplace_back(kMilestones[next_milestone], crossing_time(kMilestones[next_milestone]));
      ++next_milestone;
    }
    const bool filled = fraction >= c.simulation.fill_threshold;
    if (filled) s.fill_time_s = crossing_time(c.simulation.fill_threshold);
    previous_fraction = fraction;

    if (solver.steps() % kHealthCheckEvery == 0) {
      const std::string problem = solver.check_health(density_limit);
      if (!problem.empty()) {
        status = "diverged";
        message = c.simulation.solver == "darcy"
                      ? fmt::format("{}: the run went unstable; lower darcy.courant (now {:.3g}) or darcy.tolerance, "
                                    "or refine sph.spacing", problem, c.darcy.courant)
                      : fmt::format("{}: the run went unstable; raise sph.sound_speed (now {:.4g} m/s), lower "
                                    "sph.time_step (now {:.4g} s) or sph.cfl, or refine sph.spacing",
                                    problem, solver.derived().model.sound_speed, solver.time_step());
        recorder.sample(solver);  // the state that failed, so the series and maxima show it
        break;
      }
      recorder.track_fill(solver);
      last_good = solver.particles();
      last_good_time = t;
      last_good_steps = solver.steps();
    }
    const bool at_end = t >= c.simulation.end_time - 1e-12 * c.simulation.end_time;
    if (filled) status = "filled";
    else if (at_end) status = "end_time";
    else if (options.interrupt && options.interrupt->load()) status = "interrupted";

    if (t >= next_output * output_interval - 1e-9 * output_interval || !status.empty()) {
      recorder.sample(solver);
      while (next_output * output_interval <= t + 1e-9 * output_interval) ++next_output;
      progress.update(t, fraction, wall_elapsed());
    }
    if (t >= next_snapshot * snapshot_interval - 1e-9 * snapshot_interval || !status.empty()) {
      recorder.snapshot(solver);
      while (next_snapshot * snapshot_interval <= t + 1e-9 * snapshot_interval) ++next_snapshot;
    }
  }

  if (status == "diverged") {
    solver.restore(last_good, last_good_time, last_good_steps);
    recorder.snapshot(last_good, last_good_time, solver.output_pressure_datum(), "last_good");
  }
  if (status != "diverged") recorder.track_fill(solver);
  recorder.write_fill_map();
  const double wall_s = wall_elapsed();
  const std::optional<double> fill_time = s.fill_time_s;
  s = recorder.summary(solver);
  s.fill_time_s = fill_time;
  s.status = status;
  s.message = message;
  s.wall_s = wall_s;
  s.fill_milestones = milestones;
  s.extra = derived_json(solver, wall_s, particle_steps);
  s.extra.update(solver.summary_json());
  write_summary_json(options.out_dir / "summary.json", s);
  progress.finish(fmt::format("{}: t = {:.4g} s, filled {:.2f} %, {} steps, {:.1f} s wall{}", status,
                              solver.time(), 100.0 * solver.filled_fraction(), solver.steps(), wall_s,
                              message.empty() ? "" : " - " + message));
  outcome.exit_code = status == "diverged" ? 3 : status == "interrupted" ? 130 : 0;
  return outcome;
}

}  // namespace lcmsph
