// Saves that survive a kill (issue #16): a forked child saves the project, writes its autosave
// and exports .glb and .hair in a loop; the parent kills it with SIGKILL at a random moment
// (seeded), 200 times, and after every kill checks that each file is whole and loads, that the
// project holds the last completed save or the one in flight (never an older one: the child
// reports each completed save through a pipe), that NAME.coif.bak is the previous save or the
// same one, and that the next start offers the autosave exactly when the write order says it is
// the newest work (recovery scan, session/autosave.h).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <thread>

#include "coif/growth/strands.h"
#include "coif/io/cy_hair.h"
#include "coif/io/gltf.h"
#include "coif/project/project_io.h"
#include "coif/session/autosave.h"
#include "coif/session/export.h"
#include "support/temp_dir.h"

namespace coif {
namespace {

namespace fs = std::filesystem;

// Revision r is written as: the project "rev r", its autosave "rev r autosave" (a later edit,
// not saved), then out.glb and out.hair with 200 + r strands. Big enough (about 150 kB of
// JSON, 100 kB of strands) that a kill often lands inside a write.
project::Document document(int rev, bool autosave) {
  project::Document doc;
  doc.name = "rev " + std::to_string(rev) + (autosave ? " autosave" : "");
  project::View v;
  v.photo = "front.png";
  for (int s = 0; s < 40; ++s) {
    project::Stroke st;
    for (int p = 0; p < 100; ++p) st.points.push_back({10.0 + p + rev % 7, 5.0 * s + 0.25 * p});
    v.strokes.push_back(std::move(st));
  }
  doc.views.push_back(std::move(v));
  return doc;
}

Strands strands(int rev) {
  Strands s;
  const int n = 200 + rev;
  for (int i = 0; i < n; ++i) {
    std::vector<glm::vec3> p;
    std::vector<float> r;
    for (int k = 0; k < 16; ++k) {
      p.push_back({0.1f * static_cast<float>(i % 20), 10.0f - k, 0.1f * static_cast<float>(i / 20)});
      r.push_back(0.004f);
    }
    s.add_strand(p, r);
  }
  return s;
}

/// What the parent reads back: the revision a file holds, or nullopt (and a test failure) when
/// it does not load.
int rev_of_name(const std::string& name) {
  int rev = -1;
  std::sscanf(name.c_str(), "rev %d", &rev);
  return rev;
}

struct Files {
  fs::path project, autosave, glb, hair;
};

/// One revision's writes, in the app's order; reports `rev` on `fd` after each completed step
/// ("P" project saved, "A" autosaved, "E" exported): the parent's lower bound after a kill.
bool write_revision(const Files& f, int rev, int fd) {
  auto report = [&](char what) {
    char line[32];
    const int n = std::snprintf(line, sizeof line, "%c%d\n", what, rev);
    return fd < 0 || ::write(fd, line, static_cast<std::size_t>(n)) == n;
  };
  if (!project::save_project(document(rev, false), f.project) || !report('P')) return false;
  if (!session::write_autosave(document(rev, true), f.project, f.autosave) || !report('A'))
    return false;
  const Strands s = strands(rev);
  if (!session::export_hair(s, f.glb) || !session::export_hair(s, f.hair) || !report('E'))
    return false;
  return true;
}

TEST(KillSave, EveryFileSurvivesSigkillAnywhere) {
  test::TempDir dir;
  const Files f{dir.path() / "hair.coif", dir.path() / "hair.autosave.coif",
                dir.path() / "out.glb", dir.path() / "out.hair"};
  ASSERT_EQ(session::autosave_path(f.project).value(), f.autosave);

  // Revision 0 written whole, and one revision's duration measured so the kills spread over it.
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(write_revision(f, 0, -1));
  const double rev_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::mt19937_64 rng(20261217);  // fixed seed: the same kill moments every run
  std::uniform_real_distribution<double> when(0.0, 1.5 * rev_seconds);
  int last_project = 0, last_autosave = 0, last_export = 0;  // completed, as reported
  int seen_glb = 0, seen_hair = 0;  // what the last check found
  int kills_mid_write = 0, kills_checked = 0;
  constexpr int kKills = 200;
  for (int kill = 0; kill < kKills; ++kill) {
    int fds[2];
    ASSERT_EQ(::pipe2(fds, O_CLOEXEC), 0);
    const int start = last_project + 1;
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(fds[0]);
      for (int rev = start;; ++rev)
        if (!write_revision(f, rev, fds[1])) ::_exit(3);
    }
    ::close(fds[1]);
    std::this_thread::sleep_for(std::chrono::duration<double>(when(rng)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the child stopped by itself (status " << status
                                     << "): a write failed";
    std::string reported;
    char buf[4096];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) reported.append(buf, static_cast<std::size_t>(n));
    ::close(fds[0]);
    // A kill inside an atomic write leaves its temporary file (a name that is none of ours);
    // count those kills, then clear them as a user's next save would not (they are inert).
    bool left_temp = false;
    for (const auto& e : fs::directory_iterator(dir.path()))
      if (e.path().extension() == ".tmp" || e.path().filename().string().find(".tmp") != std::string::npos) {
        left_temp = true;
        fs::remove(e.path());
      }
    kills_mid_write += left_temp ? 1 : 0;
    for (std::size_t pos = 0; pos < reported.size();) {
      const std::size_t end = reported.find('\n', pos);
      if (end == std::string::npos) break;  // a line cut by the kill
      const int rev = std::stoi(reported.substr(pos + 1, end - pos - 1));
      (reported[pos] == 'P' ? last_project : reported[pos] == 'A' ? last_autosave : last_export) = rev;
      pos = end + 1;
    }
    SCOPED_TRACE("kill " + std::to_string(kill) + ": completed project " +
                 std::to_string(last_project) + ", autosave " + std::to_string(last_autosave) +
                 ", export " + std::to_string(last_export));

    // The project: whole, and the last completed save or the next one (finished, unreported).
    project::LoadOptions lo;
    lo.check_files = false;
    auto doc = project::load_project(f.project, lo);
    ASSERT_TRUE(doc) << doc.error().message;
    const int project_rev = rev_of_name(doc->name);
    ASSERT_TRUE(project_rev == last_project || project_rev == last_project + 1) << doc->name;
    EXPECT_EQ(*doc, document(project_rev, false)) << "the project's content is not its revision's";
    last_project = project_rev;

    // The backup: whole, the save before (or the same one, killed between backup and rename).
    const fs::path bak = f.project.string() + ".bak";
    if (fs::exists(bak)) {
      auto b = project::load_project(bak, lo);
      ASSERT_TRUE(b) << b.error().message;
      const int bak_rev = rev_of_name(b->name);
      EXPECT_TRUE(bak_rev == project_rev || bak_rev == project_rev - 1) << b->name;
    }

    // The autosave: whole; the next start offers it exactly when it was written after the
    // project's save (same revision), since each revision saves first and autosaves after.
    ASSERT_TRUE(fs::exists(f.autosave));
    auto a = session::read_autosave(f.autosave);
    ASSERT_TRUE(a) << a.error().message;
    const int autosave_rev = rev_of_name(a->name);
    // Its last completed write, or one finished unreported, which follows the project's save.
    ASSERT_TRUE(autosave_rev == last_autosave || autosave_rev == project_rev) << a->name;
    last_autosave = autosave_rev;
    const std::optional<session::Recovery> offer = session::find_recovery(f.project);
    if (autosave_rev == project_rev) {
      ASSERT_TRUE(offer.has_value()) << "the autosave after the last save is not offered";
      EXPECT_EQ(offer->autosave, f.autosave);
    } else {
      EXPECT_FALSE(offer.has_value()) << "an autosave older than the project is offered";
    }

    // The exports: whole, with one revision's strand count, never older than what was seen or
    // reported before, never newer than the autosave (a revision exports last, .glb then .hair;
    // a child killed between the two leaves them revisions apart, each whole).
    auto glb = io::read_gltf(f.glb);
    ASSERT_TRUE(glb) << glb.error().message;
    auto hair = io::read_cy_hair(f.hair);
    ASSERT_TRUE(hair) << hair.error().message;
    const int glb_rev = static_cast<int>(glb->strand_count()) - 200;
    const int hair_rev = static_cast<int>(hair->strand_count()) - 200;
    EXPECT_TRUE(glb_rev >= std::max(last_export, seen_glb) && glb_rev <= autosave_rev) << glb_rev;
    EXPECT_TRUE(hair_rev >= std::max(last_export, seen_hair) && hair_rev <= glb_rev) << hair_rev;
    EXPECT_EQ(glb->point_count(), 16u * glb->strand_count());
    EXPECT_EQ(hair->point_count(), 16u * hair->strand_count());
    seen_glb = glb_rev;
    seen_hair = hair_rev;
    ++kills_checked;
    if (HasFatalFailure() || HasNonfatalFailure()) break;  // one broken kill says enough
  }
  // The kills must really land inside writes, or the test proves nothing.
  EXPECT_GT(kills_mid_write, kKills / 20);
  std::printf("[ kill ] %d kills, %d inside an atomic write (its temporary file left), last "
              "revision %d, one revision %.1f ms\n",
              kills_checked, kills_mid_write, last_project, 1e3 * rev_seconds);
  EXPECT_EQ(kills_checked, kKills);
}

}  // namespace
}  // namespace coif
