#include "output/timeseries_writer.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "common/atomic_file.hpp"
#include "common/output_error.hpp"

namespace lcmsph {

namespace {

std::string csv_field(std::string_view name) {
  if (name.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(name);
  std::string quoted = "\"";
  for (char c : name) {
    if (c == '"') quoted += '"';  // RFC 4180: a quote inside a quoted field is doubled
    quoted += c;
  }
  quoted += '"';
  return quoted;
}

// Spelled out for NaN because fmt would print a NaN with its sign bit set as "-nan".
std::string csv_number(double value) {
  if (std::isnan(value)) return "nan";
  return fmt::format("{}", value);
}

std::filesystem::path partial_path_of(const std::filesystem::path& csv) {
  std::filesystem::path partial = csv;
  partial += ".partial";
  return partial;
}

[[noreturn]] void fail(std::string_view what, const std::filesystem::path& file, int error) {
  throw OutputError(fmt::format("cannot {} '{}': {}", what, file.string(), std::strerror(error)));
}

}  // namespace

TimeseriesWriter::TimeseriesWriter(std::filesystem::path csv, std::vector<std::string> columns, std::FILE* file,
                                   std::uint64_t bytes)
    : path_(std::move(csv)), partial_(partial_path_of(path_)), columns_(std::move(columns)), file_(file), bytes_(bytes) {}

TimeseriesWriter::TimeseriesWriter(std::filesystem::path csv, std::vector<std::string> columns)
    : path_(std::move(csv)), partial_(partial_path_of(path_)), columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("TimeseriesWriter: no columns given");
  file_ = std::fopen(partial_.c_str(), "wb");
  if (file_ == nullptr) fail("open for writing", partial_, errno);
  write_line(header());
}

TimeseriesWriter TimeseriesWriter::continued(std::filesystem::path csv, std::vector<std::string> columns) {
  return TimeseriesWriter(std::move(csv), std::move(columns), nullptr, 0);
}

TimeseriesWriter TimeseriesWriter::resume(std::filesystem::path csv, std::vector<std::string> columns,
                                          std::uint64_t bytes) {
  TimeseriesWriter writer = continued(std::move(csv), std::move(columns));
  writer.continue_at(bytes);
  return writer;
}

void TimeseriesWriter::serialise(StateArchive& a) {
  if (!a.loading()) sync();
  std::uint64_t bytes = bytes_;
  a.value(bytes);
  if (a.loading()) continue_at(bytes);
}

void TimeseriesWriter::continue_at(std::uint64_t bytes) {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
  bytes_ = bytes;
  std::error_code error;
  // Killed between ending the series and writing summary.json: the series is whole but the run is
  // not recorded as ended; take it back.
  if (!std::filesystem::exists(partial_) && std::filesystem::exists(path_)) std::filesystem::rename(path_, partial_, error);
  const std::uintmax_t size = std::filesystem::file_size(partial_, error);
  if (error) throw OutputError(fmt::format("cannot resume '{}': {}", partial_.string(), error.message()));
  if (size < bytes)
    throw OutputError(fmt::format("cannot resume '{}': it holds {} bytes, the checkpoint expects at least {}",
                                  partial_.string(), size, bytes));
  if (::truncate(partial_.c_str(), static_cast<off_t>(bytes)) != 0) fail("truncate", partial_, errno);
  file_ = std::fopen(partial_.c_str(), "r+b");
  if (file_ == nullptr) fail("open for writing", partial_, errno);
  const std::string expected = header() + "\n";
  std::string found(expected.size(), '\0');
  if (std::fread(found.data(), 1, found.size(), file_) != found.size() || found != expected)
    throw OutputError(fmt::format("cannot resume '{}': its header is not this case's", partial_.string()));
  if (std::fseek(file_, 0, SEEK_END) != 0) fail("seek in", partial_, errno);
}

TimeseriesWriter::TimeseriesWriter(TimeseriesWriter&& other) noexcept
    : path_(std::move(other.path_)), partial_(std::move(other.partial_)), columns_(std::move(other.columns_)),
      file_(other.file_), bytes_(other.bytes_) {
  other.file_ = nullptr;
}

TimeseriesWriter::~TimeseriesWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

std::string TimeseriesWriter::header() const {
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i > 0) header += ',';
    header += csv_field(columns_[i]);
  }
  return header;
}

void TimeseriesWriter::append(const std::vector<double>& row) {
  if (row.size() != columns_.size()) {
    throw std::invalid_argument(fmt::format("TimeseriesWriter '{}': row has {} values, expected {}",
                                            path_.string(), row.size(), columns_.size()));
  }
  std::string line;
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (i > 0) line += ',';
    line += csv_number(row[i]);
  }
  write_line(line);
}

void TimeseriesWriter::write_line(const std::string& line) {
  if (file_ == nullptr) throw OutputError(fmt::format("'{}' is closed", partial_.string()));
  const std::string text = line + '\n';
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0)
    fail("write", partial_, errno != 0 ? errno : EIO);
  bytes_ += text.size();
}

void TimeseriesWriter::sync() {
  if (file_ == nullptr) return;
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) fail("flush to disk", partial_, errno);
}

void TimeseriesWriter::finish() {
  sync();
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) fail("close", partial_, errno);
  if (::rename(partial_.c_str(), path_.c_str()) != 0) fail(fmt::format("rename '{}' to", partial_.string()), path_, errno);
  sync_directory(path_.parent_path());
}

}  // namespace lcmsph
