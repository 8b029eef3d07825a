#include "coif/imaging/image.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <openexr.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "coif/core/log.h"
#include "oiio_write.h"

namespace coif::imaging {

Image make_image(int width, int height, int channels, ColorEncoding encoding) {
  Image image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.encoding = encoding;
  image.pixels.assign(static_cast<std::size_t>(width) * height * channels, 0.0f);
  return image;
}

Image luminance(const Image& image) {
  Image gray = make_image(image.width, image.height, 1, image.encoding);
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  const int c = image.channels;
  const float* src = image.pixels.data();
  float* dst = gray.pixels.data();
  if (c >= 3) {
    for (std::size_t i = 0; i < n; ++i) {
      const float* p = src + i * c;
      dst[i] = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) dst[i] = src[i * c];
  }
  return gray;
}

std::string_view to_string(ImageFormat format) {
  switch (format) {
    case ImageFormat::Png: return "PNG";
    case ImageFormat::Jpeg: return "JPEG";
    case ImageFormat::Tiff: return "TIFF";
    case ImageFormat::OpenExr: return "OpenEXR";
    case ImageFormat::Bmp: return "BMP";
    case ImageFormat::Gif: return "GIF";
    case ImageFormat::Webp: return "WebP";
    case ImageFormat::Unknown: break;
  }
  return "unknown";
}

ImageFormat detect_image_format(std::span<const std::uint8_t> h) {
  auto starts = [&](std::initializer_list<std::uint8_t> magic) {
    if (h.size() < magic.size()) return false;
    return std::equal(magic.begin(), magic.end(), h.begin());
  };
  if (starts({0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A})) return ImageFormat::Png;
  if (starts({0xFF, 0xD8, 0xFF})) return ImageFormat::Jpeg;
  if (starts({'I', 'I', 0x2A, 0x00}) || starts({'M', 'M', 0x00, 0x2A}) ||
      starts({'I', 'I', 0x2B, 0x00}) || starts({'M', 'M', 0x00, 0x2B}))
    return ImageFormat::Tiff;
  if (starts({0x76, 0x2F, 0x31, 0x01})) return ImageFormat::OpenExr;
  if (starts({'G', 'I', 'F', '8'})) return ImageFormat::Gif;
  if (starts({'B', 'M'})) return ImageFormat::Bmp;
  if (h.size() >= 12 && starts({'R', 'I', 'F', 'F'}) && std::memcmp(h.data() + 8, "WEBP", 4) == 0)
    return ImageFormat::Webp;
  return ImageFormat::Unknown;
}

namespace {

ImageFormat format_from_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext == ".png") return ImageFormat::Png;
  if (ext == ".jpg" || ext == ".jpeg" || ext == ".jpe") return ImageFormat::Jpeg;
  if (ext == ".tif" || ext == ".tiff") return ImageFormat::Tiff;
  if (ext == ".exr") return ImageFormat::OpenExr;
  if (ext == ".bmp") return ImageFormat::Bmp;
  if (ext == ".gif") return ImageFormat::Gif;
  if (ext == ".webp") return ImageFormat::Webp;
  return ImageFormat::Unknown;
}

// OpenImageIO's plugin name for each format we decode.
const char* oiio_format_name(ImageFormat format) {
  switch (format) {
    case ImageFormat::Png: return "png";
    case ImageFormat::Jpeg: return "jpeg";
    case ImageFormat::Tiff: return "tiff";
    case ImageFormat::OpenExr: return "openexr";
    default: return nullptr;
  }
}

std::string oiio_error_text(std::string text) {
  // OIIO messages sometimes end with newlines or are empty; keep them one readable clause.
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text.empty() ? std::string("no details from the decoder") : text;
}

}  // namespace

