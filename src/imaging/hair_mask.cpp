#include "coif/imaging/hair_mask.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include <fmt/core.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace coif::imaging {

std::int64_t HairMask::count() const {
  return std::count_if(pixels.begin(), pixels.end(), [](std::uint8_t p) { return p != 0; });
}

double HairMask::coverage() const {
  return empty() ? 0.0 : double(count()) / (double(width) * double(height));
}

namespace {

void morph(cv::Mat& mask, int op, int radius) {
  if (radius <= 0) return;
  const cv::Mat disc =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
  cv::morphologyEx(mask, mask, op, disc);
}

// Drops connected parts (8-connected, value != 0) smaller than `fraction` of the largest.
void drop_small_parts(cv::Mat& mask, float fraction) {
  if (fraction <= 0) return;
  cv::Mat labels, stats, centroids;
  const int parts = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int largest = 0;
  for (int c = 1; c < parts; ++c) largest = std::max(largest, stats.at<int>(c, cv::CC_STAT_AREA));
  std::vector<std::uint8_t> keep(static_cast<std::size_t>(parts), 0);
  for (int c = 1; c < parts; ++c)
    keep[c] = stats.at<int>(c, cv::CC_STAT_AREA) >= fraction * largest;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (!keep[labels.at<int>(y, x)]) mask.at<std::uint8_t>(y, x) = 0;
}

HairMask from_mat(const cv::Mat& m) {
  HairMask out;
  out.width = m.cols;
  out.height = m.rows;
  out.pixels.resize(static_cast<std::size_t>(m.cols) * m.rows);
  for (int y = 0; y < m.rows; ++y) {
    const std::uint8_t* row = m.ptr<std::uint8_t>(y);
    for (int x = 0; x < m.cols; ++x) out.pixels[std::size_t(y) * m.cols + x] = row[x] ? 1 : 0;
  }
  return out;
}

// The photo as 8-bit BGR for grabCut (gray replicated; alpha dropped).
cv::Mat to_bgr8(const Image& img) {
  cv::Mat out(img.height, img.width, CV_8UC3);
  for (int y = 0; y < img.height; ++y) {
    cv::Vec3b* row = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < img.width; ++x) {
      float r, g, b;
      if (img.channels >= 3) {
        r = img.at(x, y, 0), g = img.at(x, y, 1), b = img.at(x, y, 2);
      } else {
        r = g = b = img.at(x, y, 0);
      }
      auto q = [](float v) { return cv::saturate_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
      row[x] = cv::Vec3b(q(b), q(g), q(r));
    }
  }
  return out;
}

}  // namespace

bool has_informative_alpha(const Image& photo) {
  if (photo.channels != 2 && photo.channels != 4) return false;
  const std::size_t n = static_cast<std::size_t>(photo.width) * photo.height;
  for (std::size_t i = 0; i < n; ++i)
    if (photo.pixels[i * photo.channels + (photo.channels - 1)] < 0.999f) return true;
  return false;
}

Result<HairMask> alpha_hair_mask(const Image& photo) {
  if (photo.empty() || (photo.channels != 2 && photo.channels != 4))
    return bad_input(fmt::format("the photo has {} channels and no alpha channel; use a PNG, "
                                 "TIFF or EXR with alpha, or set the mask's source to "
                                 "\"segment\"", photo.channels));
  HairMask m;
  m.width = photo.width;
  m.height = photo.height;
  m.pixels.resize(static_cast<std::size_t>(photo.width) * photo.height);
  for (std::size_t i = 0; i < m.pixels.size(); ++i)
    m.pixels[i] = photo.pixels[i * photo.channels + (photo.channels - 1)] >= 0.5f ? 1 : 0;
  return m;
}

