#include "coif/io/cy_hair.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "bytes.h"
#include "coif/core/log.h"
#include "coif/io/atomic_file.h"
#include "coif/version.h"

namespace coif::io {
using namespace detail;

namespace {

std::string default_info(const FileFrame& f) {
  return fmt::format("Coif {}: 1 unit = {} cm, +{} up", COIF_VERSION_STRING, f.cm_per_unit,
                     f.up == UpAxis::Y ? 'y' : 'z');
}

std::string flag_names(std::uint32_t flags) {
  std::string s;
  const char* names[] = {"segments", "points", "thickness", "transparency", "colour"};
  for (int i = 0; i < 5; ++i)
    if (flags & (1u << i)) s += (s.empty() ? "" : ", ") + std::string(names[i]);
  return s.empty() ? "none" : s;
}

}  // namespace

Result<std::vector<std::uint8_t>> encode_cy_hair(const Strands& s, const ExportOptions& options) {
  const FileFrame& frame = options.hair_frame;
  const std::size_t S = s.strand_count(), P = s.point_count();
  bool uniform = true;
  for (std::size_t i = 0; i < S; ++i) {
    if (s.points_in(i) > 65536)
      return bad_input(fmt::format(
          "strand {} has {} points, but .hair stores point counts as 16-bit numbers (at most "
          "65536 points a strand); resample the strands or export .gltf or .usda",
          i, s.points_in(i)));
    uniform = uniform && s.points_in(i) == s.points_in(0);
  }

  std::uint32_t flags = kCyHairPointsBit | kCyHairThicknessBit;
  if (!uniform) flags |= kCyHairSegmentsBit;
  if (!s.color.empty()) flags |= kCyHairColorBit;

  std::vector<std::uint8_t> out;
  out.reserve(kCyHairHeaderBytes + 2 * S + 28 * P);
  out.insert(out.end(), {'H', 'A', 'I', 'R'});
  put_u32(out, static_cast<std::uint32_t>(S));
  put_u32(out, static_cast<std::uint32_t>(P));
  put_u32(out, flags);
  put_u32(out, uniform && S > 0 ? static_cast<std::uint32_t>(s.points_in(0) - 1) : 0u);
  put_f32(out, P > 0 ? 2.0f * s.radius[0] / frame.cm_per_unit : 0.0f);  // default thickness
  put_f32(out, 0.0f);                                                    // default transparency
  const glm::vec3 c0 = s.color.empty() ? glm::vec3(0.0f) : s.color[0];
  put_f32(out, c0.x);
  put_f32(out, c0.y);
  put_f32(out, c0.z);
  std::string info = options.hair_file_info.empty() ? default_info(frame) : options.hair_file_info;
  info.resize(87);  // the 88th byte stays NUL so readers can treat the field as a C string
  out.insert(out.end(), info.begin(), info.end());
  out.push_back(0);

  if (flags & kCyHairSegmentsBit)
    for (std::size_t i = 0; i < S; ++i) put_u16(out, static_cast<std::uint16_t>(s.points_in(i) - 1));
  for (const glm::vec3& p : s.positions) {
    const glm::vec3 q = from_coif(p, frame);
    put_f32(out, q.x);
    put_f32(out, q.y);
    put_f32(out, q.z);
  }
  for (float r : s.radius) put_f32(out, 2.0f * r / frame.cm_per_unit);
  for (const glm::vec3& c : s.color) {
    put_f32(out, c.x);
    put_f32(out, c.y);
    put_f32(out, c.z);
  }
  return out;
}

Result<Strands> decode_cy_hair(std::span<const std::uint8_t> b, const std::string& what,
                               const ImportOptions& options) {
  const FileFrame& frame = options.hair_frame;
  if (b.size() < kCyHairHeaderBytes)
    return bad_input(fmt::format("{}: the file is {} bytes, shorter than the 128-byte .hair header: "
                                 "the file is truncated or is not a .hair file",
                                 what, b.size()));
  if (std::memcmp(b.data(), "HAIR", 4) != 0)
    return bad_input(what + ": does not start with \"HAIR\": not a Cem Yuksel .hair file");
  const std::uint64_t S = get_u32(b, 4), P = get_u32(b, 8);
  const std::uint32_t flags = get_u32(b, 12);
  const std::uint32_t default_segments = get_u32(b, 16);
  const float default_thickness = get_f32(b, 20);
  if (!(flags & kCyHairPointsBit))
    return bad_input(fmt::format("{}: the header's flags (0x{:x}: {}) say the file has no points "
                                 "array, so it holds no hair geometry",
                                 what, flags, flag_names(flags)));
  if (flags >> 5)
    log::warning("{}: reserved header flag bits 0x{:x} are set; ignoring them", what, flags & ~31u);

  std::uint64_t need = kCyHairHeaderBytes;
  if (flags & kCyHairSegmentsBit) need += 2 * S;
  need += 12 * P;
  if (flags & kCyHairThicknessBit) need += 4 * P;
  if (flags & kCyHairTransparencyBit) need += 4 * P;
  if (flags & kCyHairColorBit) need += 12 * P;
  if (b.size() < need)
    return bad_input(fmt::format("{}: declares {} strands and {} points (arrays: {}), which need {} "
                                 "bytes, but the file ends at byte {}: the file is truncated",
                                 what, S, P, flag_names(flags), need, b.size()));
  if (b.size() > need)
    log::warning("{}: {} bytes after the last array are ignored", what, b.size() - need);

  // Strand lengths, checked against the point count before anything is allocated from them.
  // (Without a segments array S is not bounded by the file size, so check S * length == P
  // before allocating S counts.)
  std::size_t at = kCyHairHeaderBytes;
  std::vector<std::uint32_t> counts;
  if (flags & kCyHairSegmentsBit) {
    counts.resize(S);
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < S; ++i, at += 2) total += counts[i] = get_u16(b, at) + 1u;
    if (total != P)
      return bad_input(fmt::format("{}: the segments array adds up to {} points but the header "
                                   "declares {}: the file is damaged",
                                   what, total, P));
  } else {
    const std::uint64_t total = S * (std::uint64_t{default_segments} + 1);
    if (total != P)
      return bad_input(fmt::format("{}: without a segments array every strand has the default {} "
                                   "segments, so {} strands need {} points, but the header declares {}",
                                   what, default_segments, S, total, P));
    counts.assign(S, default_segments + 1);
  }

