#include "coif/session/autosave.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "coif/core/atomic_write.h"
#include "coif/core/log.h"
#include "coif/project/project_io.h"
#include "file_lock.h"

namespace coif::session {

namespace fs = std::filesystem;

namespace {

fs::path absolute_or_same(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  return ec ? p : a.lexically_normal();
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool eq = fs::equivalent(a, b, ec);
    if (!ec) return eq;
  }
  return absolute_or_same(a) == absolute_or_same(b);
}

Result<std::string> read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return not_found(fmt::format("{}: cannot open the file", path.string()));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return io_error(fmt::format("{}: cannot read the file", path.string()));
  return ss.str();
}

Status write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return io_error(fmt::format("{}: cannot create the file", path.string()));
  out.write(text.data(), std::streamsize(text.size()));
  out.flush();
  if (!out) return io_error(fmt::format("{}: cannot write the file (disk full?)", path.string()));
  return {};
}

WallClock::time_point to_wall(fs::file_time_type t) {
  return std::chrono::time_point_cast<WallClock::duration>(std::chrono::file_clock::to_sys(t));
}

void remove_quietly(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
  if (ec) log::warning("{}: cannot delete the autosave: {}", p.string(), ec.message());
}

fs::path lock_path(const fs::path& autosave) { return fs::path(autosave.string() + ".lock"); }

constexpr std::string_view kUntitledPrefix = "untitled", kAutosaveSuffix = ".autosave.coif";

// "untitled.autosave.coif" (before instances) or "untitled-<instance>.autosave.coif".
bool is_untitled_autosave(const std::string& name) {
  if (name.size() <= kAutosaveSuffix.size() ||
      name.compare(name.size() - kAutosaveSuffix.size(), kAutosaveSuffix.size(), kAutosaveSuffix) != 0 ||
      name.rfind(kUntitledPrefix, 0) != 0)
    return false;
  const std::string middle = name.substr(kUntitledPrefix.size(),
                                         name.size() - kUntitledPrefix.size() - kAutosaveSuffix.size());
  return middle.empty() || (middle.size() > 1 && middle[0] == '-');
}

std::string next_instance() {
  static std::atomic<int> counter{0};
  return fmt::format("{}-{}", ::getpid(), ++counter);
}

// The newest untitled autosave whose writer is gone (its lock can be taken) and that reads.
std::optional<Recovery> find_untitled_recovery(const AutosaveOptions& options) {
  auto dir = untitled_autosave_dir(options);
  if (!dir) return std::nullopt;
  std::error_code ec;
  std::vector<std::pair<fs::file_time_type, fs::path>> found;
  std::vector<fs::path> stray_locks;
  for (fs::directory_iterator it(*dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code fe;
    if (!it->is_regular_file(fe)) continue;
    // An autosave, or the lock file lock_path() names for one.
    const fs::path& path = it->path();
    const bool is_lock = path.extension() == ".lock";
    const fs::path autosave = is_lock ? fs::path(path).replace_extension() : path;
    if (!is_untitled_autosave(autosave.filename().string())) continue;
    if (is_lock) {
      if (!fs::exists(autosave, fe)) stray_locks.push_back(path);
      continue;
    }
    const auto t = fs::last_write_time(path, fe);
    if (!fe) found.emplace_back(t, path);
  }
  // Lock files whose autosave is gone (deleted by hand, or a window that died between the two)
  // are removed once nobody holds them.
  for (const fs::path& l : stray_locks)
    if (auto held = detail::FileLock::try_acquire(l)) held->remove_file();
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [time, path] : found) {
    auto lock = detail::FileLock::try_acquire(lock_path(path));
    if (!lock) continue;  // its window is still open
    if (auto doc = read_autosave(path); !doc) {
      log::warning("ignoring an autosave that cannot be read: {}", doc.error().message);
      continue;
    }
    return Recovery{path, std::nullopt, to_wall(time), std::move(lock)};
  }
  return std::nullopt;
}

}  // namespace

Result<fs::path> untitled_autosave_dir(const AutosaveOptions& options) {
  if (options.untitled_dir) return *options.untitled_dir;
  // XDG Base Directory: a relative value is invalid and must be ignored.
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && fs::path(xdg).is_absolute())
    return fs::path(xdg) / "coif";
  if (const char* home = std::getenv("HOME"); home && fs::path(home).is_absolute())
    return fs::path(home) / ".local" / "state" / "coif";
  return not_found(
      "no folder for the autosave of an untitled project: neither XDG_STATE_HOME nor HOME is "
      "set to an absolute path; set one, or save the project to give it a folder");
}

Result<fs::path> autosave_path(const std::optional<fs::path>& project,
                               const AutosaveOptions& options, std::string_view instance) {
  if (!project) {
    auto dir = untitled_autosave_dir(options);
    if (!dir) return dir.error();
    if (instance.empty()) return *dir / fmt::format("{}{}", kUntitledPrefix, kAutosaveSuffix);
    return *dir / fmt::format("{}-{}{}", kUntitledPrefix, instance, kAutosaveSuffix);
  }
  // "hair.coif" -> "hair.autosave.coif"; a project without the extension keeps its whole name.
  fs::path name = project->filename();
  const std::string stem = name.extension() == project::kFileExtension ? name.stem().string()
                                                                       : name.string();
  return project->parent_path() / (stem + ".autosave.coif");
}

