#include "common/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "common/output_error.hpp"

namespace lcmsph {

namespace {

[[noreturn]] void fail(std::string_view what, const std::filesystem::path& file, int error) {
  throw OutputError(fmt::format("cannot {} '{}': {}", what, file.string(), std::strerror(error)));
}

void write_whole_file(const std::filesystem::path& file, std::string_view contents) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("open for writing", file, errno);
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail("write", file, error);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    fail("flush to disk", file, error);
  }
  if (::close(fd) != 0) fail("close", file, errno);
}

}  // namespace

void sync_directory(const std::filesystem::path& directory) {
  const std::filesystem::path dir = directory.empty() ? std::filesystem::path(".") : directory;
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail("open directory", dir, errno);
  // Some file systems refuse fsync on a directory (EINVAL): nothing more can be done there.
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int error = errno;
    ::close(fd);
    fail("flush directory", dir, error);
  }
  ::close(fd);
}

void create_output_directory(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error)
    throw OutputError(fmt::format("cannot create directory '{}': {}", directory.string(), error.message()));
  if (!std::filesystem::is_directory(directory))
    throw OutputError(fmt::format("cannot use '{}' as an output directory: it is not a directory", directory.string()));
}

void write_file_atomically(const std::filesystem::path& file, std::string_view contents) {
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  try {
    write_whole_file(tmp, contents);
  } catch (...) {
    std::error_code ignored;  // the write error is the one worth reporting
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    const int error = errno;
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    fail(fmt::format("rename '{}' to", tmp.string()), file, error);
  }
  sync_directory(file.parent_path());
}

}  // namespace lcmsph
