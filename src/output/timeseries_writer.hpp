#pragma once
// Time series output (one CSV row per sample: time, filled fraction, gate pressures, ...).
// While the run goes on the rows go to `<csv>.partial`; finish() renames it to `<csv>` when the run
// has ended, so a `timeseries.csv` is always a whole run's and an interrupted or killed run shows
// as a `.partial` file (which a resume continues).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "common/state_stream.hpp"

namespace lcmsph {

class TimeseriesWriter {
 public:
  // Creates (truncates) `<csv>.partial` and writes the header row. Column names containing a comma,
  // quote or line break are quoted as in RFC 4180. Throws std::invalid_argument if `columns` is
  // empty, OutputError if the file cannot be written.
  TimeseriesWriter(std::filesystem::path csv, std::vector<std::string> columns);

  // Continues `<csv>.partial` of an interrupted run: keeps its first `bytes` bytes (the rows up to a
  // checkpoint; later ones are dropped) and appends after them. Throws OutputError if the file is
  // missing, shorter than `bytes` or has another header.
  static TimeseriesWriter resume(std::filesystem::path csv, std::vector<std::string> columns, std::uint64_t bytes);
  // A series that a checkpoint will continue: nothing is opened until serialise() reads its length.
  static TimeseriesWriter continued(std::filesystem::path csv, std::vector<std::string> columns);
  // Checkpoints: the length of the rows so far (flushed to the disk first); read back, the file is cut
  // to it and continued, as resume() does.
  void serialise(StateArchive& a);

  TimeseriesWriter(TimeseriesWriter&& other) noexcept;
  TimeseriesWriter& operator=(TimeseriesWriter&&) = delete;
  TimeseriesWriter(const TimeseriesWriter&) = delete;
  ~TimeseriesWriter();

  // Writes one row and flushes it to the file (so it can be plotted while the run goes on). Values
  // are printed as the shortest decimal that reads back as the same double; NaN as `nan`,
  // infinities as `inf` / `-inf`. Throws std::invalid_argument if row.size() != number of columns,
  // OutputError on I/O errors (a full disk).
  void append(const std::vector<double>& row);

  // Flushes the rows to the disk (fsync), for a checkpoint that records bytes_written().
  void sync();
  std::uint64_t bytes_written() const { return bytes_; }
  // Syncs, closes and renames `<csv>.partial` to `<csv>`.
  void finish();

  const std::vector<std::string>& columns() const { return columns_; }
  const std::filesystem::path& partial_path() const { return partial_; }

 private:
  TimeseriesWriter(std::filesystem::path csv, std::vector<std::string> columns, std::FILE* file, std::uint64_t bytes);
  void continue_at(std::uint64_t bytes);
  void write_line(const std::string& line);
  std::string header() const;

  std::filesystem::path path_, partial_;
  std::vector<std::string> columns_;
  std::FILE* file_ = nullptr;
  std::uint64_t bytes_ = 0;
};

}  // namespace lcmsph
