#include "io/AtomicWrite.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "common/Error.hpp"

namespace bedshear {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& tmp, int err) {
  std::remove(tmp.c_str());
  std::string what = "cannot write '" + path + "': " + std::strerror(err);
  if (err == ENOSPC || err == EDQUOT)
    what +=
        " (the disk is full: free space or choose another [output] folder; the files "
        "written before are complete)";
  throw IoError(what);
}

}  // namespace

void write_atomically(const std::string& path, std::string_view bytes) {
  const std::string tmp = path + ".partial";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, tmp, errno);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail(path, tmp, err);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) fail(path, tmp, errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(path, tmp, errno);
}

}  // namespace bedshear