namespace {

// The first of two gates before OpenEXR's C++ reader (see check_exr_header): every attribute's
// declared size (name, type, size, value; an empty name ends a header, and an empty header ends
// a multi-part file's list) must fit in what is left of the file. The C++ reader sizes a string
// attribute by that number before reading it (1.9 GB for a 900-byte file, found by fuzz_photo
// and fuzz_field), and the core library below lets that one through.
Status check_exr_attribute_sizes(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const std::uintmax_t file_size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 8> start{};
  if (ec || !in.read(reinterpret_cast<char*>(start.data()), start.size())) return {};
  const bool multipart = (start[5] & 0x10) != 0;  // version flags, bit 12: multi-part
  std::uintmax_t pos = start.size();
  // As OpenEXR's Xdr::read(is, Name::MAX_LENGTH, name) reads them: up to 256 bytes, ending at
  // a NUL or after the 256th byte.
  auto read_string = [&](std::string& out) {
    out.clear();
    char c = 0;
    for (int i = 0; i < 256; ++i) {
      if (!in.get(c)) return false;
      ++pos;
      if (c == '\0') return true;
      out.push_back(c);
    }
    return true;
  };
  // A header that ends early is OpenEXR's to report (it reads no further than the file), hence
  // the plain returns below.
  std::string attribute, type;
  for (int part = 0; part < 10000; ++part) {
    int attributes = 0;
    for (;; ++attributes) {
      if (!read_string(attribute)) return {};
      if (attribute.empty()) break;
      if (!read_string(type)) return {};
      std::array<unsigned char, 4> b{};
      if (!in.read(reinterpret_cast<char*>(b.data()), b.size())) return {};
      pos += b.size();
      const std::int64_t size = static_cast<std::int32_t>(
          std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 |
          std::uint32_t{b[3]} << 24);
      if (size < 0 || static_cast<std::uintmax_t>(size) > file_size - pos)
        return bad_input(fmt::format(
            "{}: the OpenEXR attribute \"{}\" declares {} bytes, more than the file holds ({} "
            "bytes); the file is truncated or corrupt, re-export it",
            name, attribute, size, file_size));
      in.seekg(size, std::ios::cur);
      pos += static_cast<std::uintmax_t>(size);
    }
    if (!multipart || attributes == 0) return {};
  }
  return {};
}

// The second gate. OpenEXR 3.1's C++ reader reads each known attribute type by its own layout,
// not by the declared size, so the walk above cannot predict all it will read: a 647-byte file
// whose walk is sound made it allocate 1.8 GB for an attribute of an unknown type (found by
// fuzz_field). OpenEXR's C core library, written to be fuzzed, parses the same headers with
// every size checked against the file; what it refuses never reaches the C++ reader.
thread_local std::string g_exr_core_message;

std::string too_many_pixels(const std::string& name, std::int64_t w, std::int64_t h,
                            const LoadImageOptions& options) {
  return fmt::format(
      "{}: declares {} x {} pixels ({:.1f} megapixels); Coif reads reference photos of at most "
      "{:.0f} megapixels: downscale it first",
      name, w, h, static_cast<double>(w * h) / 1e6,
      static_cast<double>(options.max_pixels) / (1024.0 * 1024.0));
}

// The core library's parse, then each part's data window against the pixel limit: the C++
// reader sizes its decompression buffers by the window when it opens the file (a 1 GB buffer for
// a hostile window, found by fuzz_field), before open_checked could look at the size.
Status check_exr_header(const std::filesystem::path& path, const LoadImageOptions& options) {
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  // Its messages go to stderr by default; keep the last one for ours.
  init.error_handler_fn = [](exr_const_context_t, exr_result_t, const char* message) {
    g_exr_core_message = message ? message : "";
  };
  g_exr_core_message.clear();
  exr_context_t context = nullptr;
  exr_result_t result = exr_start_read(&context, path.c_str(), &init);
  int parts = 0;
  if (result == EXR_ERR_SUCCESS) result = exr_get_count(context, &parts);
  for (int p = 0; result == EXR_ERR_SUCCESS && p < parts; ++p) {
    exr_attr_box2i_t window{};
    result = exr_get_data_window(context, p, &window);
    const std::int64_t w = std::int64_t{window.max.x} - window.min.x + 1;
    const std::int64_t h = std::int64_t{window.max.y} - window.min.y + 1;
    if (result == EXR_ERR_SUCCESS && w > 0 && h > 0 && w * h > options.max_pixels) {
      exr_finish(&context);
      return bad_input(too_many_pixels(path.string(), w, h, options));
    }
  }
  if (context) exr_finish(&context);
  if (result == EXR_ERR_SUCCESS) return {};
  const std::string why =
      g_exr_core_message.empty() ? exr_get_default_error_message(result) : g_exr_core_message;
  return bad_input(fmt::format("{}: cannot read the OpenEXR header ({}); the file is truncated "
                               "or corrupt, re-export it",
                               path.string(), why));
}

// libpng buffers a whole ancillary chunk (text, ICC profile, ...) at the length it declares: a
// 320-byte PNG declaring a 1.7 GB tEXt chunk made it allocate 1.7 GB (found by fuzz_photo). So
// the chunk list is walked first; a chunk other than IDAT (which libpng streams, and which a
// truncated download cuts: libpng reports that itself) may not reach past the end of the file.
Status check_png_chunk_lengths(const std::filesystem::path& path) {
  std::error_code ec;
  const std::uintmax_t file_size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in.seekg(8)) return {};
  std::uintmax_t pos = 8;
  for (int n = 0; n < 1000000; ++n) {
    std::array<unsigned char, 8> h{};
    if (!in.read(reinterpret_cast<char*>(h.data()), h.size())) return {};
    pos += h.size();
    const std::uint64_t length = std::uint64_t{h[0]} << 24 | std::uint64_t{h[1]} << 16 |
                                 std::uint64_t{h[2]} << 8 | std::uint64_t{h[3]};
    const std::string type(reinterpret_cast<const char*>(h.data() + 4), 4);
    if (type == "IEND") return {};
    if (type != "IDAT" && length + 4 > file_size - pos) {
      std::string printable;
      for (char c : type) printable += std::isalpha(static_cast<unsigned char>(c)) ? c : '?';
      return bad_input(fmt::format(
          "{}: the PNG chunk \"{}\" at byte {} declares {} bytes, more than the file holds ({} "
          "bytes); the file is truncated or corrupt, re-export it",
          path.string(), printable, pos - h.size(), length, file_size));
    }
    if (!in.seekg(static_cast<std::streamoff>(length + 4), std::ios::cur)) return {};
    pos += length + 4;
  }
  return {};
}

