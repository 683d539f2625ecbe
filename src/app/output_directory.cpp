#include "app/output_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "checkpoint/checkpoint_file.hpp"
#include "common/atomic_file.hpp"
#include "common/output_error.hpp"

namespace lcmsph::app {

namespace fs = std::filesystem;

namespace {

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void remove_run_outputs(const fs::path& dir) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (!is_run_output(entry.path().filename())) continue;
    fs::remove_all(entry.path(), error);
    if (error)
      throw OutputError(fmt::format("cannot remove the old result '{}': {}", entry.path().string(), error.message()));
  }
}

}  // namespace

DirectoryLock::DirectoryLock(const fs::path& dir) {
  create_output_directory(dir);
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw OutputError(fmt::format("cannot open directory '{}': {}", dir.string(), std::strerror(errno)));
  held_ = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

bool is_run_output(const fs::path& name) {
  const std::string n = name.string();
  for (const char* ours : {"case.toml", "geometry.json", "summary.json", "timeseries.csv", "timeseries.csv.partial",
                           "sensors.csv", "sensors.csv.partial", "fill_time.csv", "dry_spots.csv", "particles.pvd",
                           "fill_time.vtp", "surface_fill_time.json",  // a 3D part's
                           "particles", "checkpoints", "figures"})
    if (n == ours) return true;
  return n.size() > 4 && n.compare(n.size() - 4, 4, ".tmp") == 0;  // left by a killed atomic write
}

std::string run_status(const fs::path& dir) {
  const fs::path summary = dir / "summary.json";
  if (!fs::exists(summary)) return {};
  try {
    const nlohmann::json j = nlohmann::json::parse(read_all(summary));
    return j.value("status", std::string("unknown"));
  } catch (const std::exception&) {
    return "unreadable";
  }
}

std::optional<std::string> refuse_output_directory(const fs::path& dir, const std::string& case_text, bool overwrite) {
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error))
    return fmt::format("--out {}: exists and is not a directory", dir.string());
  if (!fs::exists(dir, error)) {
    create_output_directory(dir);
    return std::nullopt;
  }
  bool empty = true, foreign = false;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    empty = false;
    if (!is_run_output(entry.path().filename())) foreign = true;
  }
  if (error) throw OutputError(fmt::format("cannot read directory '{}': {}", dir.string(), error.message()));
  if (empty) return std::nullopt;
  if (!overwrite) {
    const fs::path old_case = dir / "case.toml";
    if (!fs::exists(old_case) || foreign)
      return fmt::format("--out {}: not empty, and not only an lcmsph run's results; choose another --out, or add "
                         "--overwrite to write into it (lcmsph then removes only its own files there)", dir.string());
    if (read_all(old_case) != case_text)
      return fmt::format("--out {}: holds the results of another case (its case.toml differs from this one, "
                         "overrides included); choose another --out, or add --overwrite to replace them", dir.string());
    const std::string status = run_status(dir);
    if ((status.empty() || status == "interrupted") && !CheckpointDirectory(dir / "checkpoints").files().empty())
      return fmt::format("--out {}: holds an unfinished run of this case; continue it with `lcmsph run --resume {}`, "
                         "or add --overwrite to start again", dir.string(), dir.string());
  }
  remove_run_outputs(dir);
  return std::nullopt;
}

}  // namespace lcmsph::app
