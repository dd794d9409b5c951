#include "erlangen/io/read_file.hpp"

#include "erlangen/core/error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace erlangen {

namespace {

[[noreturn]] void fail_errno(const std::string& path, const char* what, int error) {
  throw InputError(location_prefix(path) + what + " (" + std::strerror(error) + ")");
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

}  // namespace

FileContents read_regular_file(const std::string& path) {
  // O_NONBLOCK: opening a FIFO without a writer would otherwise wait forever; it changes nothing
  // for a regular file.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) fail_errno(path, "cannot open", errno);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) fail_errno(path, "cannot open", errno);
  if (!S_ISREG(st.st_mode))
    throw InputError(location_prefix(path) + "not a regular file (" + kind_of(st.st_mode) + ")");
  // What the file holds now bounds what is read: one spare byte tells a file that grew.
  const std::size_t size = static_cast<std::size_t>(std::max<off_t>(st.st_size, 0));
  FileContents contents;
  contents.data.reset(new char[size + 1]);  // uninitialized on purpose
  while (contents.size < size + 1) {
    const ssize_t n = ::read(fd, contents.data.get() + contents.size, size + 1 - contents.size);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_errno(path, "cannot read", errno);
    }
    if (n == 0) break;
    contents.size += std::size_t(n);
  }
  if (contents.size > size) throw InputError(location_prefix(path) + "the file grew while it was read");
  return contents;
}

}  // namespace erlangen
