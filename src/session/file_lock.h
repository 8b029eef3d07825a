#pragma once
// An advisory lock (flock) on a small file next to an autosave, held while an instance owns that
// autosave (internal to coif::session). The kernel drops it when the process ends, crash or not,
// so a lock that can be taken means nobody alive is writing the autosave: it is an orphan that
// recovery may offer. Two FileLocks on one file conflict even inside one process (flock locks
// belong to the open file), which lets tests play two instances.
#include <filesystem>
#include <memory>

namespace coif::session::detail {

class FileLock {
 public:
  /// Creates `path` if needed and locks it without waiting; nullptr when another holder has it or
  /// the file cannot be created (an unwritable folder: the caller then writes no autosave there
  /// anyway).
  static std::shared_ptr<FileLock> try_acquire(const std::filesystem::path& path);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// Deletes the lock file; the lock itself goes with this object (a prober that opened the file
  /// just before then locks a file nobody looks for again: harmless).
  void remove_file();

 private:
  FileLock(std::filesystem::path path, int fd) : path_(std::move(path)), fd_(fd) {}
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace coif::session::detail