Result<HairMask> texture_hair_region(const Image& photo, const OrientationField& field,
                                     const TextureRegionParams& params) {
  if (photo.empty() || field.width != photo.width || field.height != photo.height)
    return bad_input(fmt::format("the orientation field ({}x{}) is not the photo's size ({}x{})",
                                 field.width, field.height, photo.width, photo.height));
  const int w = photo.width, h = photo.height;
  // Local RMS of the luminance's high-pass: strands are many fine edges, skin and backdrops
  // are smooth (see the header for why confidence alone is not enough).
  const Image gray = luminance(photo);
  cv::Mat lum(h, w, CV_32F, const_cast<float*>(gray.pixels.data()));
  cv::Mat blurred, high, energy;
  cv::GaussianBlur(lum, blurred, cv::Size(), params.texture_sigma);
  cv::subtract(lum, blurred, high);
  cv::multiply(high, high, high);
  cv::GaussianBlur(high, energy, cv::Size(), params.energy_sigma);

  cv::Mat mask(h, w, CV_8U);
  const float texture2 = params.texture * params.texture;
  for (int y = 0; y < h; ++y) {
    const float* e = energy.ptr<float>(y);
    std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x)
      m[x] = field.confidence[field.index(x, y)] >= params.confidence && e[x] >= texture2 ? 1 : 0;
  }
  morph(mask, cv::MORPH_CLOSE, params.close_radius);
  morph(mask, cv::MORPH_OPEN, params.open_radius);
  drop_small_parts(mask, params.min_part_fraction);
  return from_mat(mask);
}

