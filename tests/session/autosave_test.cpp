#include "coif/session/autosave.h"

#include <memory>

#include <gtest/gtest.h>

#include "coif/project/project_io.h"
#include "session/session_test_util.h"

namespace coif::session {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using test::TempDir;

AutosaveOptions options_in(const fs::path& dir, std::chrono::seconds interval = 120s) {
  AutosaveOptions o;
  o.interval = interval;
  o.untitled_dir = dir / "state";
  return o;
}

// A saved project and a session on it.
struct Saved {
  fs::path path;
  EditSession session;
};
Saved saved_project(const fs::path& dir) {
  project::Document doc = test::one_stroke_document();
  doc.base_dir = dir;
  const fs::path path = dir / "hair.coif";
  EXPECT_TRUE(project::save_project(doc, path));
  EditSession s;
  EXPECT_TRUE(s.open(path));
  return {path, std::move(s)};
}

void set_mtime(const fs::path& p, fs::file_time_type t) { fs::last_write_time(p, t); }

TEST(AutosavePath, NextToTheProjectOrInTheStateFolder) {
  AutosaveOptions o;
  o.untitled_dir = "/tmp/x/coif";
  EXPECT_EQ(*autosave_path(fs::path("/p/q/long_straight.coif"), o),
            fs::path("/p/q/long_straight.autosave.coif"));
  EXPECT_EQ(*autosave_path(fs::path("/p/q/noext"), o), fs::path("/p/q/noext.autosave.coif"));
  EXPECT_EQ(*autosave_path(std::nullopt, o), fs::path("/tmp/x/coif/untitled.autosave.coif"));
}

TEST(AutosavePath, UntitledFollowsXdgStateHomeThenHome) {
  const char* old_xdg = std::getenv("XDG_STATE_HOME");
  const char* old_home = std::getenv("HOME");
  const std::string saved_xdg = old_xdg ? old_xdg : "", saved_home = old_home ? old_home : "";
  ::setenv("XDG_STATE_HOME", "/somewhere/state", 1);
  ::setenv("HOME", "/home/artist", 1);
  EXPECT_EQ(*autosave_path(std::nullopt), fs::path("/somewhere/state/coif/untitled.autosave.coif"));
  ::setenv("XDG_STATE_HOME", "relative/is/ignored", 1);
  EXPECT_EQ(*autosave_path(std::nullopt),
            fs::path("/home/artist/.local/state/coif/untitled.autosave.coif"));
  ::unsetenv("XDG_STATE_HOME");
  ::unsetenv("HOME");
  EXPECT_FALSE(autosave_path(std::nullopt));
  if (old_xdg) ::setenv("XDG_STATE_HOME", saved_xdg.c_str(), 1); else ::unsetenv("XDG_STATE_HOME");
  if (old_home) ::setenv("HOME", saved_home.c_str(), 1);
}

TEST(Autosave, WritesOneIntervalAfterTheFirstUnsavedChange) {
  TempDir dir("timing");
  auto [path, s] = saved_project(dir.path);
  const std::string project_bytes = test::read_file(path);
  Autosave a(options_in(dir.path, 120s));
  const auto as = *autosave_path(path);
  const WallClock::time_point t0{};

  // Unmodified: never writes, however long.
  EXPECT_FALSE(*a.tick(s, t0));
  EXPECT_FALSE(*a.tick(s, t0 + 1000s));
  EXPECT_FALSE(fs::exists(as));

  ASSERT_TRUE(s.apply(project::SetName{"one"}));
  EXPECT_FALSE(*a.tick(s, t0 + 1000s));  // first sight of the change starts the clock
  EXPECT_FALSE(*a.tick(s, t0 + 1119s));
  ASSERT_TRUE(s.apply(project::SetName{"two"}));  // more changes do not restart it
  EXPECT_FALSE(*a.tick(s, t0 + 1119s));
  EXPECT_TRUE(*a.tick(s, t0 + 1120s));
  ASSERT_TRUE(fs::exists(as));
  EXPECT_EQ(read_autosave(as)->name, "two");
  EXPECT_EQ(test::read_file(path), project_bytes);  // never the real project

  // Nothing new: no write, even much later.
  EXPECT_FALSE(*a.tick(s, t0 + 5000s));
  ASSERT_TRUE(s.apply(project::SetName{"three"}));
  EXPECT_FALSE(*a.tick(s, t0 + 5000s));
  EXPECT_FALSE(*a.tick(s, t0 + 5100s));
  EXPECT_TRUE(*a.tick(s, t0 + 5120s));
  EXPECT_EQ(read_autosave(as)->name, "three");
  EXPECT_EQ(test::read_file(path), project_bytes);
}

TEST(Autosave, SavingOrUndoingToTheSavedStateDeletesIt) {
  TempDir dir("delete");
  auto [path, s] = saved_project(dir.path);
  Autosave a(options_in(dir.path, 10s));
  const auto as = *autosave_path(path);
  const WallClock::time_point t0{};
  ASSERT_TRUE(s.apply(project::SetName{"one"}));
  EXPECT_FALSE(*a.tick(s, t0));
  ASSERT_TRUE(*a.tick(s, t0 + 10s));
  ASSERT_TRUE(fs::exists(as));
  s.undo();  // back to the saved document
  EXPECT_FALSE(*a.tick(s, t0 + 11s));
  EXPECT_FALSE(fs::exists(as));

  s.redo();
  EXPECT_FALSE(*a.tick(s, t0 + 20s));
  ASSERT_TRUE(*a.tick(s, t0 + 30s));
  ASSERT_TRUE(fs::exists(as));
  ASSERT_TRUE(s.save());
  a.discard(s);
  EXPECT_FALSE(fs::exists(as));
}

TEST(Autosave, UntitledGoesToTheStateFolderAndMovesOnSaveAs) {
  TempDir dir("untitled");
  EditSession s(test::one_stroke_document());
  ASSERT_TRUE(s.apply(project::SetName{"draft"}));
  Autosave a(options_in(dir.path, 1s));
  const WallClock::time_point t0{};
  EXPECT_FALSE(*a.tick(s, t0));
  ASSERT_TRUE(*a.tick(s, t0 + 1s));
  const fs::path untitled = *autosave_path(std::nullopt, options_in(dir.path), a.instance());
  EXPECT_EQ(untitled.parent_path(), dir.path / "state");
  ASSERT_TRUE(fs::exists(untitled));
  ASSERT_TRUE(fs::exists(untitled.string() + ".lock"));

  ASSERT_TRUE(s.save_as(dir.path / "named.coif"));
  a.discard(s);
  EXPECT_FALSE(fs::exists(untitled));
  EXPECT_FALSE(fs::exists(untitled.string() + ".lock"));
  EXPECT_FALSE(fs::exists(dir.path / "named.autosave.coif"));
}

TEST(Autosave, RefusesToWriteOverTheProject) {
  TempDir dir("refuse");
  const fs::path p = dir.path / "p.coif";
  EXPECT_TRUE(project::save_project(test::one_stroke_document(), p));
  const std::string bytes = test::read_file(p);
  EXPECT_FALSE(write_autosave(test::one_stroke_document(), p, p));
  EXPECT_EQ(test::read_file(p), bytes);
}

TEST(Recovery, OfferedOnlyWhenNewerAndDifferent) {
  TempDir dir("recovery_offer");
  auto [path, s] = saved_project(dir.path);
  const auto o = options_in(dir.path);
  const auto as = *autosave_path(path, o);
  EXPECT_FALSE(find_recovery(path, o));  // no autosave

  // Same content as the project, newer: not offered.
  ASSERT_TRUE(write_autosave(s.document(), path, as));
  set_mtime(path, fs::last_write_time(as) - 10s);
  EXPECT_FALSE(find_recovery(path, o));

  // Different content, but older than the project (the project was saved after): not offered.
  ASSERT_TRUE(s.apply(project::SetName{"crash work"}));
  ASSERT_TRUE(write_autosave(s.document(), path, as));
  set_mtime(path, fs::last_write_time(as) + 10s);
  EXPECT_FALSE(find_recovery(path, o));

  // Different and newer: offered, with its time.
  set_mtime(path, fs::last_write_time(as) - 10s);
  const auto r = find_recovery(path, o);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->autosave, as);
  ASSERT_TRUE(r->project);
  EXPECT_EQ(*r->project, path);
  const auto expected = std::chrono::file_clock::to_sys(fs::last_write_time(as));
  EXPECT_LT(std::chrono::abs(r->saved_at - expected), 1s);

