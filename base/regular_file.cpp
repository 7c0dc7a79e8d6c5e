#include "base/regular_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>

namespace hds {

namespace {

const char* KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

std::string SizeText(size_t bytes) {
  if (bytes >= (size_t(1) << 30) && bytes % (size_t(1) << 30) == 0)
    return std::to_string(bytes >> 30) + " GiB";
  if (bytes >= (size_t(1) << 20) && bytes % (size_t(1) << 20) == 0)
    return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

// Opens without blocking (a FIFO with no writer would block a plain open) and checks the
// descriptor, so the file checked is the file read. Returns -1 with *error set.
int OpenRegular(const std::string& path, size_t maxBytes, size_t* size, std::string* error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    *error = errno == ENOENT ? "no such file" : std::strerror(errno);
    if (!error->empty()) (*error)[0] = char(std::tolower((*error)[0]));
    return -1;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    *error = std::string("not a regular file (") + KindOf(st.st_mode) + ")";
    ::close(fd);
    return -1;
  }
  if (size_t(st.st_size) > maxBytes) {
    *error = std::to_string(st.st_size) + " bytes, over the limit of " + SizeText(maxBytes);
    ::close(fd);
    return -1;
  }
  *size = size_t(st.st_size);
  return fd;
}

}  // namespace

std::string CheckRegularFile(const std::string& path, size_t maxBytes) {
  std::string error;
  size_t size = 0;
  const int fd = OpenRegular(path, maxBytes, &size, &error);
  if (fd >= 0) ::close(fd);
  return error;
}

bool ReadRegularFile(const std::string& path, size_t maxBytes, std::string* bytes,
                     std::string* error) {
  size_t size = 0;
  const int fd = OpenRegular(path, maxBytes, &size, error);
  if (fd < 0) return false;
  bytes->assign(size, '\0');
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, bytes->data() + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      *error = std::string("read error: ") + std::strerror(errno);
      ::close(fd);
      return false;
    }
    if (n == 0) break;  // shrank while reading: keep what is there
    done += size_t(n);
  }
  bytes->resize(done);
  ::close(fd);
  return true;
}

}  // namespace hds