Result<HairMask> segment_hair(const Image& photo, const SegmentSeeds& seeds,
                              const SegmentParams& params) {
  if (photo.empty()) return bad_input("segment_hair: the photo is empty");
  // Segment at a reduced size: grabCut's graph is one node per pixel, and the hair's outline
  // needs no more than ~500 px to carve 1 cm cells (a head is ~25 cm across the photo).
  const int long_side = std::max(photo.width, photo.height);
  const double shrink = long_side > params.max_size ? double(params.max_size) / long_side : 1.0;
  const int w = std::max(1, int(std::lround(photo.width * shrink)));
  const int h = std::max(1, int(std::lround(photo.height * shrink)));
  const Image small = shrink < 1.0 ? resize_image(photo, w, h) : photo;
  const double sx = double(w) / photo.width, sy = double(h) / photo.height;
  auto to_small = [&](glm::dvec2 p) { return cv::Point2d(p.x * sx, p.y * sy); };

  auto field = compute_orientation_field(small, params.orientation);
  if (!field) return field.error();
  auto texture_small = texture_hair_region(small, *field, params.texture);
  if (!texture_small) return texture_small.error();
  const HairMask* texture = &*texture_small;

  cv::Mat seed(h, w, CV_8U, cv::Scalar(cv::GC_PR_BGD));
  cv::Mat face(h, w, CV_8U, cv::Scalar(0));  // 1 where the visible head is face
  cv::Mat skin(h, w, CV_8U, cv::Scalar(0));  // 1 where the visible head is not scalp
  if (seeds.head) {
    // Painter's algorithm, far to near, so each pixel gets the part of the head it shows.
    const HeadSilhouette& hs = *seeds.head;
    std::vector<std::size_t> order(hs.triangles.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    auto depth = [&](std::size_t t) {
      const glm::ivec3 tri = hs.triangles[t];
      return hs.depth[tri.x] + hs.depth[tri.y] + hs.depth[tri.z];
    };
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return depth(a) < depth(b); });
    // 16x sub-pixel precision: head triangles are smaller than a pixel at this size.
    constexpr int kShift = 4;
    for (std::size_t t : order) {
      const glm::ivec3 tri = hs.triangles[t];
      cv::Point pts[3];
      for (int k = 0; k < 3; ++k) {
        const cv::Point2d p = to_small(hs.points[tri[k]]);
        pts[k] = cv::Point(int(std::lround(p.x * (1 << kShift))), int(std::lround(p.y * (1 << kShift))));
      }
      const HeadPart part = t < hs.part.size() ? hs.part[t] : HeadPart::Body;
      cv::fillConvexPoly(face, pts, 3, cv::Scalar(part == HeadPart::Face ? 1 : 0), cv::LINE_8,
                         kShift);
      cv::fillConvexPoly(skin, pts, 3, cv::Scalar(part == HeadPart::Scalp ? 0 : 1), cv::LINE_8,
                         kShift);
      cv::fillConvexPoly(seed, pts, 3,
                         cv::Scalar(part == HeadPart::Scalp ? cv::GC_PR_FGD : cv::GC_PR_BGD),
                         cv::LINE_8, kShift);
    }
  }
  cv::Mat strokes(h, w, CV_8U, cv::Scalar(0));
  const int thickness = std::max(1, int(std::lround(params.stroke_width)));
  for (const auto& s : seeds.strokes) {
    std::vector<cv::Point> pts;
    for (const glm::dvec2& p : s) {
      const cv::Point2d q = to_small(p);
      pts.emplace_back(int(std::lround(q.x)), int(std::lround(q.y)));
    }
    if (pts.size() == 1) pts.push_back(pts[0]);
    cv::polylines(strokes, pts, false, cv::Scalar(1), thickness, cv::LINE_8);
  }
  for (int y = 0; y < h; ++y) {
    std::uint8_t* s = seed.ptr<std::uint8_t>(y);
    const std::uint8_t* k = strokes.ptr<std::uint8_t>(y);
    const std::uint8_t* f = face.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x) {
      if (texture->pixels[std::size_t(y) * w + x] && !f[x]) s[x] = cv::GC_PR_FGD;
      if (k[x]) s[x] = cv::GC_FGD;
    }
  }
  // The frame is sure background where no hair seed reaches it: hair that leaves the photo
  // (long hair cut by the bottom edge) must not be forced out.
  const int b = std::clamp(params.border, 0, std::min(w, h) / 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (x >= b && y >= b && x < w - b && y < h - b) continue;
      std::uint8_t& s = seed.at<std::uint8_t>(y, x);
      if (s == cv::GC_PR_BGD) s = cv::GC_BGD;
    }

  int fg = 0, bg = 0;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* s = seed.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x) (s[x] & 1 ? fg : bg)++;
  }
  if (fg == 0)
    return internal_error("grabCut has no hair to start from: no stroke, no oriented texture and "
                          "no scalp in the photo; draw a stroke along the hair or paint the "
                          "mask with the brush");
  if (bg == 0)
    return internal_error("grabCut has no background to start from: the whole photo looks like "
                          "hair; paint the background out with the brush or set the mask's "
                          "source to \"none\"");
  // grabCut's cost grows faster than its pixel count (a max-flow per iteration), so it runs on
  // the box around every hair seed, grown by a quarter of the photo's size for the background
  // model to learn from; beyond that box nothing is hair.
  cv::Mat hair_seeds;
  cv::compare(seed & 1, 0, hair_seeds, cv::CMP_NE);
  cv::Rect roi = cv::boundingRect(hair_seeds);
  const int grow = std::max(w, h) / 4;
  roi = cv::Rect(roi.x - grow, roi.y - grow, roi.width + 2 * grow, roi.height + 2 * grow) &
        cv::Rect(0, 0, w, h);
  cv::Mat bgd, fgd;
  cv::Mat roi_seed = seed(roi).clone();
  bool has_bg = false;
  for (int y = 0; y < roi_seed.rows && !has_bg; ++y)
    for (int x = 0; x < roi_seed.cols; ++x)
      if (!(roi_seed.at<std::uint8_t>(y, x) & 1)) { has_bg = true; break; }
  if (!has_bg) {  // the seeds fill the box: give grabCut the whole photo instead
    roi = cv::Rect(0, 0, w, h);
    roi_seed = seed.clone();
  }
  try {
    cv::grabCut(to_bgr8(small)(roi), roi_seed, cv::Rect(), bgd, fgd, params.iterations,
                cv::GC_INIT_WITH_MASK);
  } catch (const cv::Exception& e) {
    return internal_error(fmt::format("grabCut failed: {}", e.what()));
  }
  seed.setTo(cv::Scalar(cv::GC_BGD));
  roi_seed.copyTo(seed(roi));
  cv::Mat hair(h, w, CV_8U);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* s = seed.ptr<std::uint8_t>(y);
    std::uint8_t* m = hair.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x) m[x] = (s[x] & 1) ? 255 : 0;
  }
  if (params.skin_texture_reach >= 0 && seeds.head) {
    // Over skin, hair needs its texture (or a stroke) nearby: grabCut's colour model alone
    // takes lit skin near the hair's colour for hair.
    cv::Mat evidence(h, w, CV_8U);
    for (int y = 0; y < h; ++y) {
      const std::uint8_t* k = strokes.ptr<std::uint8_t>(y);
      std::uint8_t* e = evidence.ptr<std::uint8_t>(y);
      for (int x = 0; x < w; ++x) e[x] = (texture->pixels[std::size_t(y) * w + x] || k[x]) ? 255 : 0;
    }
    if (params.skin_texture_reach > 0) {
      const int d = 2 * params.skin_texture_reach + 1;
      cv::dilate(evidence, evidence, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(d, d)));
    }
    // Judged per connected piece of hair over skin: a piece mostly textured is hair whole
    // (the smooth highlight down a sleek ponytail lying on the back is part of it); in a piece
    // that mostly is not, only the pixels near texture or a stroke stay.
    // Pieces over the face and over the rest of the skin are judged apart: hair lying textured
    // over the shoulders must not vouch for a smooth face it touches.
    cv::Mat on_skin(h, w, CV_8U);
    for (int y = 0; y < h; ++y) {
      const std::uint8_t* sk = skin.ptr<std::uint8_t>(y);
      const std::uint8_t* fc = face.ptr<std::uint8_t>(y);
      const std::uint8_t* m = hair.ptr<std::uint8_t>(y);
      std::uint8_t* o = on_skin.ptr<std::uint8_t>(y);
      for (int x = 0; x < w; ++x) o[x] = sk[x] && m[x] && !fc[x] ? 255 : 0;
    }
    cv::Mat labels, face_labels;
    cv::Mat on_face = (face != 0) & (hair != 0);
    const int body_pieces = cv::connectedComponents(on_skin, labels, 8, CV_32S);
    const int face_pieces = cv::connectedComponents(on_face, face_labels, 8, CV_32S);
    // One numbering: face pieces follow the body's.
    for (int y = 0; y < h; ++y) {
      const int* fl = face_labels.ptr<int>(y);
      int* l = labels.ptr<int>(y);
      for (int x = 0; x < w; ++x)
        if (fl[x] > 0) l[x] = body_pieces - 1 + fl[x];
    }
    const int pieces = body_pieces + face_pieces - 1;
    std::vector<std::int64_t> size(std::size_t(pieces), 0), textured(std::size_t(pieces), 0);
    for (int y = 0; y < h; ++y) {
      const int* l = labels.ptr<int>(y);
      for (int x = 0; x < w; ++x) {
        if (l[x] == 0) continue;
        ++size[std::size_t(l[x])];
        textured[std::size_t(l[x])] += texture->pixels[std::size_t(y) * w + x] ? 1 : 0;
      }
    }
    for (int y = 0; y < h; ++y) {
      const int* l = labels.ptr<int>(y);
      const std::uint8_t* e = evidence.ptr<std::uint8_t>(y);
      std::uint8_t* m = hair.ptr<std::uint8_t>(y);
      for (int x = 0; x < w; ++x) {
        const std::size_t piece = std::size_t(l[x]);
        if (piece == 0 || e[x]) continue;
        if (2 * textured[piece] < size[piece]) m[x] = 0;
      }
    }
  }
  morph(hair, cv::MORPH_CLOSE, params.close_radius);
  drop_small_parts(hair, params.min_part_fraction);
  if (w != photo.width || h != photo.height) {
    // Bilinear on 0/255 then a threshold at half: a smooth outline, not blocky pixels.
    cv::Mat up;
    cv::resize(hair, up, cv::Size(photo.width, photo.height), 0, 0, cv::INTER_LINEAR);
    cv::threshold(up, hair, 127, 255, cv::THRESH_BINARY);
  }
  return from_mat(hair);
}

