#pragma once
// Reading and writing `*.coif` project files (the format is described in document.h).
//
// Loading stops at the first problem and returns it as an Error whose message is
//   "<file>: <json.path>: <what was expected>, found <what was found>[; <fix>]"
// e.g. "hair.coif: views[1].strokes[3].points[0]: expected [x, y], found \"12\"".
// Structural problems (JSON syntax with line and column, wrong types, missing required keys,
// unknown enum names) are found before value problems (ranges, references), then missing files.
// `check_project` collects all of them instead, for `coif check`.
//
// Versions: 0.9 is migrated (see document.h), 1.x with x > 0 loads with a warning (its unknown
// keys are kept), 2.x and later are refused.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "coif/core/result.h"
#include "coif/project/document.h"
#include "coif/project/validate.h"

namespace coif::project {

struct LoadOptions {
  /// Verify that the photos, head mesh and maps exist (off for a GUI that opens a project whose
  /// photos moved, and then calls check_files itself).
  bool check_files = true;
  /// When set, warnings (newer minor version, migration) are appended here as well as logged.
  std::vector<Problem>* r_warnings = nullptr;
};

/// Reads, migrates and validates a project file; doc.base_dir is set to the file's folder.
Result<Document> load_project(const std::filesystem::path& path, const LoadOptions& options = {});

/// Parses and validates project JSON text (no file checks). `source_name` prefixes error
/// messages when not empty; `base_dir` becomes doc.base_dir.
Result<Document> parse_project(std::string_view json, std::string_view source_name = {},
                               const std::filesystem::path& base_dir = {},
                               std::vector<Problem>* r_warnings = nullptr);

/// Every problem of a project file, errors and warnings (unknown keys, newer minor version), in
/// the order load would meet them; empty when the file is clean. A file that cannot be read or
/// is not JSON gives one problem. Paths in messages are JSON paths; the file name is not
/// repeated (the caller prints it once).
std::vector<Problem> check_project(const std::filesystem::path& path);
std::vector<Problem> check_project_text(std::string_view json,
                                        const std::filesystem::path& base_dir = {});

/// The document as format-1.0 JSON: pretty-printed with a 2-space indent and a final newline,
/// known keys in a fixed order, unknown keys after them in key order. The same document always
/// gives the same bytes.
std::string to_json(const Document& doc);

/// Writes the document atomically: a temporary file in the target's folder, fsync, the previous
/// file kept as "<path>.bak", rename over the target, fsync of the folder. On any failure the
/// previous file is untouched and the temporary file removed. Does not validate (an unsaved
/// document is always valid when edited through History).
Status save_project(const Document& doc, const std::filesystem::path& path);

}  // namespace coif::project
