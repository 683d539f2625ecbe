#pragma once
// Whole-file writes that never leave a truncated file under the final name.
#include <filesystem>
#include <string_view>

namespace lcmsph {

// Writes `contents` to `<file>.tmp`, flushes it to the disk (fsync), renames it onto `file` and
// flushes the directory. A crash, a kill or a full disk part-way leaves at worst a stray `.tmp`,
// never a half-written .vtp/.pvd/.json/checkpoint that a reader takes as complete; rename() within
// one directory replaces the old file in one step on POSIX.
// Throws OutputError (common/output_error.hpp) naming the file and the system's reason.
void write_file_atomically(const std::filesystem::path& file, std::string_view contents);

// Flushes a directory's entries (a rename or a new file in it) to the disk. Throws OutputError.
void sync_directory(const std::filesystem::path& directory);

// Creates `directory` and its parents; throws OutputError (not filesystem_error) on failure.
void create_output_directory(const std::filesystem::path& directory);

}  // namespace lcmsph