void apply_mask_brush(HairMask& mask, std::span<const MaskBrush> strokes) {
  if (mask.empty()) return;
  // Exact swept discs: a pixel is painted when its centre (x + 0.5, y + 0.5: the continuous
  // image coordinates of image.h, as the brush's points are) lies within `radius` of the
  // stroke's polyline. OpenCV's thick lines and circles are a pixel or so fatter.
  for (const MaskBrush& s : strokes) {
    if (s.points.empty() || !(s.radius > 0)) continue;
    const std::uint8_t value = s.add ? 1 : 0;
    const double r2 = s.radius * s.radius;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const glm::dvec2 a = s.points[i == 0 ? 0 : i - 1], b = s.points[i];
      const glm::dvec2 ab = b - a;
      const double len2 = ab.x * ab.x + ab.y * ab.y;
      const int x0 = std::max(0, int(std::floor(std::min(a.x, b.x) - s.radius)));
      const int x1 = std::min(mask.width - 1, int(std::ceil(std::max(a.x, b.x) + s.radius)));
      const int y0 = std::max(0, int(std::floor(std::min(a.y, b.y) - s.radius)));
      const int y1 = std::min(mask.height - 1, int(std::ceil(std::max(a.y, b.y) + s.radius)));
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const glm::dvec2 p(x + 0.5, y + 0.5);
          const double t = len2 > 0 ? std::clamp(((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / len2, 0.0, 1.0) : 0.0;
          const glm::dvec2 d = p - (a + t * ab);
          if (d.x * d.x + d.y * d.y <= r2) mask.pixels[std::size_t(y) * mask.width + x] = value;
        }
    }
  }
}

