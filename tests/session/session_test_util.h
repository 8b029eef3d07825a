#pragma once
// Shared helpers of the session tests: a private temporary folder and small documents.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "coif/project/document.h"

namespace coif::session::test {

/// A fresh folder under the temp directory, removed (after restoring write permission) by the
/// destructor.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() /
             ("coif_session_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::permissions(path, std::filesystem::perms::owner_all,
                                 std::filesystem::perm_options::add, ec);
    std::filesystem::remove_all(path, ec);
  }
};

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

/// A document with one front view ("front.png", not created) and one two-point stroke.
inline project::Document one_stroke_document() {
  project::Document doc;
  doc.name = "session test";
  project::View v;
  v.photo = "front.png";
  v.side = project::ViewSide::Front;
  project::Stroke s;
  s.points = {{10.0, 10.0}, {20.0, 40.0}};
  s.kind = project::SplineKind::CatmullRom;
  s.snap = false;
  v.strokes.push_back(s);
  doc.views.push_back(v);
  return doc;
}

inline std::filesystem::path example_project() {
  return std::filesystem::path(COIF_SOURCE_DIR) / "assets/examples/long_straight/long_straight.coif";
}

}  // namespace coif::session::test