Status write_autosave(const project::Document& doc, const std::optional<fs::path>& project,
                      const fs::path& path) {
  if (project && same_file(*project, path))
    return internal_error(fmt::format(
        "{}: the autosave would overwrite the project itself; refusing", path.string()));
  std::error_code ec;
  if (path.has_parent_path()) {
    fs::create_directories(path.parent_path(), ec);
    if (ec)
      return io_error(fmt::format("{}: cannot create the folder for the autosave: {}",
                                  path.parent_path().string(), ec.message()));
  }
  project::Document copy = doc;
  const fs::path base =
      absolute_or_same(doc.base_dir.empty() ? fs::current_path(ec) : doc.base_dir);
  nlohmann::json record = {{"base_dir", base.generic_string()}, {"project", nullptr}};
  if (project) record["project"] = absolute_or_same(*project).generic_string();
  copy.extras[kAutosaveKey] = record.dump();
  const std::string text = project::to_json(copy);
  return write_file_atomically(path, [&](const fs::path& tmp) { return write_text(tmp, text); });
}

Result<project::Document> read_autosave(const fs::path& path) {
  auto text = read_text(path);
  if (!text) return text.error();
  auto doc = project::parse_project(*text, path.string(), path.parent_path());
  if (!doc) return doc.error();
  if (auto it = doc->extras.find(kAutosaveKey); it != doc->extras.end()) {
    const nlohmann::json record = nlohmann::json::parse(it->second, nullptr, false);
    if (record.is_object() && record.contains("base_dir") && record["base_dir"].is_string())
      doc->base_dir = fs::path(record["base_dir"].get<std::string>());
    doc->extras.erase(it);
  }
  return doc;
}

std::optional<Recovery> find_recovery(const std::optional<fs::path>& project,
                                      const AutosaveOptions& options) {
  if (!project) return find_untitled_recovery(options);
  auto where = autosave_path(project, options);
  if (!where) return std::nullopt;
  std::error_code ec;
  if (!fs::is_regular_file(*where, ec)) return std::nullopt;
  const auto saved = fs::last_write_time(*where, ec);
  if (ec) return std::nullopt;
  auto autosaved = read_autosave(*where);
  if (!autosaved) {
    log::warning("ignoring an autosave that cannot be read: {}", autosaved.error().message);
    return std::nullopt;
  }
  Recovery r{*where, project, to_wall(saved), nullptr};
  if (!fs::exists(*project, ec)) return r;  // nothing else holds this work
  const auto project_time = fs::last_write_time(*project, ec);
  if (ec) return r;
  if (saved <= project_time) return std::nullopt;  // the project was saved after the autosave
  project::LoadOptions lo;
  lo.check_files = false;
  auto current = project::load_project(*project, lo);
  // A project that no longer reads (a crash while saving?) makes the autosave all the more
  // worth offering.
  if (current && *current == *autosaved) return std::nullopt;
  return r;
}

void discard_recovery(const Recovery& recovery) {
  remove_quietly(recovery.autosave);
  if (recovery.hold) recovery.hold->remove_file();
}

Autosave::Autosave(AutosaveOptions options)
    : options_(std::move(options)), instance_(next_instance()) {
  if (options_.interval.count() <= 0) options_.interval = std::chrono::seconds(120);
}
Autosave::~Autosave() = default;
Autosave::Autosave(Autosave&&) noexcept = default;
Autosave& Autosave::operator=(Autosave&&) noexcept = default;

void Autosave::forget(const fs::path& path) {
  remove_quietly(path);
  if (lock_ && lock_->path() == lock_path(path)) {
    lock_->remove_file();
    lock_.reset();
  }
}

Status Autosave::write_now(const EditSession& session) {
  if (!session.is_modified()) return {};
  auto path = autosave_path(session.path(), options_, instance_);
  if (!path) return path.error();
  // An untitled autosave is locked before it first exists, so recovery in another window never
  // takes it for an orphan.
  std::shared_ptr<detail::FileLock> lock;
  if (!session.path() && !(lock_ && lock_->path() == lock_path(*path))) {
    std::error_code ec;
    fs::create_directories(path->parent_path(), ec);
    lock = detail::FileLock::try_acquire(lock_path(*path));
    if (!lock)
      return io_error(fmt::format("{}: cannot create or lock the autosave's lock file; check "
                                  "that the folder is writable", lock_path(*path).string()));
  }
  COIF_TRY(write_autosave(session.document(), session.path(), *path));
  // After Save As the session's autosave moved: the old one (often the untitled one) is stale.
  if (written_ && !same_file(*written_, *path)) forget(*written_);
  if (lock) lock_ = std::move(lock);
  written_ = *path;
  written_revision_ = session.revision();
  pending_since_.reset();
  return {};
}

Result<bool> Autosave::tick(const EditSession& session, WallClock::time_point now) {
  if (!session.is_modified()) {
    // Saved, or undone back to the saved state: an autosave of ours is now stale.
    pending_since_.reset();
    written_revision_.reset();
    if (written_) {
      forget(*written_);
      written_.reset();
    }
    return false;
  }
  if (written_revision_ == session.revision()) {
    pending_since_.reset();
    return false;
  }
  if (!pending_since_) pending_since_ = now;
  if (now - *pending_since_ < options_.interval) return false;
  if (auto s = write_now(session); !s) {
    pending_since_ = now;  // retry one interval later, not every frame
    return s.error();
  }
  return true;
}

Status Autosave::recover(EditSession& session, const Recovery& recovery) {
  auto doc = read_autosave(recovery.autosave);
  if (!doc) return doc.error();
  session.reset(std::move(*doc), recovery.project, true);
  written_ = recovery.autosave;
  lock_ = recovery.hold;
  written_revision_ = session.revision();
  pending_since_.reset();
  return {};
}

void Autosave::discard(const EditSession& session) {
  if (auto path = autosave_path(session.path(), options_, instance_)) forget(*path);
  if (written_) forget(*written_);
  written_.reset();
  written_revision_.reset();
  pending_since_.reset();
}

}  // namespace coif::session
