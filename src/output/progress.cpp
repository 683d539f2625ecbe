#include "output/progress.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lcmsph {

namespace {

constexpr double redraw_period_s = 0.2;  // ~5 redraws a second: smooth, yet cheap on slow terminals
constexpr int bar_width = 20;
// The rates are taken between the latest update and the one this many updates before it (about this
// many output intervals): recent enough to show the fill slowing or the vents draining near the end,
// and to follow a run whose pace changes (the whole-run average does neither), yet over more than
// one step's noise.
constexpr std::size_t kRateWindow = 10;

// "4.1 s", "30 s", "2m05s", "1h02m": short enough to keep the terminal line under 80 columns.
std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--";
  if (seconds < 10.0) return fmt::format("{:.1f} s", seconds);
  if (seconds < 60.0) return fmt::format("{:.0f} s", seconds);
  const auto whole = static_cast<long long>(std::llround(seconds));
  if (whole < 3600) return fmt::format("{}m{:02}s", whole / 60, whole % 60);
  return fmt::format("{}h{:02}m", whole / 3600, (whole % 3600) / 60);
}

// "+1.2%/s", "-0.4%/s", "+23%/s": the fill rate in per cent of the cavity per simulated second.
std::string fill_rate_text(double fill_per_sim_s) {
  const double percent = 100.0 * fill_per_sim_s;
  if (!std::isfinite(percent)) return "--%/s";
  if (std::abs(percent) < 10.0) return fmt::format("{:+.1f}%/s", percent);
  if (std::abs(percent) < 1e4) return fmt::format("{:+.0f}%/s", percent);
  return fmt::format("{:+.1e}%/s", percent);  // short runs of tiny molds
}

std::string bar_text(double fraction) {
  const double clamped = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
  const int full = static_cast<int>(clamped * bar_width);
  return std::string(full, '#') + std::string(bar_width - full, '-');
}

}  // namespace

bool stream_is_terminal(std::FILE* stream) {
  return stream != nullptr && ::isatty(::fileno(stream)) != 0;
}

ProgressReporter::ProgressReporter(std::FILE* stream, double end_time, double log_interval,
                                   bool is_terminal)
    : stream_(stream), end_time_(end_time), log_interval_(log_interval), is_terminal_(is_terminal) {
  if (stream_ == nullptr) throw std::invalid_argument("ProgressReporter: null stream");
  if (!(end_time_ > 0.0)) throw std::invalid_argument("ProgressReporter: end_time must be > 0");
  if (!(log_interval_ > 0.0)) {
    throw std::invalid_argument("ProgressReporter: log_interval must be > 0");
  }
}

void ProgressReporter::update(double sim_time, double filled_fraction, double wall_elapsed_s) {
  if (finished_) return;
  const Sample sample{sim_time, filled_fraction, wall_elapsed_s};
  const bool first = recent_.empty();
  const bool due = is_terminal_ ? first || due_for_redraw(sample) : crossed_log_mark(sample);
  recent_.push_back(sample);
  if (recent_.size() > kRateWindow + 1) recent_.pop_front();
  if (!due) return;
  if (is_terminal_) {
    draw_terminal_line(sample);
  } else {
    write_log_line(sample);
  }
}

void ProgressReporter::finish(const std::string& status_line) {
  if (finished_) return;
  finished_ = true;
  if (is_terminal_ && !recent_.empty()) {
    draw_terminal_line(recent_.back());  // the last throttled update may not be on screen
    std::fputc('\n', stream_);
  }
  fmt::print(stream_, "{}\n", status_line);
  std::fflush(stream_);
}

bool ProgressReporter::due_for_redraw(const Sample& sample) const {
  return sample.wall_elapsed_s - last_draw_wall_s_ >= redraw_period_s;
}

bool ProgressReporter::crossed_log_mark(const Sample& sample) {
  if (!std::isfinite(sample.sim_time)) return false;
  // The small tolerance makes t = 0.3 count as the third mark of 0.1 despite 0.3/0.1 < 3 in doubles.
  const auto marks = static_cast<long long>(std::floor(sample.sim_time / log_interval_ + 1e-9));
  if (marks <= log_marks_passed_) return false;
  log_marks_passed_ = marks;
  return true;
}

void ProgressReporter::draw_terminal_line(const Sample& sample) {
  const RecentRates rates = recent_rates();
  const std::string line = fmt::format(
      "[{}] {}/{} s {:5.1f}% filled {}  end_time in {}", bar_text(sample.sim_time / end_time_),
      time_text(sample.sim_time), time_text(end_time_), 100.0 * sample.filled_fraction,
      fill_rate_text(rates.fill_per_sim_s), end_time_eta_text(sample, rates));
  const std::size_t blank = drawn_width_ > line.size() ? drawn_width_ - line.size() : 0;
  fmt::print(stream_, "\r{}{}", line, std::string(blank, ' '));
  std::fflush(stream_);
  drawn_width_ = line.size();
  last_draw_wall_s_ = sample.wall_elapsed_s;
}

void ProgressReporter::write_log_line(const Sample& sample) {
  const RecentRates rates = recent_rates();
  fmt::print(stream_, "t={} s  filled={:.1f}%  {}  elapsed {}  end_time in {}\n",
             time_text(sample.sim_time), 100.0 * sample.filled_fraction,
             fill_rate_text(rates.fill_per_sim_s), duration_text(sample.wall_elapsed_s),
             end_time_eta_text(sample, rates));
  std::fflush(stream_);
}

// Between the oldest and the latest sample kept (kRateWindow updates apart once the run is that far).
ProgressReporter::RecentRates ProgressReporter::recent_rates() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (recent_.size() < 2) return {nan, nan};
  const Sample& from = recent_.front();
  const Sample& to = recent_.back();
  const double sim_span = to.sim_time - from.sim_time;
  if (!(sim_span > 0.0)) return {nan, nan};
  return {(to.filled_fraction - from.filled_fraction) / sim_span,
          (to.wall_elapsed_s - from.wall_elapsed_s) / sim_span};
}

// Wall time until sim_time reaches end_time at the recent pace.
std::string ProgressReporter::end_time_eta_text(const Sample& sample, const RecentRates& rates) const {
  const double remaining_sim = std::max(0.0, end_time_ - sample.sim_time);
  return duration_text(rates.wall_per_sim_s * remaining_sim);
}

// Four decimals for runs of a second or so; more for short runs, so the time still moves visibly.
std::string ProgressReporter::time_text(double t) const {
  const int decimals = std::clamp(3 - static_cast<int>(std::floor(std::log10(end_time_))), 4, 9);
  return fmt::format("{:.{}f}", t, decimals);
}

}  // namespace lcmsph
