#include "output/sensor_recorder.hpp"

#include <cmath>
#include <limits>

namespace lcmsph {

namespace {

std::vector<std::string> sensor_columns(const std::vector<SensorSpec>& sensors) {
  std::vector<std::string> columns = {"time_s"};
  for (const SensorSpec& s : sensors) columns.push_back("p_" + s.name + "_Pa");
  for (const SensorSpec& s : sensors) columns.push_back("wet_" + s.name);
  return columns;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

SensorRecorder::SensorRecorder(const std::vector<SensorSpec>& sensors, const std::filesystem::path& dir, double spacing,
                               bool resuming)
    : sensors_(sensors), csv_path_(dir / "sensors.csv"), spacing_(spacing), first_wet_(sensors.size(), kNaN),
      last_pressure_(sensors.size(), kNaN) {
  if (sensors_.empty()) return;
  if (resuming) csv_.emplace(TimeseriesWriter::continued(csv_path_, sensor_columns(sensors_)));
  else csv_.emplace(csv_path_, sensor_columns(sensors_));
}

void SensorRecorder::track(const RunView& run) {
  const Particles& P = run.particles();
  const double reach2 = 0.5 * spacing_ * spacing_;  // (dx / sqrt 2)^2
  for (std::size_t s = 0; s < sensors_.size(); ++s) {
    if (!std::isnan(first_wet_[s])) continue;
    const Vec2 at = sensors_[s].at;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] != ParticleKind::resin) continue;
      const double dx = P.x[i] - at.x, dy = P.y[i] - at.y;
      if (dx * dx + dy * dy <= reach2) {
        first_wet_[s] = run.time();
        break;
      }
    }
  }
}

double SensorRecorder::pressure_at(const RunView& run, Vec2 at) const {
  const Particles& P = run.particles();
  const double reach = 1.5 * spacing_;
  double sum = 0.0, weight = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != ParticleKind::resin) continue;
    const double dx = P.x[i] - at.x, dy = P.y[i] - at.y;
    if (std::abs(dx) >= reach || std::abs(dy) >= reach) continue;
    const double r = std::sqrt(dx * dx + dy * dy);
    if (r >= reach) continue;
    const double w = (1.0 - r / reach) * (1.0 - r / reach);
    sum += w * P.p[i];
    weight += w;
  }
  return weight > 0.0 ? sum / weight + run.output_pressure_datum() : kNaN;
}

void SensorRecorder::sample(const RunView& run) {
  if (!csv_) return;
  std::vector<double> row = {run.time()};
  for (std::size_t s = 0; s < sensors_.size(); ++s) {
    last_pressure_[s] = std::isnan(first_wet_[s]) ? kNaN : pressure_at(run, sensors_[s].at);
    row.push_back(last_pressure_[s]);
  }
  for (std::size_t s = 0; s < sensors_.size(); ++s) row.push_back(std::isnan(first_wet_[s]) ? 0.0 : 1.0);
  csv_->append(row);
}

double SensorRecorder::first_wet(const std::string& name) const {
  for (std::size_t s = 0; s < sensors_.size(); ++s)
    if (sensors_[s].name == name) return first_wet_[s];
  return kNaN;
}

void SensorRecorder::finish() {
  if (csv_) csv_->finish();
}

nlohmann::json SensorRecorder::summary_json() const {
  nlohmann::json out = nlohmann::json::object();
  const auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  for (std::size_t s = 0; s < sensors_.size(); ++s)
    out[sensors_[s].name] = {{"x_m", sensors_[s].at.x},
                             {"y_m", sensors_[s].at.y},
                             {"first_wet_s", number(first_wet_[s])},
                             {"last_pressure_Pa", number(last_pressure_[s])}};
  return out;
}

void SensorRecorder::serialise(StateArchive& a) {
  if (!csv_) return;
  a.section("sensors");
  csv_->serialise(a);
  a.values(first_wet_, sensors_.size(), "another number of sensors than this case's");
  a.values(last_pressure_, sensors_.size(), "another number of sensors than this case's");
}

}  // namespace lcmsph
