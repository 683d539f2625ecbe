#pragma once
// The case's sensors ([[sensor]]: named points of the cavity, the pressure transducers and flow
// sensors of an instrumented mold). Each step it notes when resin first reaches each sensor; at each
// output row it writes their pressures to sensors.csv. A sensor is wet once a resin particle is
// within dx / sqrt 2 of it (its cell's half-diagonal: a point on the line between two lattice rows is
// not missed when the rows are offset sideways, as the gates' jitter does). Its pressure is that of the resin
// within 1.5 dx, weighted by (1 - r / 1.5 dx)^2, relative to ambient; NaN while it is dry.
#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "case/case.hpp"
#include "common/state_stream.hpp"
#include "output/timeseries_writer.hpp"
#include "output/run_view.hpp"

namespace lcmsph {

class SensorRecorder {
 public:
  // Nothing is written for a case without sensors. `resuming`: sensors.csv is continued by serialise
  // from a checkpoint instead of created.
  SensorRecorder(const std::vector<SensorSpec>& sensors, const std::filesystem::path& dir, double spacing, bool resuming);

  bool empty() const { return sensors_.empty(); }
  void track(const RunView& run);   // after every step
  void sample(const RunView& run);  // with every row of timeseries.csv
  void finish();
  // {"NAME": {"x_m", "y_m", "first_wet_s" (null if never), "last_pressure_Pa" (null if dry)}, ...}
  nlohmann::json summary_json() const;
  double first_wet(const std::string& name) const;  // NaN while dry or for an unknown name

  void serialise(StateArchive& a);  // nothing for a case without sensors

 private:
  double pressure_at(const RunView& run, Vec2 p) const;

  std::vector<SensorSpec> sensors_;
  std::filesystem::path csv_path_;
  std::optional<TimeseriesWriter> csv_;
  double spacing_ = 0.0;
  std::vector<double> first_wet_;      // s, NaN while dry
  std::vector<double> last_pressure_;  // Pa, of the last row
};

}  // namespace lcmsph
