#pragma once
// Accepted ranges of the document's structural values (views, strokes, surfaces, selections...),
// shared by the reader (integers must be range-checked before they are narrowed) and validate.cpp.
// The stage parameters' ranges are in their descriptions (param_schema.cpp), not here.
#include <cstdint>

#include "coif/project/document.h"

namespace coif::project::limits {

struct IntRange {
  long long lo, hi;
  const char* what;  ///< noun phrase for messages: "expected <what> from lo to hi"
};
struct RealRange {
  double lo, hi;
  bool lo_open, hi_open;  ///< exclusive bounds
  const char* what;
  const char* unit;       ///< "" or " cm", " px"...
};

inline constexpr IntRange kSurfaceSamples{2, 1000, "a number of samples"};
inline constexpr IntRange kIndex{0, 1'000'000'000, "an index"};

inline constexpr RealRange kScale{0.0, 1e6, true, false, "a scale", " cm per pixel"};
inline constexpr RealRange kRotation{-360.0, 360.0, false, false, "an angle", " degrees"};
inline constexpr RealRange kPixel{-1e6, 1e6, false, false, "a photo coordinate", " px"};
inline constexpr RealRange kWorld{-1e5, 1e5, false, false, "a coordinate", " cm"};
inline constexpr RealRange kDepth{-1000.0, 1000.0, false, false, "a depth", " cm"};
inline constexpr RealRange kRadius{0.0, 1e4, true, false, "a radius", " cm"};
inline constexpr RealRange kTemplateScale{0.0, 1e3, true, false, "a scale factor", ""};
inline constexpr RealRange kTieRadius{0.0, 20.0, true, false, "a tie radius", " cm"};
inline constexpr RealRange kViewport{0.0, 1e5, true, false, "a viewport size", " px"};
inline constexpr RealRange kPixelRadius{0.0, 1e6, true, false, "a radius", " px"};
inline constexpr RealRange kUv{0.0, 1.0, false, false, "a scalp uv coordinate", ""};
// The uv square's diagonal is sqrt(2); a larger disc adds nothing.
inline constexpr RealRange kUvRadius{0.0, 2.0, true, false, "a uv radius", ""};
inline constexpr RealRange kBrushRadius{0.0, 2000.0, true, false, "a brush radius", " px"};
inline constexpr RealRange kPhotoWeight{0.0, 20.0, false, false, "a photo weight", ""};
inline constexpr RealRange kYaw{-360.0, 360.0, false, false, "a yaw angle", " degrees"};

inline constexpr int kMaxStrokePoints = 10000;
inline constexpr int kMaxMaskEditPoints = 100000;
inline constexpr std::uint64_t kMaxCells = std::uint64_t{1} << 27;  // 512^3

}  // namespace coif::project::limits
