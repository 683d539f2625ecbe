#pragma once
// The observers of one run: everything written to the output directory while it goes on (the time
// series, the fill-time map, snapshots) and the running maxima that go into summary.json. Its state
// is part of a checkpoint, so that a resumed run writes the same files as an uninterrupted one.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "common/state_stream.hpp"
#include "output/dry_spots.hpp"
#include "output/fill_time_map.hpp"
#include "output/sensor_recorder.hpp"
#include "output/summary_writer.hpp"
#include "output/timeseries_writer.hpp"
#include "output/vtp_writer.hpp"
#include "output/run_view.hpp"

namespace lcmsph {

class RunRecorder {
 public:
  // A new run (creates the files), or, `resuming`, one that a checkpoint continues: serialise() then
  // reads the recorder's state and cuts the time series back to the checkpoint's rows.
  RunRecorder(const Case& c, const std::filesystem::path& dir, const RunView& run, bool resuming = false);

  // Called after every step: accumulates the time integral of the filled fraction for the next row.
  void integrate(double fraction, double dt) {
    fraction_integral_ += fraction * dt;
    integrated_time_ += dt;
  }
  void sample(const RunView& run);
  void track_fill(const RunView& run) {
    fill_map_.update(run.particles(), run.time());
    dry_spots_.update(fill_map_, run.time(), run.trapped_air(), run.vent_records());
  }
  void track_sensors(const RunView& run) { sensors_.track(run); }  // every step
  void snapshot(const RunView& run);
  void snapshot(const Particles& particles, double time, double pressure_datum, const std::string& name);

  // When the run has ended: fill_time.csv, and timeseries.csv under its final name.
  void finish();
  RunSummary summary(const RunView& run) const;
  const SensorRecorder& sensors() const { return sensors_; }
  const DrySpotTracker& dry_spots() const { return dry_spots_; }
  const FillTimeMap& fill_map() const { return fill_map_; }

  // The observers' state for a checkpoint (the time series synced first: the checkpoint records its
  // length).
  void serialise(StateArchive& a);

 private:

  const Case& case_;
  std::filesystem::path dir_;
  TimeseriesWriter series_;
  FillTimeMap fill_map_;
  SensorRecorder sensors_;
  DrySpotTracker dry_spots_;
  std::optional<PvdCollection> pvd_;
  int snapshots_ = 0;
  double max_density_variation_ = 0.0;
  std::vector<double> max_gate_pressure_;
  std::size_t particles_max_ = 0;
  double fraction_integral_ = 0.0, integrated_time_ = 0.0;
  std::size_t leaked_reported_ = 0;
};

// summary.json's "vents": per vent {"vented_volume_m2", "arrival_s", "closed_at_s"} (null: not yet).
nlohmann::json vents_summary_json(const Case& c, const std::vector<VentRecord>& records);

}  // namespace lcmsph