// The photo opened by the one reader its magic bytes name, its declared shape checked against
// the limits; nothing decoded yet. Shared by load_image and probe_image so `coif check` refuses
// exactly what `coif build` would.
struct OpenedImage {
  std::unique_ptr<OIIO::ImageInput> input;
  OIIO::ImageSpec spec;
  ImageFormat format = ImageFormat::Unknown;
};

Result<OpenedImage> open_checked(const std::filesystem::path& path,
                                 const LoadImageOptions& options) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return not_found(fmt::format("{}: no such file; check the path of the reference photo", name));
  }
  if (std::filesystem::is_directory(path, ec)) {
    return bad_input(fmt::format("{}: is a folder, not an image file", name));
  }

  std::array<std::uint8_t, 16> head{};
  std::size_t head_size = 0;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) return io_error(fmt::format("{}: cannot be opened for reading (permissions?)", name));
    in.read(reinterpret_cast<char*>(head.data()), head.size());
    head_size = static_cast<std::size_t>(in.gcount());
  }
  const ImageFormat format = detect_image_format(std::span(head.data(), head_size));
  const ImageFormat by_extension = format_from_extension(path);
  const char* plugin = oiio_format_name(format);
  if (!plugin) {
    if (format != ImageFormat::Unknown) {
      return bad_input(fmt::format(
          "{}: is a {} image, which Coif does not read; convert it to PNG, JPEG, TIFF or OpenEXR",
          name, to_string(format)));
    }
    if (oiio_format_name(by_extension)) {
      return bad_input(fmt::format(
          "{}: is not a valid {} file (its first bytes are not a {} signature); the file is "
          "corrupt or misnamed, re-export it",
          name, to_string(by_extension), to_string(by_extension)));
    }
    return bad_input(fmt::format(
        "{}: is not a PNG, JPEG, TIFF or OpenEXR image (unrecognised first bytes); convert it to "
        "one of those formats",
        name));
  }
  if (by_extension != ImageFormat::Unknown && by_extension != format) {
    log::warning("{}: named like a {} file but holds {} data; reading it as {}", name,
                 to_string(by_extension), to_string(format), to_string(format));
  }

  // A second line of defence inside OIIO's readers that honour it: no image buffer above what
  // our own limits allow (float pixels, all channels), plus a margin.
  const std::int64_t limit_mb =
      options.max_pixels * std::max(options.max_channels, 4) * 4 / (1024 * 1024) + 64;
  OIIO::attribute("limits:imagesize_MB", static_cast<int>(std::min<std::int64_t>(limit_mb, 1 << 30)));
  OIIO::attribute("limits:channels", 64);

  if (format == ImageFormat::OpenExr) {
    COIF_TRY(check_exr_attribute_sizes(path));
    COIF_TRY(check_exr_header(path, options));
  }
  if (format == ImageFormat::Png) COIF_TRY(check_png_chunk_lengths(path));

  // Only the plugin of the detected format: never let OIIO probe every reader it has.
  auto input = OIIO::ImageInput::create(plugin);
  if (!input) {
    return internal_error(fmt::format("{}: OpenImageIO has no {} reader: {}", name,
                                      to_string(format), oiio_error_text(OIIO::geterror())));
  }
  OIIO::ImageSpec config;
  OIIO::ImageSpec spec;
  if (!input->open(name, spec, config)) {
    return bad_input(fmt::format("{}: cannot read the {} header ({}); the file is truncated or "
                                 "corrupt, re-export it",
                                 name, to_string(format), oiio_error_text(input->geterror())));
  }

  // Every check on the declared shape happens here, before a single pixel is decoded.
  const std::int64_t w = spec.width, h = spec.height;
  if (w <= 0 || h <= 0 || spec.depth > 1) {
    return bad_input(fmt::format("{}: declares an invalid size {} x {} x {}; the file is corrupt",
                                 name, w, h, spec.depth));
  }
  if (w * h > options.max_pixels) return bad_input(too_many_pixels(name, w, h, options));
  if (spec.nchannels < 1 || spec.nchannels > options.max_channels) {
    return bad_input(fmt::format(
        "{}: has {} channels; Coif reads gray, gray + alpha, RGB or RGBA photos (at most {} "
        "channels): flatten the extra channels first",
        name, spec.nchannels, options.max_channels));
  }
  if (spec.deep) {
    return bad_input(fmt::format("{}: is a deep image; save a flat (non-deep) image instead", name));
  }
  return OpenedImage{std::move(input), std::move(spec), format};
}

}  // namespace

