#include "coif/sketch/overlay.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "coif/imaging/orientation_field_io.h"

namespace coif::sketch {
namespace {

// OpenCV works in BGR, 8 bits.
cv::Scalar bgr(double r, double g, double b) { return cv::Scalar(b * 255, g * 255, r * 255); }

cv::Scalar source_colour(DepthSource s) {
  switch (s) {
    case DepthSource::Head: return bgr(0.2, 0.9, 0.3);
    case DepthSource::Override: return bgr(1.0, 0.55, 0.1);
    case DepthSource::Hull: return bgr(0.2, 0.85, 0.9);
    case DepthSource::Strokes: return bgr(0.75, 0.4, 1.0);
    case DepthSource::Interpolated: return bgr(0.3, 0.5, 1.0);
    case DepthSource::Plane: return bgr(1.0, 0.2, 0.2);
  }
  return bgr(1, 1, 1);
}

// Drawing uses 4 bits of sub-pixel precision so curves are not snapped to the pixel grid.
constexpr int kShift = 4;
cv::Point to_cv(glm::dvec2 p) {
  // Continuous coordinates: OpenCV's integer point (x, y) is the centre of pixel (x, y), i.e. our
  // (x + 0.5, y + 0.5).
  return {static_cast<int>(std::lround((p.x - 0.5) * (1 << kShift))),
          static_cast<int>(std::lround((p.y - 0.5) * (1 << kShift)))};
}

void polyline(cv::Mat& img, const std::vector<glm::dvec2>& pts, cv::Scalar c, int width) {
  std::vector<cv::Point> cv_pts;
  cv_pts.reserve(pts.size());
  for (const auto& p : pts)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) < 1e6 && std::abs(p.y) < 1e6)
      cv_pts.push_back(to_cv(p));
  if (cv_pts.size() >= 2) cv::polylines(img, cv_pts, false, c, width, cv::LINE_AA, kShift);
}

}  // namespace

Result<imaging::Image> draw_sketch_overlay(const imaging::Image& photo,
                                           const imaging::OrientationField& field,
                                           const ViewSketch& view, const OverlayOptions& o) {
  if (photo.empty()) return bad_input("the photo to draw on is empty");
  if (!field.empty() && (field.width != photo.width || field.height != photo.height))
    return bad_input(fmt::format("the orientation field is {}x{} but the photo is {}x{}; "
                                 "recompute the field from this photo",
                                 field.width, field.height, photo.width, photo.height));
  const imaging::Image grey = imaging::luminance(photo);
  imaging::Image hue;
  if (!field.empty()) hue = imaging::orientation_preview(field);
  cv::Mat img(photo.height, photo.width, CV_8UC3);
  for (int y = 0; y < photo.height; ++y) {
    auto* row = img.ptr<cv::Vec3b>(y);
    for (int x = 0; x < photo.width; ++x) {
      const double g = std::clamp(double(grey.at(x, y)), 0.0, 1.0) * o.photo_brightness;
      double rgb[3] = {g, g, g};
      if (!field.empty()) {
        // The preview's value channel is the confidence; undo it to get a pure hue, then blend.
        const double conf = field.confidence[field.index(x, y)];
        const double a = std::clamp(o.field_opacity * conf, 0.0, 1.0);
        for (int c = 0; c < 3; ++c) {
          const double pure = conf > 1e-6 ? hue.at(x, y, c) / conf : 0.0;
          rgb[c] = (1 - a) * rgb[c] + a * std::clamp(pure, 0.0, 1.0);
        }
      }
      row[x] = cv::Vec3b(static_cast<unsigned char>(std::lround(rgb[2] * 255)),
                         static_cast<unsigned char>(std::lround(rgb[1] * 255)),
                         static_cast<unsigned char>(std::lround(rgb[0] * 255)));
    }
  }
  const project::Alignment& a = view.alignment.alignment;
  for (const SketchedStroke& s : view.strokes) {
    if (o.show_lifted && s.lifted.curve.segments() > 0) {
      std::vector<glm::dvec2> back;
      for (const auto& p : sample_by_parameter(s.lifted.curve, 24)) {
        const glm::dvec3 uvd = to_view(view.frame, p);
        back.push_back(project::head_to_photo(a, {uvd.x, uvd.y}));
      }
      polyline(img, back, bgr(0.2, 0.9, 1.0), 1);
    }
    polyline(img, sample_by_parameter(s.photo.curve, 24), bgr(1.0, 0.9, 0.1), o.line_width);
    for (std::size_t i = 0; i < s.photo.control.size(); ++i) {
      const glm::dvec2 d = s.photo.drawn[i], c = s.photo.control[i];
      polyline(img, {d, c}, bgr(0.7, 0.7, 0.7), 1);
      cv::circle(img, to_cv(d), o.point_radius << kShift, bgr(0.75, 0.75, 0.75), 1, cv::LINE_AA,
                 kShift);
      const DepthSource src = i < s.lifted.source.size() ? s.lifted.source[i] : DepthSource::Plane;
      cv::circle(img, to_cv(c), o.point_radius << kShift, source_colour(src), cv::FILLED,
                 cv::LINE_AA, kShift);
    }
  }
  imaging::Image out = imaging::make_image(photo.width, photo.height, 3);
  for (int y = 0; y < photo.height; ++y) {
    const auto* row = img.ptr<cv::Vec3b>(y);
    for (int x = 0; x < photo.width; ++x)
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = row[x][2 - c] / 255.0f;
  }
  return out;
}

}  // namespace coif::sketch