  // The project file gone: offered whatever the times.
  fs::remove(path);
  EXPECT_TRUE(find_recovery(path, o));
}

TEST(Recovery, CorruptAutosaveIsIgnoredAndCorruptProjectOffersIt) {
  TempDir dir("recovery_corrupt");
  auto [path, s] = saved_project(dir.path);
  const auto o = options_in(dir.path);
  const auto as = *autosave_path(path, o);
  test::write_file(as, "{ not json");
  EXPECT_FALSE(find_recovery(path, o));

  ASSERT_TRUE(s.apply(project::SetName{"x"}));
  ASSERT_TRUE(write_autosave(s.document(), path, as));
  test::write_file(path, "{ truncated by a crash");
  set_mtime(path, fs::last_write_time(as) - 10s);
  EXPECT_TRUE(find_recovery(path, o));
}

TEST(Recovery, RecoverKeepsTheRealPathAndIsModified) {
  TempDir dir("recover");
  auto [path, s] = saved_project(dir.path);
  const std::string project_bytes = test::read_file(path);
  const auto o = options_in(dir.path, 1s);
  {
    Autosave a(o);
    ASSERT_TRUE(s.apply(project::SetName{"lost work"}));
    EXPECT_FALSE(*a.tick(s, WallClock::time_point{}));
    ASSERT_TRUE(*a.tick(s, WallClock::time_point{} + 1s));
  }  // "crash": no discard
  set_mtime(path, fs::last_write_time(*autosave_path(path, o)) - 5s);

  EditSession next;
  ASSERT_TRUE(next.open(path));
  const auto r = find_recovery(path, o);
  ASSERT_TRUE(r);
  Autosave a(o);
  ASSERT_TRUE(a.recover(next, *r));
  EXPECT_EQ(next.document().name, "lost work");
  EXPECT_TRUE(next.is_modified());
  ASSERT_TRUE(next.path());
  EXPECT_EQ(*next.path(), path);
  EXPECT_EQ(next.document().base_dir, dir.path);
  EXPECT_TRUE(next.document().extras.empty());  // the autosave record is not part of it
  EXPECT_EQ(next.title(), "hair.coif*");
  EXPECT_EQ(test::read_file(path), project_bytes);

  // Ctrl+S writes the real project; then the autosave goes away.
  ASSERT_TRUE(next.save());
  auto saved = project::load_project(path, {false, nullptr});
  ASSERT_TRUE(saved) << saved.error().message;
  EXPECT_EQ(saved->name, "lost work");
  a.discard(next);
  EXPECT_FALSE(fs::exists(r->autosave));
  EXPECT_FALSE(find_recovery(path, o));
}

