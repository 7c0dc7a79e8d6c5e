#include "base/temporary_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace hds {
namespace {

std::string DirectoryOf(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

// write(2) until every byte is out: a short write (the last bytes that fit) is followed by one
// that reports why the rest does not.
bool WriteAll(int fd, const unsigned char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      return false;
    }
    data += n;
    size -= size_t(n);
  }
  return true;
}

}  // namespace

std::string UniqueSuffix() {
  static std::atomic<unsigned> counter{0};
  const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
  char text[16];
  std::snprintf(text, sizeof text, "%08x", unsigned(now * 2654435761u) ^ (counter++ << 20));
  return text;
}

std::string TemporaryPathBeside(const std::string& path) {
  const std::filesystem::path target(path);
  const std::filesystem::path parent = target.parent_path();
  const std::string name = "." + target.stem().string() + ".tmp-" + std::to_string(getpid()) + "-" +
                           UniqueSuffix() + target.extension().string();
  return ((parent.empty() ? std::filesystem::path(".") : parent) / name).string();
}

bool WriteFileAtomic(const std::string& path, const void* data, size_t size, std::string* error) {
  const std::string temporary = TemporaryPathBeside(path);
  auto fail = [&](const std::string& what) {
    if (error) *error = "cannot write '" + path + "': " + what;
    ::unlink(temporary.c_str());
    return false;
  };
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return fail(std::strerror(errno));
  // Each step's errno is taken before close() can replace it.
  const bool written = WriteAll(fd, static_cast<const unsigned char*>(data), size);
  const int writeErrno = errno;
  const bool synced = written && ::fsync(fd) == 0;
  const int syncErrno = errno;
  const bool closed = ::close(fd) == 0;
  if (!written) return fail(std::strerror(writeErrno));
  if (!synced) return fail(std::strerror(syncErrno));
  if (!closed) return fail(std::strerror(errno));
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    return fail(std::string("cannot replace the file: ") + std::strerror(errno));
  // The rename is durable only once the directory is: without this a crash can bring back the
  // old file or none. A directory that cannot be opened for it is no error (some file systems).
  const int dir = ::open(DirectoryOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  return true;
}

bool CheckReplaceable(const std::string& path, std::string* error) {
  auto fail = [&](const std::string& what) {
    if (error) *error = "'" + path + "': " + what;
    return false;
  };
  const std::string directory = DirectoryOf(path);
  struct stat st {};
  if (::stat(directory.c_str(), &st) != 0)
    return fail("directory '" + directory + "' does not exist");
  if (!S_ISDIR(st.st_mode)) return fail("'" + directory + "' is not a directory");
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return fail("is a directory");
  const std::string probe =
      directory + "/.hds-write-probe-" + std::to_string(getpid()) + "-" + UniqueSuffix();
  const int fd = ::open(probe.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0600);
  if (fd < 0) return fail("directory '" + directory + "' is not writable: " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

}  // namespace hds
