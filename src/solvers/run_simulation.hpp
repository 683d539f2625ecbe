#pragma once
// The simulation loop around a solver: steps until the mold is filled, the end time is reached, the
// state goes bad or the user interrupts, feeds the observers (time series, snapshots, summary) and
// writes checkpoints (OUT_DIR/checkpoints) from which an interrupted run continues bit for bit.
#include <atomic>
#include <filesystem>
#include <optional>
#include <string>

#include "case/case.hpp"
#include "output/summary_writer.hpp"

namespace lcmsph {

struct RunOptions {
  std::filesystem::path out_dir;                // must exist (app/output_directory prepares it)
  bool show_progress = true;                    // progress on stderr
  const std::atomic<int>* interrupt = nullptr;  // the signal received (SIGINT, SIGTERM), 0 while none
  std::optional<std::string> resume_payload;    // continue from this checkpoint's payload
  std::string resumed_from;                     // that checkpoint's file, for the summary and messages
};

struct RunOutcome {
  RunSummary summary;
  int exit_code = 0;  // 0 filled or end_time, 3 diverged, 128 + signal when interrupted (130, 143)
};

// Throws OutputError when a result cannot be written, CheckpointError when the resume payload is
// not a checkpoint of this case.
RunOutcome run_simulation(const Case& c, const RunOptions& options);

}  // namespace lcmsph
