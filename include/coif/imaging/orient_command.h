#pragma once
// `coif orient PHOTO --out FIELD.exr [--preview PREVIEW.png] [--window M N]`, as a library call so
// the command-line file stays thin and the app can run the same thing.
#include <filesystem>
#include <optional>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/imaging/orientation_field.h"

namespace coif::imaging {

struct OrientCommandArgs {
  std::filesystem::path photo;                   ///< PNG, JPEG, TIFF or OpenEXR
  std::filesystem::path out;                     ///< FIELD file, .exr or .tif
  std::optional<std::filesystem::path> preview;  ///< PNG, hue = angle, brightness = confidence
  OrientationParams params;                      ///< window M x N, gradient sigma, scales
};

/// What run_orient() did, for the caller to report.
struct OrientSummary {
  int width = 0, height = 0;
  double mean_confidence = 0;
  double seconds = 0;  ///< field computation only (not the file IO)
};

/// Loads the photo, computes its orientation field, writes FIELD (and the preview). Validates
/// everything before writing anything; each error names the file or option and the fix.
Result<OrientSummary> run_orient(const OrientCommandArgs& args, Progress& progress = null_progress());

}  // namespace coif::imaging
