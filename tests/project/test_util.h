#pragma once
// Shared helpers of the project stage's tests: a document using every feature, a temporary
// folder, small file helpers.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "coif/project/document.h"

namespace coif::project::test {

using Json = nlohmann::ordered_json;

/// A valid document that sets every field away from its default, with unknown keys at several
/// levels; photos "front.png" and "left.png" (not created).
Document sample_document();

/// sample_document() as parsed JSON, for tests that break one field.
Json sample_json();

/// A fresh empty folder, removed with everything in it at the end of the test.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

void write_file(const std::filesystem::path& path, const std::string& text);
std::string read_file(const std::filesystem::path& path);
/// Names of the entries of a folder, sorted.
std::vector<std::string> list_dir(const std::filesystem::path& dir);

}  // namespace coif::project::test
