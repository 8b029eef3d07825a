#pragma once
// The editing session of the desktop app, without any window: the document being edited, its
// undo history, the file it belongs to (none while untitled) and a revision number that changes
// with every change of the document's content, so the pipeline worker (pipeline_worker.h) and
// the autosave (autosave.h) can tell "something changed" without comparing documents.
//
//   EditSession s;                                     // untitled, empty document
//   s.open("hair/long_straight.coif");                 // or a Status naming the file
//   s.apply(project::SetStrokePoints{...});            // undoable, validated
//   if (s.revision() != submitted)                     // once per frame
//     worker.submit(s.document(), s.take_dirty(), submitted = s.revision());
//   s.save();                                          // atomic, keeps "<file>.bak"
//
// Not thread-safe: the UI thread owns it (the worker gets copies of the document).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "coif/core/result.h"
#include "coif/project/commands.h"
#include "coif/project/dirty.h"
#include "coif/project/document.h"
#include "coif/project/history.h"
#include "coif/project/validate.h"

namespace coif::session {

class EditSession {
 public:
  /// An untitled session with an empty document (base_dir: the working directory).
  EditSession();
  /// A session on `doc`; `path` is the file it is saved to (nullopt = untitled). Not modified.
  explicit EditSession(project::Document doc,
                       std::optional<std::filesystem::path> path = std::nullopt);

  const project::Document& document() const { return doc_; }
  /// The project file, or nullopt while untitled.
  const std::optional<std::filesystem::path>& path() const { return path_; }
  /// Starts at 1 and grows by one with every change of the document (apply, undo, redo, open,
  /// reset, a Save As that rewrites relative paths). Never reused within one session.
  std::uint64_t revision() const { return revision_; }

  /// Validates, applies and records an edit (History::apply). On error nothing changes and the
  /// message starts with the command's label.
  Status apply(project::Command command);
  /// Undo / redo one step; the stages it dirties (0 when there was nothing to undo / redo).
  project::StageMask undo();
  project::StageMask redo();
  bool can_undo() const { return history_.can_undo(); }
  bool can_redo() const { return history_.can_redo(); }
  /// "Move point 3 of stroke 2 (front view)"; "" when there is nothing to undo / redo.
  std::string undo_label() const { return history_.undo_label(); }
  std::string redo_label() const { return history_.redo_label(); }
  /// Ends coalescing of a drag (call on mouse release).
  void seal() { history_.seal(); }
  const project::History& history() const { return history_; }

  /// True when the document differs from its file (or, untitled, from the empty document it
  /// started as; a recovered autosave is modified until saved).
  bool is_modified() const { return forced_modified_ || !history_.is_clean(); }

  /// Replaces the session with a project file (read without checking that its photos exist:
  /// missing files are reported by the pipeline, so a project whose photos moved still opens).
  /// The history is cleared. On error the session is unchanged and the message names the file.
  /// Warnings of the load (a newer minor version, a migration) are kept in warnings().
  Status open(const std::filesystem::path& path);
  /// A new untitled empty document (history cleared).
  void new_document();
  /// Replaces the document (the autosave recovery): history cleared, `path` becomes the file
  /// Save writes, `modified` forces is_modified() until the next successful save.
  void reset(project::Document doc, std::optional<std::filesystem::path> path, bool modified);

  /// Writes the document to path() (project::save_project: atomic, previous file kept as
  /// "<file>.bak") and marks it unmodified. Untitled: a BadInput error asking for Save As.
  /// On failure the document, the modified flag and the old file are unchanged.
  Status save();
  /// Writes to `path` and makes it (made absolute) the session's file. Saving into another
  /// folder rewrites the document's relative paths (photos, head mesh, maps) so they still
  /// name the same files; when that changes any path the undo history is cleared, because its
  /// steps hold the old relative paths. On failure nothing changes (document, path, history, modified flag).
  Status save_as(const std::filesystem::path& path);

  /// "long_straight.coif*" (the file name, "*" when modified), "Untitled*" while untitled.
  std::string title() const;

  /// The union of the stages dirtied since the last call (edits, undo, redo, open: all stages),
  /// and resets it to 0: the pipeline takes the document together with this mask.
  project::StageMask take_dirty();
  /// The same union, without resetting it.
  project::StageMask pending_dirty() const { return dirty_; }

  /// Warnings of the last open() (empty when the file was clean).
  const std::vector<project::Problem>& warnings() const { return warnings_; }

 private:
  void changed(project::StageMask dirty);

  project::Document doc_;
  project::History history_;
  std::optional<std::filesystem::path> path_;
  std::uint64_t revision_ = 1;
  project::StageMask dirty_ = project::kAllStages;
  bool forced_modified_ = false;
  std::vector<project::Problem> warnings_;
};

}  // namespace coif::session