Result<ImageHeader> probe_image(const std::filesystem::path& path,
                                const LoadImageOptions& options) {
  auto opened = open_checked(path, options);
  if (!opened) return std::move(opened.error());
  opened->input->close();
  return ImageHeader{opened->format, opened->spec.width, opened->spec.height,
                     opened->spec.nchannels};
}

Result<Image> load_image(const std::filesystem::path& path, const LoadImageOptions& options) {
  const std::string name = path.string();
  auto opened = open_checked(path, options);
  if (!opened) return std::move(opened.error());
  auto& input = opened->input;
  const OIIO::ImageSpec& spec = opened->spec;
  const ImageFormat format = opened->format;
  const std::int64_t w = spec.width, h = spec.height;

  Image image = make_image(static_cast<int>(w), static_cast<int>(h), spec.nchannels,
                           spec.format.is_floating_point() ? ColorEncoding::Linear
                                                           : ColorEncoding::AsStored);
  if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
    return bad_input(fmt::format("{}: cannot decode the {} pixels ({}); the file is truncated "
                                 "or corrupt, re-export it",
                                 name, to_string(format), oiio_error_text(input->geterror())));
  }
  // Some decoders (libjpeg on a premature end of data) only warn and fill the rest; OIIO
  // records that as a pending error, which is as fatal for us as a failed read.
  if (input->has_error()) {
    return bad_input(fmt::format("{}: the {} data is damaged ({}); the file is truncated or "
                                 "corrupt, re-export it",
                                 name, to_string(format), oiio_error_text(input->geterror())));
  }
  input->close();

  for (float v : image.pixels) {
    if (!std::isfinite(v)) {
      return bad_input(fmt::format("{}: holds NaN or infinite pixel values; fix them in the "
                                   "image editor (e.g. clamp) and save again",
                                   name));
    }
  }

  const int orientation = spec.get_int_attribute("Orientation", 1);
  if (options.apply_orientation && orientation > 1 && orientation <= 8) {
    OIIO::ImageSpec fspec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT);
    fspec.attribute("Orientation", orientation);
    OIIO::ImageBuf src(fspec, image.pixels.data());
    OIIO::ImageBuf upright = OIIO::ImageBufAlgo::reorient(src);
    if (upright.has_error()) {
      return internal_error(fmt::format("{}: cannot apply EXIF orientation {}: {}", name,
                                        orientation, oiio_error_text(upright.geterror())));
    }
    const OIIO::ROI roi = upright.roi();
    Image rotated = make_image(roi.width(), roi.height(), image.channels, image.encoding);
    upright.get_pixels(roi, OIIO::TypeDesc::FLOAT, rotated.pixels.data());
    image = std::move(rotated);
  } else if (orientation < 1 || orientation > 8) {
    log::warning("{}: ignores an invalid EXIF orientation {}", name, orientation);
  }
  return image;
}

