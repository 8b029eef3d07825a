#pragma once
// Reference photos: a plain float image, loaded safely through OpenImageIO.
//
// Loading trusts nothing in the file. OpenImageIO 2.4.7 predates fixes for several decoder CVEs,
// so load_image() picks the decoder from the file's magic bytes (PNG, JPEG, TIFF, OpenEXR only),
// creates an ImageInput for that one format, checks the declared size and channel count from the
// header before any pixel is decoded, and turns every decoder failure into an Error that names
// the file. EXIF/TIFF orientation is applied, so pixel (0, 0) is the top-left of the photo as a
// viewer shows it.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "coif/core/result.h"

namespace coif::imaging {

/// How pixel values relate to light. Coif does no colour management: values are as stored.
enum class ColorEncoding {
  AsStored,  ///< integer files (8/16-bit JPEG, PNG, TIFF) normalised to [0, 1], typically sRGB-encoded
  Linear,    ///< float files (OpenEXR, float TIFF): scene-linear, unbounded
};

/// A plain image. Pixels are row-major and channel-interleaved:
///   pixels[(y * width + x) * channels + c], size width * height * channels,
/// with row y = 0 at the top of the photo, column x = 0 at its left.
/// channels is 1 (gray), 2 (gray + alpha), 3 (RGB) or 4 (RGBA).
/// Continuous image coordinates (used by every sampler in this stage): pixel (x, y) covers
/// [x, x + 1) x [y, y + 1), so its centre is (x + 0.5, y + 0.5) and the image spans [0, W] x [0, H].
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<float> pixels;
  ColorEncoding encoding = ColorEncoding::AsStored;

  bool empty() const { return width <= 0 || height <= 0; }
  float& at(int x, int y, int c = 0) {
    return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }
  float at(int x, int y, int c = 0) const {
    return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }
};

/// Makes a zero-filled image of the given shape.
Image make_image(int width, int height, int channels,
                 ColorEncoding encoding = ColorEncoding::AsStored);

/// The image resampled to width x height (area averaging when it shrinks, bilinear when it
/// grows; OpenCV's resize); channels and encoding are kept.
Image resize_image(const Image& image, int width, int height);

/// Grayscale luminance, one channel: Rec. 709 weights (0.2126 R + 0.7152 G + 0.0722 B) applied
/// to the values as stored (no linearisation: the orientation field needs edges, not photometry).
/// Gray input is copied; alpha is ignored.
Image luminance(const Image& image);

/// The file formats Coif reads.
enum class ImageFormat { Unknown, Png, Jpeg, Tiff, OpenExr, Bmp, Gif, Webp };
std::string_view to_string(ImageFormat format);
/// Identifies a format from the first bytes of a file (at least 12 bytes for every format here).
/// Bmp, Gif and Webp are recognised only to refuse them with a helpful message.
ImageFormat detect_image_format(std::span<const std::uint8_t> head);

struct LoadImageOptions {
  /// Refuse images with more pixels than this (width * height), before decoding.
  std::int64_t max_pixels = 64LL * 1024 * 1024;
  /// Refuse images with more channels than this, before decoding.
  int max_channels = 4;
  /// Apply the file's "Orientation" (EXIF / TIFF) so the image is upright.
  bool apply_orientation = true;
};

/// What a photo's header declares, read and checked without decoding a pixel.
struct ImageHeader {
  ImageFormat format = ImageFormat::Unknown;
  int width = 0;
  int height = 0;
  int channels = 0;
};

/// Every check load_image makes before decoding (the file exists and is not a folder, magic
/// bytes of a format Coif reads, a header the decoder accepts, size and channels within
/// `options`), with the same messages, but no pixel decoded: for `coif check`, which must refuse
/// the photos `coif build` would refuse without spending the decode.
Result<ImageHeader> probe_image(const std::filesystem::path& path,
                                const LoadImageOptions& options = {});

/// Loads a PNG, JPEG, TIFF or OpenEXR photo (8/16-bit integer or half/float), converting pixels
/// to float (integers normalised to [0, 1]). Errors name the file: NotFound when it is missing,
/// BadInput when it is of another format, too large, has too many channels, or is truncated or
/// corrupt.
Result<Image> load_image(const std::filesystem::path& path, const LoadImageOptions& options = {});

struct WriteImageOptions {
  /// Bits per channel of integer formats: 8 or 16 (PNG, TIFF; JPEG is always 8).
  int bits = 8;
  /// JPEG quality, 1-100.
  int jpeg_quality = 90;
  /// EXIF/TIFF "Orientation" tag to store (1 = upright); the pixels are written as given.
  int orientation = 1;
};

/// Writes an image (1-4 channels) as PNG, JPEG, TIFF (integer, options.bits) or OpenEXR (32-bit
/// float), chosen by the extension, atomically (temporary file + rename).
/// Integer formats clamp values to [0, 1]. Used by previews, tests and the synthetic generator.
Status write_image(const Image& image, const std::filesystem::path& path,
                   const WriteImageOptions& options = {});

}  // namespace coif::imaging