// Two untitled windows (two Autosave instances; flock locks conflict inside one process too)
// keep their own autosaves; a window's autosave is offered only once that window is gone, to
// one window at a time, the newest first; declining deletes it with its lock file.
TEST(Recovery, UntitledAutosavesBelongToTheirWindow) {
  TempDir dir("two_windows");
  const auto o = options_in(dir.path, 1s);
  const WallClock::time_point t0{};
  EditSession first(test::one_stroke_document()), second(test::one_stroke_document());
  ASSERT_TRUE(first.apply(project::SetName{"first"}));
  ASSERT_TRUE(second.apply(project::SetName{"second"}));
  auto a = std::make_unique<Autosave>(o);
  auto b = std::make_unique<Autosave>(o);
  EXPECT_NE(a->instance(), b->instance());
  for (Autosave* w : {a.get(), b.get()}) {
    EditSession& s = w == a.get() ? first : second;
    EXPECT_FALSE(*w->tick(s, t0));
    ASSERT_TRUE(*w->tick(s, t0 + 1s));
  }
  const fs::path fa = *a->written(), fb = *b->written();
  ASSERT_NE(fa, fb);
  EXPECT_EQ(read_autosave(fa)->name, "first");
  EXPECT_EQ(read_autosave(fb)->name, "second");
  EXPECT_FALSE(find_recovery(std::nullopt, o)) << "both windows are open";

  // The first window crashes (its object goes without discard), then the second one: the
  // newest orphan is offered first, and while that offer is open nobody else gets it.
  set_mtime(fa, fs::file_time_type::clock::now() - 10s);
  a.reset();
  auto offer = find_recovery(std::nullopt, o);
  ASSERT_TRUE(offer);
  EXPECT_EQ(offer->autosave, fa);
  b.reset();
  offer = find_recovery(std::nullopt, o);
  ASSERT_TRUE(offer);
  EXPECT_EQ(offer->autosave, fb) << "the newer orphan first";
  const auto other = find_recovery(std::nullopt, o);
  ASSERT_TRUE(other);
  EXPECT_EQ(other->autosave, fa) << "the offered one is held by its offer";

  // Declining deletes the file and its lock; recovering adopts the file until Save As.
  discard_recovery(*offer);
  EXPECT_FALSE(fs::exists(fb));
  EXPECT_FALSE(fs::exists(fb.string() + ".lock"));
  EditSession recovered;
  Autosave c(o);
  ASSERT_TRUE(c.recover(recovered, *other));
  EXPECT_EQ(recovered.document().name, "first");
  EXPECT_FALSE(find_recovery(std::nullopt, o)) << "adopted by a live window";
  ASSERT_TRUE(recovered.apply(project::SetName{"first, recovered"}));
  EXPECT_FALSE(*c.tick(recovered, t0));
  ASSERT_TRUE(*c.tick(recovered, t0 + 1s));
  EXPECT_FALSE(fs::exists(fa)) << "its own autosave replaces the adopted one";
  EXPECT_FALSE(fs::exists(fa.string() + ".lock"));
  ASSERT_TRUE(recovered.save_as(dir.path / "kept.coif"));
  c.discard(recovered);
  EXPECT_FALSE(fs::exists(*autosave_path(std::nullopt, o, c.instance())));
}

