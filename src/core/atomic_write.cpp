#include "coif/core/atomic_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include <fmt/format.h>

namespace coif {
namespace {

// fsync of a file or folder by path; false with errno set on failure.
bool sync_path(const std::filesystem::path& p, int flags) {
  const int fd = ::open(p.c_str(), flags | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  const int saved = errno;
  ::close(fd);
  errno = saved;
  return ok;
}

}  // namespace

Status write_file_atomically(const std::filesystem::path& path,
                             const std::function<Status(const std::filesystem::path&)>& write) {
  namespace fs = std::filesystem;
  const std::string name = path.string();
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    return not_found(
        fmt::format("{}: the folder {} does not exist; create it first", name, folder.string()));

  static std::atomic<unsigned> serial{0};
  const fs::path temp =
      folder / fmt::format(".{}.tmp-{}-{}{}", path.stem().string(), static_cast<long>(::getpid()),
                           serial.fetch_add(1), path.extension().string());
  auto discard = [&] {
    std::error_code ignored;
    fs::remove(temp, ignored);
  };

  if (Status written = write(temp); !written) {
    discard();
    return written;
  }
  if (!sync_path(temp, O_RDONLY)) {
    const std::string why = std::strerror(errno);
    discard();
    return io_error(fmt::format("{}: cannot flush the new file to disk ({}); check the disk space",
                                name, why));
  }
  fs::rename(temp, path, ec);
  if (ec) {
    discard();
    return io_error(fmt::format("{}: cannot replace the file ({}); check the folder's permissions",
                                name, ec.message()));
  }
  // The rename itself is durable only once the folder is flushed; failing here loses nothing.
  sync_path(folder, O_RDONLY | O_DIRECTORY);
  return {};
}

}  // namespace coif
