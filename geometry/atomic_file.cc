#include "geometry/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace packbot::geometry {
namespace {

std::string Reason(int error) {
  std::string reason = std::strerror(error);
  if (error == ENOENT) reason += " (does the directory exist?)";
  if (error == EACCES || error == EPERM || error == EROFS) reason += " (is the directory writable?)";
  if (error == ENOSPC || error == EDQUOT) reason += " (is the disk full?)";
  if (error == EISDIR) reason += " (the path is a directory; name a file)";
  return reason;
}

[[noreturn]] void Fail(const std::string& what, const std::string& path, const std::string& doing,
                       int error) {
  throw FileWriteError("cannot write " + what + " '" + path + "': " + doing + ": " + Reason(error));
}

// The checks both writing and probing start with: a path given, and not a directory.
void CheckTarget(const std::string& path, const std::string& what) {
  if (path.empty()) throw FileWriteError("cannot write " + what + ": no path given");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) Fail(what, path, "opening it", EISDIR);
}

// Creates a new file ".NAME.TAG.PID.N" next to `target` (O_EXCL: unique across threads and
// processes) and returns its descriptor, or -1 with errno set.
int CreateSibling(const std::filesystem::path& target, const char* tag, std::filesystem::path* created) {
  static std::atomic<unsigned long> counter{0};
  *created = target.parent_path() / ("." + target.filename().string() + "." + tag + "." +
                                     std::to_string(::getpid()) + "." + std::to_string(counter++));
  return ::open(created->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
}

}  // namespace

namespace internal {

void WriteFileAtomicallyInChunks(const std::string& path, std::string_view contents,
                                 const std::string& what, std::size_t chunk_bytes,
                                 const std::function<void(std::size_t)>& after_chunk) {
  CheckTarget(path, what);
  std::filesystem::path target(path);
  std::error_code ec;
  // A symbolic link is written through: its target is replaced, the link kept.
  if (std::filesystem::is_symlink(target, ec)) {
    const std::filesystem::path resolved = std::filesystem::weakly_canonical(target, ec);
    if (!ec) target = resolved;
  }
  // The replaced file keeps its permissions.
  struct stat old_stat {};
  const bool replacing = ::stat(target.c_str(), &old_stat) == 0;
  std::filesystem::path temp;
  const int fd = CreateSibling(target, "tmp", &temp);
  if (fd < 0) Fail(what, path, "creating a temporary file next to it", errno);
  if (replacing) (void)::fchmod(fd, old_stat.st_mode & 07777);
  auto abandon = [&](const std::string& doing, int error) {
    ::close(fd);
    ::unlink(temp.c_str());
    Fail(what, path, doing, error);
  };
  std::size_t written = 0;
  if (chunk_bytes == 0) chunk_bytes = contents.size();
  while (written < contents.size()) {
    const std::size_t end = std::min(contents.size(), written + chunk_bytes);
    while (written < end) {
      const ssize_t n = ::write(fd, contents.data() + written, end - written);
      if (n < 0) {
        if (errno == EINTR) continue;
        abandon("writing", errno);
      }
      written += static_cast<std::size_t>(n);
    }
    if (after_chunk) after_chunk(written);
  }
  if (::fsync(fd) != 0) abandon("flushing to disk", errno);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    Fail(what, path, "closing", error);
  }
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    Fail(what, path, "renaming the temporary file over it", error);
  }
  // The rename itself reaches the disk with the directory.
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    (void)::fsync(dir_fd);
    ::close(dir_fd);
  }
}

}  // namespace internal

void WriteFileAtomically(const std::string& path, std::string_view contents, const std::string& what) {
  internal::WriteFileAtomicallyInChunks(path, contents, what, 0, nullptr);
}

void CheckFileWritable(const std::string& path, const std::string& what) {
  CheckTarget(path, what);
  std::filesystem::path probe;
  const int fd = CreateSibling(path, "probe", &probe);
  if (fd < 0) Fail(what, path, "creating a file next to it", errno);
  ::close(fd);
  ::unlink(probe.c_str());
}

void PrepareOutputDirectory(const std::string& dir, const std::string& what) {
  if (dir.empty()) throw FileWriteError("cannot write " + what + ": no path given");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::error_code is_dir_error;
  if (!std::filesystem::is_directory(dir, is_dir_error)) {
    throw FileWriteError("cannot write " + what + " '" + dir + "': " +
                         (ec ? ec.message() : std::string("a file of that name is in the way")) +
                         " (name a directory, or a path where one can be created)");
  }
  CheckFileWritable((std::filesystem::path(dir) / "probe").string(), what);
}

}  // namespace packbot::geometry
