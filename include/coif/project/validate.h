#pragma once
// Checks of a project document: value ranges, counts and cross references (validate), and the
// files it names (check_files). Every problem names the field by its JSON path in the file,
// `views[1].strokes[3].points[0]` style (dotted keys, [i] indices), so the same text serves the
// loader, the history (an edit that would break the document is refused) and `coif check`.
#include <string>
#include <vector>

#include "coif/core/result.h"
#include "coif/project/document.h"

namespace coif::project {

enum class Severity { Error, Warning };

struct Problem {
  Severity severity = Severity::Error;
  ErrorKind kind = ErrorKind::BadInput;  ///< NotFound for missing files
  std::string path;     ///< JSON path of the field, e.g. "views[0].photo"; "" for the whole file
  std::string message;  ///< what was expected, what was found, and the fix when obvious

  /// "path: message" (or just the message when path is empty).
  std::string text() const;
};

/// Every value problem of the document (ranges, non-finite numbers, counts, indices that point
/// nowhere), in document order. Does not look at files.
std::vector<Problem> validate_all(const Document& doc);
/// The first problem of validate_all as an Error ("path: message"), or success.
Status validate(const Document& doc);

/// Every file the document names that does not exist or is not a regular file: photos, the head
/// mesh, the length and density maps, resolved against doc.base_dir. Each message names the path
/// as resolved.
std::vector<Problem> check_files(const Document& doc);

}  // namespace coif::project
