#pragma once
// Console progress for long runs: a live status line on a terminal, sparse log lines otherwise (so
// redirected output and batch logs stay readable).
#include <cstddef>
#include <cstdio>
#include <deque>
#include <string>

namespace lcmsph {

// True if `stream` is attached to a terminal (isatty on its file descriptor).
bool stream_is_terminal(std::FILE* stream);

class ProgressReporter {
 public:
  // `stream` is not owned. Throws std::invalid_argument unless end_time > 0 and log_interval > 0.
  ProgressReporter(std::FILE* stream, double end_time, double log_interval, bool is_terminal);

  // Terminal: redraws one line in place ("\r") with a bar, simulated / end time, filled percentage,
  // fill rate and the wall time to end_time, at most every 0.2 s of wall time.
  // Otherwise: writes one line, e.g.
  //   "t=0.1200 s  filled=12.3%  +1.2%/s  elapsed 4.1 s  end_time in 30 s",
  // whenever sim_time passes a new multiple of log_interval (one line even if several are passed at
  // once). Both rates are over the last few updates (kRateWindow in progress.cpp), not the whole run:
  // the fill rate is the change of the filled fraction per simulated second (negative while the vents
  // drain faster than the gates feed); "end_time in" is the simulated time left to end_time at the
  // recent wall time per simulated second. The run stops sooner if the mold fills, so that is an
  // upper bound, not a prediction of the fill. `wall_elapsed_s` is wall-clock time since the run
  // (this process's part of it) started. Does nothing after finish().
  void update(double sim_time, double filled_fraction, double wall_elapsed_s);

  // Terminal: redraws the line with the latest values and ends it; then, in both modes, writes
  // `status_line` on a line of its own.
  void finish(const std::string& status_line);

 private:
  struct Sample {
    double sim_time = 0.0;
    double filled_fraction = 0.0;
    double wall_elapsed_s = 0.0;
  };

  // Over the recent window; NaN until there are two samples a positive simulated time apart.
  struct RecentRates {
    double fill_per_sim_s;  // filled fraction per simulated second
    double wall_per_sim_s;  // wall seconds per simulated second
  };

  bool due_for_redraw(const Sample& sample) const;
  bool crossed_log_mark(const Sample& sample);
  void draw_terminal_line(const Sample& sample);
  void write_log_line(const Sample& sample);
  RecentRates recent_rates() const;
  std::string end_time_eta_text(const Sample& sample, const RecentRates& rates) const;
  std::string time_text(double t) const;

  std::FILE* stream_;
  double end_time_;
  double log_interval_;
  bool is_terminal_;
  std::deque<Sample> recent_;  // the latest sample last, with up to kRateWindow before it
  double last_draw_wall_s_ = 0.0;
  long long log_marks_passed_ = 0;  // multiples of log_interval already logged
  std::size_t drawn_width_ = 0;     // length of the line on screen, to blank out a longer old one
  bool finished_ = false;
};

}  // namespace lcmsph