Status write_image(const Image& image, const std::filesystem::path& path,
                   const WriteImageOptions& options) {
  const std::string name = path.string();
  if (image.empty() || image.channels < 1 || image.channels > 4 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * image.channels) {
    return bad_input(fmt::format("{}: cannot write a malformed image ({} x {} x {})", name,
                                 image.width, image.height, image.channels));
  }
  const ImageFormat format = format_from_extension(path);
  const char* plugin = oiio_format_name(format);
  if (!plugin) {
    return bad_input(fmt::format("{}: unsupported extension; write .png, .jpg, .tif or .exr", name));
  }
  if (options.bits != 8 && options.bits != 16) {
    return bad_input(fmt::format("{}: {} bits per channel; use 8 or 16", name, options.bits));
  }
  OIIO::TypeDesc type = options.bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  if (format == ImageFormat::OpenExr) type = OIIO::TypeDesc::FLOAT;
  if (format == ImageFormat::Jpeg) {
    type = OIIO::TypeDesc::UINT8;
    if (image.channels != 1 && image.channels != 3) {
      return bad_input(fmt::format("{}: JPEG holds gray or RGB, not {} channels; write PNG", name,
                                   image.channels));
    }
  }
  OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
  if (format == ImageFormat::Jpeg) {
    const int q = std::clamp(options.jpeg_quality, 1, 100);
    spec.attribute("Compression", fmt::format("jpeg:{}", q));
    spec.attribute("CompressionQuality", q);
  }
  if (options.orientation != 1) spec.attribute("Orientation", options.orientation);
  return detail::write_atomically(path, plugin, spec, image.pixels.data());
}

Image resize_image(const Image& image, int width, int height) {
  if (image.empty() || width <= 0 || height <= 0) return {};
  Image out = make_image(width, height, image.channels, image.encoding);
  const cv::Mat src(image.height, image.width, CV_32FC(image.channels),
                    const_cast<float*>(image.pixels.data()));
  cv::Mat dst(height, width, CV_32FC(image.channels), out.pixels.data());
  const bool shrinks = width < image.width || height < image.height;
  cv::resize(src, dst, dst.size(), 0, 0, shrinks ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

}  // namespace coif::imaging
