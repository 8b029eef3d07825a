#pragma once
// Undo/redo of document edits (commands.h). Each step keeps copies of the parts of the document
// the command touched, before and after (one stroke for stroke edits, otherwise the section:
// views, surfaces, ...), so undo and redo restore them exactly and never fail, whatever the
// command did to indices elsewhere.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "coif/core/result.h"
#include "coif/project/commands.h"
#include "coif/project/dirty.h"
#include "coif/project/document.h"

namespace coif::project {

namespace detail {
/// The parts of a document one command may change; only the touched ones are set.
struct Snapshot {
  int view = -1;    ///< with `stroke`: the single stroke views[view].strokes[stroke]
  int stroke = -1;
  std::optional<Stroke> one_stroke;
  std::optional<std::vector<View>> views;
  std::optional<std::vector<Surface>> surfaces;
  std::optional<std::vector<Template>> templates;
  std::optional<Head> head;
  std::optional<Volume> volume;
  std::optional<Parameters> parameters;
  std::optional<Seeds> seeds;
  std::optional<std::vector<StylingStep>> styling;
  std::optional<std::string> name;
  std::optional<std::vector<Tie>> ties;
};
}  // namespace detail

class History {
 public:
  /// Keeps at most `max_steps` undo steps (the oldest are forgotten), at least 1.
  explicit History(std::size_t max_steps = 500);

  /// Validates and applies `command` to `doc` and records it. On error (bad index, a value the
  /// file format would refuse) `doc` and the history are unchanged; the message starts with the
  /// command's label. Merges into the previous step when both have the same merge_key and no
  /// seal(), undo or mark_clean() came between. Drops the redo steps.
  Status apply(Document& doc, Command command);

  /// Restores the document before the last step; returns the stages it dirties (0 when there
  /// was nothing to undo, or for a rename). `doc` must be the document the steps were applied to.
  StageMask undo(Document& doc);
  /// Re-applies the step undone last; returns the stages it dirties (0 when nothing to redo).
  StageMask redo(Document& doc);

  bool can_undo() const { return cursor_ > 0; }
  bool can_redo() const { return cursor_ < steps_.size(); }
  /// Labels for "Undo <label>" / "Redo <label>", "" when there is none.
  std::string undo_label() const;
  std::string redo_label() const;
  std::size_t undo_count() const { return cursor_; }
  std::size_t redo_count() const { return steps_.size() - cursor_; }

  /// Ends coalescing: the next command starts a new step (the GUI calls it on mouse release).
  void seal() { sealed_ = true; }

  /// The document as it is now is the saved one.
  void mark_clean();
  /// True when the document equals the one last marked clean, by undo/redo position (no
  /// unsaved changes). A fresh History is clean.
  bool is_clean() const { return clean_ && *clean_ == cursor_; }

  /// Forgets every step (after loading another document); the history becomes clean.
  void clear();

  std::size_t max_steps() const { return max_steps_; }

 private:
  struct Step {
    Command command;
    std::string label;
    std::string merge_key;
    StageMask dirty = 0;
    detail::Snapshot before;
    detail::Snapshot after;
  };
  std::vector<Step> steps_;
  std::size_t cursor_ = 0;              ///< steps_[0, cursor_) are applied
  std::optional<std::size_t> clean_{0};  ///< cursor_ of the saved state; nullopt = unreachable
  std::size_t max_steps_;
  bool sealed_ = true;
};

}  // namespace coif::project