  const std::size_t points_at = at;
  const std::size_t thickness_at = points_at + 12 * P;
  const std::size_t transparency_at = thickness_at + ((flags & kCyHairThicknessBit) ? 4 * P : 0);
  const std::size_t color_at = transparency_at + ((flags & kCyHairTransparencyBit) ? 4 * P : 0);
  const bool has_color = flags & kCyHairColorBit;

  Strands s;
  std::size_t dropped = 0;
  std::uint64_t first = 0;
  for (std::size_t i = 0; i < S; first += counts[i], ++i) {
    if (counts[i] < 2) {
      ++dropped;
      continue;
    }
    for (std::uint64_t p = first; p < first + counts[i]; ++p) {
      const std::size_t q = points_at + 12 * p;
      s.positions.push_back(to_coif({get_f32(b, q), get_f32(b, q + 4), get_f32(b, q + 8)}, frame));
      const float thickness =
          (flags & kCyHairThicknessBit) ? get_f32(b, thickness_at + 4 * p) : default_thickness;
      s.radius.push_back(0.5f * thickness * frame.cm_per_unit);
      if (has_color) {
        const std::size_t c = color_at + 12 * p;
        s.color.push_back({get_f32(b, c), get_f32(b, c + 4), get_f32(b, c + 8)});
      }
    }
    s.offsets.push_back(static_cast<std::uint32_t>(s.positions.size()));
  }
  if (dropped)
    log::warning("{}: dropped {} strands of a single point (Coif strands need 2 or more)", what, dropped);
  COIF_TRY(validate(s, what));
  return s;
}

Status write_cy_hair(const Strands& strands, const std::filesystem::path& path,
                     const ExportOptions& options) {
  auto bytes = encode_cy_hair(strands, options);
  if (!bytes) return bytes.error().prepend(path.string());
  return write_file_atomic(path, *bytes);
}

Result<Strands> read_cy_hair(const std::filesystem::path& path, const ImportOptions& options) {
  auto bytes = read_file(path, options.max_file_bytes);
  COIF_TRY(bytes);
  return decode_cy_hair(*bytes, path.string(), options);
}

}  // namespace coif::io
