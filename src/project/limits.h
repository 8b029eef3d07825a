#pragma once
// Accepted ranges of document values, shared by the reader (integers must be range-checked
// before they are narrowed) and validate.cpp (everything, for documents edited in memory).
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

inline constexpr IntRange kStrandCount{1, kMaxStrandCount, "a strand count"};
inline constexpr IntRange kPointsPerStrand{2, 1000, "a number of points per strand"};
inline constexpr IntRange kMaxIterations{1, 1'000'000, "an iteration count"};
inline constexpr IntRange kSurfaceSamples{2, 1000, "a number of samples"};
inline constexpr IntRange kIndex{0, 1'000'000'000, "an index"};

inline constexpr RealRange kScale{0.0, 1e6, true, false, "a scale", " cm per pixel"};
inline constexpr RealRange kRotation{-360.0, 360.0, false, false, "an angle", " degrees"};
inline constexpr RealRange kPixel{-1e6, 1e6, false, false, "a photo coordinate", " px"};
inline constexpr RealRange kWorld{-1e5, 1e5, false, false, "a coordinate", " cm"};
inline constexpr RealRange kDepth{-1000.0, 1000.0, false, false, "a depth", " cm"};
inline constexpr RealRange kCellSize{0.05, 50.0, false, false, "a cell size", " cm"};
inline constexpr RealRange kMargin{0.0, 100.0, false, false, "a margin", " cm"};
inline constexpr RealRange kRadius{0.0, 1e4, true, false, "a radius", " cm"};
inline constexpr RealRange kTemplateScale{0.0, 1e3, true, false, "a scale factor", ""};
inline constexpr RealRange kWindow{0.0, 100.0, true, false, "a window", " px"};
inline constexpr RealRange kImageScale{0.0, 64.0, true, false, "a scale", " px"};
inline constexpr RealRange kTolerance{0.0, 1.0, true, true, "a tolerance", ""};
inline constexpr RealRange kTieRadius{0.0, 20.0, true, false, "a tie radius", " cm"};
inline constexpr RealRange kThickness{0.0, 20.0, false, false, "a hair layer thickness", " cm"};
inline constexpr RealRange kLength{0.0, 500.0, true, false, "a length", " cm"};
inline constexpr RealRange kStrandRadius{0.0, 1.0, true, false, "a radius", " cm"};
inline constexpr RealRange kLengthJitter{0.0, 1.0, false, true, "a length jitter fraction", ""};
inline constexpr RealRange kColor{0.0, 1.0, false, false, "a colour component", ""};
inline constexpr RealRange kIntensity{0.0, 1000.0, false, false, "an intensity", ""};
inline constexpr RealRange kViewport{0.0, 1e5, true, false, "a viewport size", " px"};
inline constexpr RealRange kPixelRadius{0.0, 1e6, true, false, "a radius", " px"};
inline constexpr RealRange kUv{0.0, 1.0, false, false, "a scalp uv coordinate", ""};
// The uv square's diagonal is sqrt(2); a larger disc adds nothing.
inline constexpr RealRange kUvRadius{0.0, 2.0, true, false, "a uv radius", ""};
inline constexpr RealRange kBrushRadius{0.0, 2000.0, true, false, "a brush radius", " px"};
inline constexpr RealRange kHullMargin{0.0, 50.0, false, false, "a hull margin", " cm"};
inline constexpr RealRange kPhotoWeight{0.0, 20.0, false, false, "a photo weight", ""};
inline constexpr RealRange kYaw{-360.0, 360.0, false, false, "a yaw angle", " degrees"};

inline constexpr int kMaxStrokePoints = 10000;
inline constexpr int kMaxMaskEditPoints = 100000;
inline constexpr int kMaxImageScales = 8;
inline constexpr std::uint64_t kMaxCells = std::uint64_t{1} << 27;  // 512^3

}  // namespace coif::project::limits
