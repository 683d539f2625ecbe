#pragma once
// Whole-file writes that never leave a truncated file under the final name.
#include <filesystem>
#include <initializer_list>
#include <string_view>

namespace lcmsph {

// Writes `contents` to `<file>.tmp`, flushes it to the disk (fsync), renames it onto `file` and
// flushes the directory. A crash, a kill or a full disk part-way leaves at worst a stray `.tmp`,
// never a half-written .vtp/.pvd/.json/checkpoint that a reader takes as complete; rename() within
// one directory replaces the old file in one step on POSIX.
// Throws OutputError (common/output_error.hpp) naming the file and the system's reason.
void write_file_atomically(const std::filesystem::path& file, std::string_view contents);
// The same, with the file's contents given in pieces written one after the other (a header before a
// large payload, without a copy of both).
void write_file_atomically(const std::filesystem::path& file, std::initializer_list<std::string_view> pieces);

// The same for a file written in pieces as they are made (a large snapshot, never held whole in memory):
// write() appends to `<file>.tmp`, commit() flushes it and renames it onto `file`. Destroyed without
// commit() (an exception part-way), it removes the `.tmp`. Throws OutputError.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::filesystem::path file);
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter();

  void write(std::string_view piece);
  void commit();

 private:
  std::filesystem::path file_, tmp_;
  int fd_ = -1;
};

// Flushes a directory's entries (a rename or a new file in it) to the disk. Throws OutputError.
void sync_directory(const std::filesystem::path& directory);

// Creates `directory` and its parents; throws OutputError (not filesystem_error) on failure.
void create_output_directory(const std::filesystem::path& directory);

}  // namespace lcmsph
