#include "output/run_recorder.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/atomic_file.hpp"

namespace lcmsph {

namespace {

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
  // A vent that can close: 1 while it is open, 0 from its closing on.
  for (const VentSpec& v : c.vents)
    if (v.closes()) columns.push_back("vent_" + v.name + "_open");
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

TimeseriesWriter open_series(const Case& c, const std::filesystem::path& dir, bool resuming) {
  const std::filesystem::path csv = dir / "timeseries.csv";
  return resuming ? TimeseriesWriter::continued(csv, timeseries_columns(c)) : TimeseriesWriter(csv, timeseries_columns(c));
}

}  // namespace

RunRecorder::RunRecorder(const Case& c, const std::filesystem::path& dir, const RunView& run, bool resuming)
    : case_(c), dir_(dir), series_(open_series(c, dir, resuming)),
      fill_map_(run.mold(), make_lattice(run.mold(), run.model().spacing)),
      sensors_(c.sensors, dir, run.model().spacing, resuming),
      dry_spots_(run.mold(), fill_map_, run.model().spacing,
                 3.14159265358979323846 * run.kernel_support() * run.kernel_support()) {
  if (c.output.snapshots) {
    create_output_directory(dir / "particles");
    pvd_.emplace(dir / "particles.pvd");
  }
  max_gate_pressure_.assign(c.gates.size(), -1e300);
}

void RunRecorder::sample(const RunView& run) {
  const FlowDiagnostics d = run.diagnostics();
  const double mean = integrated_time_ > 0.0 ? fraction_integral_ / integrated_time_ : d.filled_fraction;
  fraction_integral_ = integrated_time_ = 0.0;
  std::vector<double> row = timeseries_row(d, mean, run.steps());
  for (std::size_t v = 0; v < case_.vents.size(); ++v)
    if (case_.vents[v].closes()) row.push_back(run.vent_records()[v].open() ? 1.0 : 0.0);
  series_.append(row);
  sensors_.sample(run);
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

void RunRecorder::snapshot(const Particles& particles, double time, double pressure_datum, const std::string& name) {
  if (!pvd_) return;
  const std::string relative = "particles/" + name + ".vtp";
  write_vtp(dir_ / relative, particles, time, pressure_datum);
  pvd_->add(time, relative);
}

void RunRecorder::snapshot(const RunView& run) {
  snapshot(run.particles(), run.time(), run.output_pressure_datum(), fmt::format("snapshot_{:05d}", snapshots_++));
}

void RunRecorder::finish() {
  fill_map_.write_csv(dir_ / "fill_time.csv");
  if (dry_spots_.count() > 0) dry_spots_.write_csv(dir_ / "dry_spots.csv", fill_map_);
  series_.finish();
  sensors_.finish();
}

RunSummary RunRecorder::summary(const RunView& run) const {
  RunSummary s;
  s.steps = run.steps();
  s.particles_max = particles_max_;
  s.dt_s = run.time_step();
  s.sound_speed_m_s = run.model().sound_speed;
  s.max_density_variation = max_density_variation_;
  for (std::size_t g = 0; g < case_.gates.size(); ++g) s.gates.push_back({case_.gates[g].name, max_gate_pressure_[g]});
  return s;
}

nlohmann::json vents_summary_json(const Case& c, const std::vector<VentRecord>& records) {
  auto time_or_null = [](double t) { return std::isnan(t) ? nlohmann::json(nullptr) : nlohmann::json(t); };
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t v = 0; v < c.vents.size() && v < records.size(); ++v)
    out[c.vents[v].name] = {{"vented_volume_m2", records[v].vented_volume},
                            {"arrival_s", time_or_null(records[v].arrival)},
                            {"closed_at_s", time_or_null(records[v].closed_at)}};
  return out;
}

void RunRecorder::serialise(StateArchive& a) {
  a.section("recorder");
  series_.serialise(a);
  a.value(snapshots_);
  a.value(max_density_variation_);
  a.values(max_gate_pressure_, case_.gates.size(), "another number of gates than this case's");
  a.value(particles_max_);
  a.value(fraction_integral_);
  a.value(integrated_time_);
  a.value(leaked_reported_);
  fill_map_.serialise(a);
  std::vector<std::pair<double, std::string>> frames = pvd_ ? pvd_->frames() : decltype(frames){};
  a.each(frames, [](StateArchive& archive, std::pair<double, std::string>& frame) {
    archive.value(frame.first);
    archive.text(frame.second);
  });
  if (a.loading() && pvd_) pvd_->restore_frames(std::move(frames));
  sensors_.serialise(a);
  dry_spots_.serialise(a);
}

}  // namespace lcmsph
