#include "file_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace coif::session::detail {

std::shared_ptr<FileLock> FileLock::try_acquire(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd < 0) return nullptr;
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return nullptr;
  }
  return std::shared_ptr<FileLock>(new FileLock(path, fd));
}

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);
}

void FileLock::remove_file() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace coif::session::detail
