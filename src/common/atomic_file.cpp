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

void write_all(int fd, std::string_view contents, const std::filesystem::path& file) {
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write", file, n < 0 ? errno : ENOSPC);
    written += static_cast<std::size_t>(n);
  }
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
  write_file_atomically(file, {contents});
}

void write_file_atomically(const std::filesystem::path& file, std::initializer_list<std::string_view> pieces) {
  AtomicFileWriter out(file);
  for (const std::string_view piece : pieces) out.write(piece);
  out.commit();
}

AtomicFileWriter::AtomicFileWriter(std::filesystem::path file) : file_(std::move(file)), tmp_(file_) {
  tmp_ += ".tmp";
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail("open for writing", tmp_, errno);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ < 0) return;
  ::close(fd_);
  std::error_code ignored;  // the error that ended the writing is the one worth reporting
  std::filesystem::remove(tmp_, ignored);
}

void AtomicFileWriter::write(std::string_view piece) { write_all(fd_, piece, tmp_); }

void AtomicFileWriter::commit() {
  if (::fsync(fd_) != 0) fail("flush to disk", tmp_, errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int error = errno;
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
    fail("close", tmp_, error);
  }
  if (::rename(tmp_.c_str(), file_.c_str()) != 0) {
    const int error = errno;
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
    fail(fmt::format("rename '{}' to", tmp_.string()), file_, error);
  }
  sync_directory(file_.parent_path());
}

}  // namespace lcmsph
