#pragma once
// Autosave and crash recovery for the editing session (edit_session.h).
//
// While the document has changes that are neither saved nor autosaved, the autosave writes it
// `interval` seconds after the first such change (the clock is passed in: tick(now) once a frame,
// so tests need not sleep) to a file of its own, never to the project:
//   project "dir/hair.coif"  ->  "dir/hair.autosave.coif"   (same folder: the document's relative
//                                                            photo paths resolve the same way)
//   untitled                 ->  "$XDG_STATE_HOME/coif/untitled-<instance>.autosave.coif"
//                                (XDG_STATE_HOME unset or relative: "$HOME/.local/state")
// Every Autosave object is an instance ("<pid>-<n>"), so two untitled windows never write over
// each other's work. The instance holds an advisory lock on "<autosave>.lock" while it owns its
// untitled autosave; the kernel drops it when the process ends, crash or not. Recovery offers
// only untitled autosaves whose lock it can take (their writer is gone), the newest first, and
// keeps the lock while the offer is open, so a second window starting meanwhile skips it.
// The autosave file is an ordinary project file with one extra top-level key that older and
// newer builds keep as an unknown key:
//   "coif_autosave": {"base_dir": "/abs/folder", "project": "/abs/hair.coif" | null}
// base_dir is the folder the document's relative paths were relative to: for an untitled
// document that is not the autosave's folder, and recovery puts it back so photos still load.
//
// Saving the project (or quitting cleanly, or undoing back to the saved state) deletes the
// autosave: discard(). On the next start, find_recovery(project) offers an autosave that is
// newer than the project (modification time) and holds a different document; recover() loads it
// into the session marked modified, with the real project path, so Save writes the real file.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "coif/core/result.h"
#include "coif/project/document.h"
#include "coif/session/edit_session.h"

namespace coif::session {

using WallClock = std::chrono::system_clock;

/// The extra top-level key of autosave files (see above).
inline constexpr const char* kAutosaveKey = "coif_autosave";

struct AutosaveOptions {
  std::chrono::seconds interval{120};  ///< delay after the first unsaved change, > 0
  /// Folder of the untitled autosave; nullopt = $XDG_STATE_HOME/coif (see above). Tests set it.
  std::optional<std::filesystem::path> untitled_dir;
};

/// The folder of the untitled autosave: options.untitled_dir, or $XDG_STATE_HOME/coif, or
/// $HOME/.local/state/coif. NotFound when neither variable is set to an absolute path.
Result<std::filesystem::path> untitled_autosave_dir(const AutosaveOptions& options = {});

/// Where the autosave of `project` lives (see the top of this file); untitled (nullopt): that of
/// the Autosave `instance`, or "untitled.autosave.coif" (the name before instances) when empty.
Result<std::filesystem::path> autosave_path(const std::optional<std::filesystem::path>& project,
                                            const AutosaveOptions& options = {},
                                            std::string_view instance = {});

/// Writes `doc` as an autosave file at `path` (atomic, no ".bak"), recording doc.base_dir and
/// `project` under kAutosaveKey. Refuses to write over `project` itself.
Status write_autosave(const project::Document& doc,
                      const std::optional<std::filesystem::path>& project,
                      const std::filesystem::path& path);

namespace detail {
class FileLock;
}

/// An autosave file offered at start-up.
struct Recovery {
  std::filesystem::path autosave;                ///< the autosave file
  std::optional<std::filesystem::path> project;  ///< the project it belongs to (nullopt: untitled)
  WallClock::time_point saved_at;                ///< the autosave's modification time
  /// Untitled: the autosave's lock, held while this offer lives (see the top of this file).
  std::shared_ptr<detail::FileLock> hold;
};

/// The autosave of `project` when there is one worth offering: it exists, reads as a project,
/// and either the project file is gone or the autosave is newer than it and holds a different
/// document. Untitled (nullopt): the newest untitled autosave that reads and whose writer is gone.
/// nullopt otherwise (an unreadable autosave is logged as a warning, never an error at start-up).
std::optional<Recovery> find_recovery(const std::optional<std::filesystem::path>& project,
                                      const AutosaveOptions& options = {});

/// Deletes an offered autosave the user declined (and its lock file).
void discard_recovery(const Recovery& recovery);

/// Reads an autosave file: the document with kAutosaveKey removed and base_dir restored.
Result<project::Document> read_autosave(const std::filesystem::path& path);

/// The periodic writer. One per session; the UI calls tick() every frame and discard() after
/// a successful save and on a clean quit.
class Autosave {
 public:
  explicit Autosave(AutosaveOptions options = {});
  ~Autosave();
  Autosave(Autosave&&) noexcept;
  Autosave& operator=(Autosave&&) noexcept;

  /// Writes the autosave when the session has had unsaved, not yet autosaved changes for at
  /// least options.interval (measured from the first tick that saw them). Returns true when it
  /// wrote. An unmodified session (just saved, or undone back to its saved state) deletes an
  /// autosave this object wrote. A failed write is returned and retried one interval later.
  Result<bool> tick(const EditSession& session, WallClock::time_point now);

  /// Loads the offered autosave into `session`: its document (base_dir as recorded), marked
  /// modified, with recovery.project as the session's file (so Save writes the real project).
  /// The autosave file is kept, and adopted by this object, until the session is saved and
  /// discard() deletes it (a crash right after recovery loses nothing). On error the session
  /// is unchanged.
  Status recover(EditSession& session, const Recovery& recovery);

  /// Writes the autosave now (if the session is modified; otherwise does nothing).
  Status write_now(const EditSession& session);

  /// Deletes the autosave of the session's file, and the one this object last wrote when that
  /// was elsewhere (an untitled autosave after Save As). Missing files are not an error.
  void discard(const EditSession& session);

  /// The file this object last wrote, if it still exists as far as it knows.
  const std::optional<std::filesystem::path>& written() const { return written_; }
  const AutosaveOptions& options() const { return options_; }
  /// This object's name among the instances writing untitled autosaves ("<pid>-<n>").
  const std::string& instance() const { return instance_; }

 private:
  /// Deletes `path` (written earlier) and, when it is the untitled autosave this object holds
  /// locked, the lock file and the lock.
  void forget(const std::filesystem::path& path);

  AutosaveOptions options_;
  std::string instance_;
  std::shared_ptr<detail::FileLock> lock_;         ///< of the untitled autosave written_ names
  std::optional<std::uint64_t> written_revision_;  ///< session revision last written
  std::optional<WallClock::time_point> pending_since_;
  std::optional<std::filesystem::path> written_;
};

}  // namespace coif::session
