#pragma once
// The output directory of `lcmsph run`: what may be written where, and what a resume finds there.
#include <filesystem>
#include <optional>
#include <string>

namespace lcmsph::app {

// The directory accepted for a new run of the case whose text (the case as run) is `case_text`:
// created if missing; an empty one, or one holding a finished run of the same case, is used (the old
// results are removed first, so that files of two runs never mix). Refused, with the reason, when it
// holds another case's results, an unfinished run (which --resume continues), or files that are not
// lcmsph's; `overwrite` accepts it anyway and removes the lcmsph files in it (only those).
// Throws OutputError when it cannot be created or cleared.
std::optional<std::string> refuse_output_directory(const std::filesystem::path& dir, const std::string& case_text,
                                                   bool overwrite);

// An exclusive advisory lock (flock) on the output directory for as long as the object lives, so
// that two runs, or a run and a resume, never write into one directory at once. The directory is
// created if missing. Throws OutputError when it cannot be created or opened; held() is false when
// another lcmsph process holds the lock.
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::filesystem::path& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  bool held() const { return held_; }

 private:
  int fd_ = -1;
  bool held_ = false;
};

// The files and directories a run writes into its output directory.
bool is_run_output(const std::filesystem::path& name);

// A run's status from its summary.json; empty when there is none (still running, or killed).
std::string run_status(const std::filesystem::path& dir);

}  // namespace lcmsph::app
