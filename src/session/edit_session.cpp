#include "coif/session/edit_session.h"

#include <utility>

#include "coif/project/project_io.h"

namespace coif::session {

namespace fs = std::filesystem;
using project::StageMask;

EditSession::EditSession() = default;

EditSession::EditSession(project::Document doc, std::optional<fs::path> path)
    : doc_(std::move(doc)), path_(std::move(path)) {}

void EditSession::changed(StageMask dirty) {
  ++revision_;
  dirty_ |= dirty;
}

Status EditSession::apply(project::Command command) {
  const StageMask dirty = project::dirty_stages(command);
  COIF_TRY(history_.apply(doc_, std::move(command)));
  changed(dirty);
  return {};
}

StageMask EditSession::undo() {
  if (!history_.can_undo()) return 0;
  const StageMask dirty = history_.undo(doc_);
  // A rename dirties no stage but is still a change of the document (title, autosave).
  changed(dirty);
  return dirty;
}

StageMask EditSession::redo() {
  if (!history_.can_redo()) return 0;
  const StageMask dirty = history_.redo(doc_);
  changed(dirty);
  return dirty;
}

Status EditSession::open(const fs::path& path) {
  project::LoadOptions options;
  options.check_files = false;
  std::vector<project::Problem> warnings;
  options.r_warnings = &warnings;
  auto doc = project::load_project(path, options);
  if (!doc) return doc.error();  // load_project's messages start with the file name
  reset(std::move(*doc), path, false);
  warnings_ = std::move(warnings);
  return {};
}

void EditSession::new_document() {
  // A named document: GCC 12 warns of an uninitialised std::map for a moved temporary.
  project::Document empty;
  reset(std::move(empty), std::nullopt, false);
}

void EditSession::reset(project::Document doc, std::optional<fs::path> path, bool modified) {
  doc_ = std::move(doc);
  path_ = std::move(path);
  history_.clear();
  forced_modified_ = modified;
  warnings_.clear();
  changed(project::kAllStages);
}

Status EditSession::save() {
  if (!path_)
    return bad_input("this project has no file yet: use Save As to choose where to save it");
  COIF_TRY(project::save_project(doc_, *path_));
  history_.mark_clean();
  forced_modified_ = false;
  return {};
}

Status EditSession::save_as(const fs::path& path) {
  std::error_code ec;
  const fs::path target = fs::absolute(path, ec);
  if (ec) return io_error(path.string() + ": cannot resolve the path: " + ec.message());
  const fs::path new_base = target.parent_path();
  const fs::path old_base =
      fs::absolute(doc_.base_dir.empty() ? fs::current_path(ec) : doc_.base_dir, ec);

  // Rebase a copy first: on a failed write nothing may change.
  const bool moved = old_base.lexically_normal() != new_base.lexically_normal();
  project::Document rebased = doc_;
  if (moved) project::rebase_paths(rebased, new_base);
  const bool paths_changed = !(rebased == doc_);  // compares the saved content, not base_dir
  COIF_TRY(project::save_project(rebased, target));

  doc_ = std::move(rebased);
  if (paths_changed) history_.clear();  // its snapshots hold paths relative to the old folder
  // The same files as before, found from elsewhere: no stage output changes, but the worker
  // needs the new document (the pipeline resolves paths against base_dir).
  if (moved) changed(0);
  path_ = target;
  history_.mark_clean();
  forced_modified_ = false;
  return {};
}

std::string EditSession::title() const {
  std::string t = path_ ? path_->filename().string() : std::string("Untitled");
  if (is_modified()) t += '*';
  return t;
}

StageMask EditSession::take_dirty() { return std::exchange(dirty_, 0); }

}  // namespace coif::session