std::string mask_problem(const HairMask& mask, double max_coverage) {
  if (mask.empty() || mask.count() == 0) return "the hair mask is empty";
  const double c = mask.coverage();
  if (c > max_coverage)
    return fmt::format("the hair mask covers {:.0f}% of the photo (more than {:.0f}%), so it "
                       "cannot tell hair from background", 100.0 * c, 100.0 * max_coverage);
  return {};
}

MaskDistance mask_distance(const HairMask& mask, int max_size) {
  MaskDistance d;
  if (mask.empty()) return d;
  const int long_side = std::max(mask.width, mask.height);
  const int factor = long_side > max_size ? (long_side + max_size - 1) / max_size : 1;
  d.width = (mask.width + factor - 1) / factor;
  d.height = (mask.height + factor - 1) / factor;
  d.scale = factor;
  // Max-pool (a map pixel is hair when any photo pixel under it is); distanceTransform measures
  // to the nearest zero, so background is 255 and hair 0.
  cv::Mat bg(d.height, d.width, CV_8U, cv::Scalar(255));
  for (int y = 0; y < mask.height; ++y) {
    const std::uint8_t* row = mask.pixels.data() + std::size_t(y) * mask.width;
    std::uint8_t* out = bg.ptr<std::uint8_t>(y / factor);
    for (int x = 0; x < mask.width; ++x)
      if (row[x]) out[x / factor] = 0;
  }
  cv::Mat dist;
  cv::distanceTransform(bg, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  d.distance_px.resize(std::size_t(d.width) * d.height);
  for (int y = 0; y < d.height; ++y)
    std::memcpy(d.distance_px.data() + std::size_t(y) * d.width, dist.ptr<float>(y),
                sizeof(float) * d.width);
  return d;
}

Image mask_image(const HairMask& mask) {
  Image img = make_image(mask.width, mask.height, 1);
  for (std::size_t i = 0; i < mask.pixels.size(); ++i) img.pixels[i] = mask.pixels[i] ? 1.0f : 0.0f;
  return img;
}

}  // namespace coif::imaging