// Autosaves written before instances ("untitled.autosave.coif") are still offered.
TEST(Recovery, TheUntitledAutosaveOfEarlierBuildsIsOffered) {
  TempDir dir("legacy");
  const auto o = options_in(dir.path, 1s);
  const fs::path legacy = *autosave_path(std::nullopt, o);
  EXPECT_EQ(legacy.filename(), "untitled.autosave.coif");
  project::Document doc = test::one_stroke_document();
  doc.name = "older";
  fs::create_directories(legacy.parent_path());
  ASSERT_TRUE(write_autosave(doc, std::nullopt, legacy));
  const auto offer = find_recovery(std::nullopt, o);
  ASSERT_TRUE(offer);
  EXPECT_EQ(offer->autosave, legacy);
  discard_recovery(*offer);
  EXPECT_FALSE(fs::exists(legacy));
  EXPECT_FALSE(find_recovery(std::nullopt, o));

  // A lock file left without its autosave is cleaned up by the next search, unless held.
  const fs::path stray = legacy.parent_path() / "untitled-1-1.autosave.coif.lock";
  test::write_file(stray, "");
  Autosave live(o);
  EditSession s(test::one_stroke_document());
  ASSERT_TRUE(s.apply(project::SetName{"live"}));
  ASSERT_TRUE(live.write_now(s));
  EXPECT_FALSE(find_recovery(std::nullopt, o));
  EXPECT_FALSE(fs::exists(stray));
  EXPECT_TRUE(fs::exists(*live.written()));
  EXPECT_TRUE(fs::exists(live.written()->string() + ".lock")) << "a live window's lock stays";
}

// An untitled document's relative photo paths are relative to its base_dir, not to the state
// folder the autosave lives in: recovery must put base_dir back so they resolve to the same file.
TEST(Recovery, UntitledKeepsItsBaseDir) {
  TempDir dir("recover_untitled");
  const fs::path photos = dir.path / "photos";
  fs::create_directories(photos);
  test::write_file(photos / "front.png", "not really a png");
  project::Document doc = test::one_stroke_document();
  doc.base_dir = photos;  // e.g. the folder the first photo was picked from
  EditSession s(doc);
  ASSERT_TRUE(s.apply(project::SetName{"untitled work"}));
  const auto o = options_in(dir.path, 1s);
  {
    Autosave a(o);
    EXPECT_FALSE(*a.tick(s, WallClock::time_point{}));
    ASSERT_TRUE(*a.tick(s, WallClock::time_point{} + 1s));
  }
  const auto r = find_recovery(std::nullopt, o);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->project);
  EditSession next;
  Autosave a(o);
  ASSERT_TRUE(a.recover(next, *r));
  EXPECT_FALSE(next.path());
  EXPECT_TRUE(next.is_modified());
  EXPECT_EQ(next.document().name, "untitled work");
  const fs::path resolved = project::resolve_path(next.document(), next.document().views[0].photo);
  EXPECT_TRUE(fs::exists(resolved)) << resolved;
  EXPECT_EQ(fs::canonical(resolved), fs::canonical(photos / "front.png"));

  // Save As somewhere else rebases the photo path; the untitled autosave is deleted.
  fs::create_directories(dir.path / "projects");
  ASSERT_TRUE(next.save_as(dir.path / "projects" / "p.coif"));
  a.discard(next);
  EXPECT_FALSE(fs::exists(r->autosave));
  EXPECT_EQ(next.document().views[0].photo, "../photos/front.png");
}

}  // namespace
}  // namespace coif::session
