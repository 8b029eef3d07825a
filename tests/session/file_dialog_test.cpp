#include "coif/session/file_dialog.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "session/session_test_util.h"

namespace coif::session {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(DialogArguments, ZenityOpenWithFiltersAndAFolderToStartIn) {
  TempDir dir("zenity_open");
  DialogRequest r;
  r.title = "Open project";
  r.start = dir.path;
  r.filters = {project_filter(), all_files_filter()};
  const auto a = dialog_arguments(DialogTool::Zenity, r);
  ASSERT_GE(a.size(), 2u);
  EXPECT_EQ(a[0], "zenity");
  EXPECT_EQ(a[1], "--file-selection");
  EXPECT_TRUE(contains(a, "--title=Open project"));
  EXPECT_TRUE(contains(a, "--filename=" + dir.path.string() + "/"));  // a folder: opened
  EXPECT_TRUE(contains(a, "--file-filter=Coif projects | *.coif"));
  EXPECT_TRUE(contains(a, "--file-filter=All files | *"));
  EXPECT_FALSE(contains(a, "--save"));
  // The filters keep their order (the first is the one selected).
  const auto first = std::find(a.begin(), a.end(), "--file-filter=Coif projects | *.coif");
  const auto second = std::find(a.begin(), a.end(), "--file-filter=All files | *");
  EXPECT_LT(first, second);
}

TEST(DialogArguments, ZenitySaveSuggestsTheFileAndConfirmsOverwrite) {
  DialogRequest r;
  r.mode = DialogMode::Save;
  r.title = "Export hair";
  r.start = "/no/such/dir/hair.glb";
  r.filters = {export_filter()};
  const auto a = dialog_arguments(DialogTool::Zenity, r);
  EXPECT_TRUE(contains(a, "--save"));
  EXPECT_TRUE(contains(a, "--confirm-overwrite"));
  EXPECT_TRUE(contains(a, "--filename=/no/such/dir/hair.glb"));  // not a folder: no '/'
  EXPECT_TRUE(contains(a, "--file-filter=Hair | *.glb *.gltf *.hair *.data *.usda"));
  r.confirm_overwrite = false;
  EXPECT_FALSE(contains(dialog_arguments(DialogTool::Zenity, r), "--confirm-overwrite"));
}

// Arguments go to posix_spawnp as a vector: characters a shell would interpret stay one
// argument, unchanged.
TEST(DialogArguments, SpecialCharactersStayInOneArgument) {
  DialogRequest r;
  r.title = "It's \"my\" $HOME; rm -rf `x`";
  r.start = "/tmp/a b/c'd/hair $1.coif";
  const auto z = dialog_arguments(DialogTool::Zenity, r);
  EXPECT_TRUE(contains(z, "--title=It's \"my\" $HOME; rm -rf `x`"));
  EXPECT_TRUE(contains(z, "--filename=/tmp/a b/c'd/hair $1.coif"));
  const auto k = dialog_arguments(DialogTool::KDialog, r);
  EXPECT_TRUE(contains(k, "It's \"my\" $HOME; rm -rf `x`"));
  EXPECT_TRUE(contains(k, "/tmp/a b/c'd/hair $1.coif"));
}

TEST(DialogArguments, KDialogModesAndFilterSyntax) {
  DialogRequest r;
  r.title = "Open photo";
  r.filters = {image_filter(), all_files_filter()};
  auto a = dialog_arguments(DialogTool::KDialog, r);
  ASSERT_GE(a.size(), 5u);
  EXPECT_EQ(a[0], "kdialog");
  EXPECT_EQ(a[1], "--title");
  EXPECT_EQ(a[2], "Open photo");
  EXPECT_EQ(a[3], "--getopenfilename");
  EXPECT_EQ(a[4], ".");  // no start given: the positional argument still comes before the filter
  EXPECT_EQ(a.back(), "*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp|Images\n*|All files");
  r.mode = DialogMode::Save;
  EXPECT_TRUE(contains(dialog_arguments(DialogTool::KDialog, r), "--getsavefilename"));
  r.mode = DialogMode::Folder;
  a = dialog_arguments(DialogTool::KDialog, r);
  EXPECT_TRUE(contains(a, "--getexistingdirectory"));
  EXPECT_EQ(a.back(), ".");  // folders take no filter
}

TEST(FindDialogTools, OnlyExecutableFilesOnThePathCountZenityFirst) {
  TempDir dir("find_tools");
  fs::create_directories(dir.path / "bin1");
  fs::create_directories(dir.path / "bin2");
  fs::create_directories(dir.path / "bin3" / "zenity");  // a folder named zenity: not a program
  test::write_file(dir.path / "bin1" / "kdialog", "#!/bin/sh\n");
  test::write_file(dir.path / "bin2" / "zenity", "#!/bin/sh\n");
  const std::string b1 = (dir.path / "bin1").string(), b2 = (dir.path / "bin2").string(),
                    b3 = (dir.path / "bin3").string();
  EXPECT_TRUE(find_dialog_tools(b1 + ":" + b2 + ":" + b3).empty());  // not executable yet
  fs::permissions(dir.path / "bin1" / "kdialog", fs::perms::owner_all);
  EXPECT_EQ(find_dialog_tools(b3 + ":" + b1), std::vector<DialogTool>{DialogTool::KDialog});
  fs::permissions(dir.path / "bin2" / "zenity", fs::perms::owner_all);
  EXPECT_EQ(find_dialog_tools(b1 + "::" + b2),
            (std::vector<DialogTool>{DialogTool::Zenity, DialogTool::KDialog}));
  EXPECT_TRUE(find_dialog_tools(std::string()).empty());
}

TEST(WithDefaultExtension, AppendsOnlyWhenMissing) {
  EXPECT_EQ(with_default_extension("/a/hair", ".coif"), fs::path("/a/hair.coif"));
  EXPECT_EQ(with_default_extension("/a/hair.glb", ".coif"), fs::path("/a/hair.glb"));
  EXPECT_EQ(with_default_extension("", ".coif"), fs::path(""));
}

TEST(ListDirectory, FoldersFirstSortedCaseInsensitivelyFiltered) {
  TempDir dir("listing");
  fs::create_directories(dir.path / "zeta");
  fs::create_directories(dir.path / "Alpha");
  fs::create_directories(dir.path / ".hidden_dir");
  test::write_file(dir.path / "b.PNG", "12345");
  test::write_file(dir.path / "a.jpg", "1");
  test::write_file(dir.path / "C.png", "1");
  test::write_file(dir.path / "notes.txt", "1");
  test::write_file(dir.path / ".secret.png", "1");
  fs::create_symlink(dir.path / "missing", dir.path / "broken.png");
  fs::create_directory_symlink(dir.path / "zeta", dir.path / "link_to_zeta");

  ListOptions o;
  o.extensions = {".png", ".jpg"};
  auto l = list_directory(dir.path, o);
  ASSERT_TRUE(l) << l.error().message;
  std::vector<std::string> names;
  for (const auto& e : *l) names.push_back(e.name + (e.is_directory ? "/" : ""));
  EXPECT_EQ(names, (std::vector<std::string>{"Alpha/", "link_to_zeta/", "zeta/", "a.jpg",
                                             "b.PNG", "C.png"}));
  EXPECT_EQ((*l)[4].size, 5u);
  EXPECT_EQ((*l)[4].path, dir.path / "b.PNG");

  o.extensions.clear();
  o.show_hidden = true;
  l = list_directory(dir.path, o);
  ASSERT_TRUE(l);
  names.clear();
  for (const auto& e : *l) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{".hidden_dir", "Alpha", "link_to_zeta", "zeta",
                                             ".secret.png", "a.jpg", "b.PNG", "C.png",
                                             "notes.txt"}));
}

TEST(ListDirectory, ErrorsNameTheFolder) {
  TempDir dir("listing_errors");
  auto missing = list_directory(dir.path / "nope");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().kind, ErrorKind::NotFound);
  EXPECT_NE(missing.error().message.find("nope"), std::string::npos);
  test::write_file(dir.path / "file", "x");
  auto not_dir = list_directory(dir.path / "file");
  ASSERT_FALSE(not_dir);
  EXPECT_NE(not_dir.error().message.find("file"), std::string::npos);
}

}  // namespace
}  // namespace coif::session
