// save_project: atomic replacement, the .bak copy, and failures that leave the old file alone.
#include "coif/project/project_io.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace coif::project {
namespace {

using test::list_dir;
using test::read_file;

TEST(ProjectSave, NewFileHasNoBackupAndNoLeftovers) {
  test::TempDir dir;
  const Document d = test::sample_document();
  ASSERT_TRUE(save_project(d, dir / "a.coif"));
  EXPECT_EQ(read_file(dir / "a.coif"), to_json(d));
  EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"a.coif"}));
}

TEST(ProjectSave, SavingAgainKeepsThePreviousFileAsBak) {
  test::TempDir dir;
  Document d = test::sample_document();
  ASSERT_TRUE(save_project(d, dir / "a.coif"));
  const std::string first = read_file(dir / "a.coif");
  d.name = "second";
  ASSERT_TRUE(save_project(d, dir / "a.coif"));
  EXPECT_EQ(read_file(dir / "a.coif.bak"), first);
  EXPECT_EQ(read_file(dir / "a.coif"), to_json(d));
  d.name = "third";
  ASSERT_TRUE(save_project(d, dir / "a.coif"));
  EXPECT_NE(read_file(dir / "a.coif.bak").find("\"second\""), std::string::npos);
  EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"a.coif", "a.coif.bak"}));
}

TEST(ProjectSave, LoadSaveLoadIsStable) {
  test::TempDir dir;
  ASSERT_TRUE(save_project(test::sample_document(), dir / "a.coif"));
  LoadOptions o;
  o.check_files = false;
  auto first = load_project(dir / "a.coif", o);
  ASSERT_TRUE(first) << first.error().message;
  ASSERT_TRUE(save_project(*first, dir / "b.coif"));
  auto second = load_project(dir / "b.coif", o);
  ASSERT_TRUE(second) << second.error().message;
  EXPECT_TRUE(*first == *second);
  EXPECT_EQ(read_file(dir / "a.coif"), read_file(dir / "b.coif"));  // byte-identical
}

TEST(ProjectSave, MissingFolderFailsCleanly) {
  test::TempDir dir;
  auto s = save_project(test::sample_document(), dir / "no" / "such" / "a.coif");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().kind, ErrorKind::Io);
  EXPECT_NE(s.error().message.find("does not exist"), std::string::npos) << s.error().message;
  EXPECT_TRUE(list_dir(dir.path()).empty());
}

TEST(ProjectSave, TargetThatIsAFolderIsNotTouched) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "a.coif" / "inside");
  auto s = save_project(test::sample_document(), dir / "a.coif");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("not a file"), std::string::npos) << s.error().message;
  EXPECT_TRUE(std::filesystem::is_directory(dir / "a.coif" / "inside"));
  EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"a.coif"}));
}

TEST(ProjectSave, FailedSaveLeavesThePreviousFileIntact) {
  test::TempDir dir;
  Document d = test::sample_document();
  ASSERT_TRUE(save_project(d, dir / "a.coif"));
  const std::string before = read_file(dir / "a.coif");
  // A non-empty folder where the backup must go: the backup rename fails after the new
  // content was written to the temporary file.
  std::filesystem::create_directories(dir / "a.coif.bak" / "blocker");
  d.name = "changed";
  auto s = save_project(d, dir / "a.coif");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("a.coif.bak"), std::string::npos) << s.error().message;
  EXPECT_EQ(read_file(dir / "a.coif"), before);
  EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"a.coif", "a.coif.bak"}));
}

TEST(ProjectSave, SavingThroughALinkReplacesTheTarget) {
  test::TempDir dir;
  Document d = test::sample_document();
  ASSERT_TRUE(save_project(d, dir / "real.coif"));
  std::filesystem::create_symlink("real.coif", dir / "link.coif");
  d.name = "via link";
  ASSERT_TRUE(save_project(d, dir / "link.coif"));
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.coif"));
  EXPECT_EQ(read_file(dir / "real.coif"), to_json(d));
  EXPECT_TRUE(std::filesystem::exists(dir / "real.coif.bak"));
}

}  // namespace
}  // namespace coif::project
