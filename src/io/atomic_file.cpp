#include "coif/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

namespace coif::io {
namespace fs = std::filesystem;

namespace {

std::string errno_text(int e) { return std::error_code(e, std::generic_category()).message(); }

// The process umask without changing it (umask(2) can only set it, racing other threads);
// Linux reports it in /proc/self/status since 4.7. 022 is the usual value otherwise.
mode_t current_umask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
  return 022;
}

}  // namespace

Status write_file_atomic(const fs::path& path, std::span<const std::uint8_t> bytes) {
  const std::string name = path.string();
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    return not_found(name + ": the folder " + folder.string() +
                     " does not exist; create it or choose another output path");

  // A hidden name beside the target; mkstemp fills in the X's. (Built by appending: GCC 12
  // warns falsely on `"." + std::string` under -O2.)
  std::string tmp_name(1, '.');
  tmp_name.append(path.filename().string()).append(".tmp-XXXXXX");
  std::string tmpl = (folder / tmp_name).string();
  const int fd = mkstemp(tmpl.data());
  if (fd < 0)
    return io_error(name + ": cannot create a temporary file in " + folder.string() + ": " +
                    errno_text(errno) + "; check that the folder is writable");

  auto fail = [&](const std::string& what, int e) -> Status {
    ::close(fd);
    ::unlink(tmpl.c_str());
    return io_error(name + ": " + what + ": " + errno_text(e));
  };

  struct stat existing {};
  const mode_t mode = ::stat(name.c_str(), &existing) == 0 ? (existing.st_mode & 07777)
                                                           : (0666 & ~current_umask());
  if (::fchmod(fd, mode) != 0) return fail("cannot set the file's permissions", errno);

  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail("writing failed (is the disk full?)", errno);
    }
    done += static_cast<std::size_t>(n);
  }
  // fsync before rename: otherwise a crash can leave the new name pointing at empty data.
  if (::fsync(fd) != 0) return fail("flushing to disk failed", errno);
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(tmpl.c_str());
    return io_error(name + ": closing failed: " + errno_text(e));
  }
  if (::rename(tmpl.c_str(), name.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmpl.c_str());
    return io_error(name + ": cannot replace the file: " + errno_text(e));
  }
  // Make the rename itself durable. Failure here is not worth failing the export over.
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  return {};
}

Result<std::vector<std::uint8_t>> read_file(const fs::path& path, std::uint64_t max_bytes) {
  const std::string name = path.string();
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return not_found(name + ": no such file");
  if (!fs::is_regular_file(st)) return bad_input(name + ": not a regular file");
  const std::uint64_t size = fs::file_size(path, ec);
  if (ec) return io_error(name + ": cannot read its size: " + ec.message());
  if (size > max_bytes)
    return bad_input(name + ": the file is " + std::to_string(size) + " bytes, more than the limit of " +
                     std::to_string(max_bytes) + " bytes; raise ImportOptions::max_file_bytes if the file is trusted");

  std::ifstream in(path, std::ios::binary);
  if (!in) return io_error(name + ": cannot open: " + errno_text(errno));
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (static_cast<std::uint64_t>(in.gcount()) != size)
    return io_error(name + ": the file shrank while being read (" + std::to_string(in.gcount()) +
                    " of " + std::to_string(size) + " bytes)");
  return bytes;
}

}  // namespace coif::io
