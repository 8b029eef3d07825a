#include "coif/io/usc_data.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "bytes.h"
#include "coif/core/log.h"
#include "coif/io/atomic_file.h"

namespace coif::io {
using namespace detail;

Result<std::vector<std::uint8_t>> encode_usc_data(const Strands& s, const ExportOptions& options) {
  constexpr auto kMax = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  if (s.strand_count() > kMax)
    return bad_input(fmt::format("{} strands do not fit .data's 32-bit signed strand count", s.strand_count()));
  std::vector<std::uint8_t> out;
  out.reserve(4 + 4 * s.strand_count() + 12 * s.point_count());
  put_i32(out, static_cast<std::int32_t>(s.strand_count()));
  for (std::size_t i = 0; i < s.strand_count(); ++i) {
    put_i32(out, static_cast<std::int32_t>(s.points_in(i)));
    for (const glm::vec3& p : s.strand_positions(i)) {
      const glm::vec3 q = from_coif(p, options.data_frame);
      put_f32(out, q.x);
      put_f32(out, q.y);
      put_f32(out, q.z);
    }
  }
  return out;
}

Result<Strands> decode_usc_data(std::span<const std::uint8_t> b, const std::string& what,
                                const ImportOptions& options) {
  const std::size_t size = b.size();
  if (size < 4)
    return bad_input(fmt::format("{}: the file is {} bytes, too short for the strand count: the file "
                                 "is truncated or is not a USC-HairSalon .data file",
                                 what, size));
  const std::int32_t declared = get_i32(b, 0);
  if (declared < 0)
    return bad_input(fmt::format("{}: declares {} strands (a negative count): not a USC-HairSalon "
                                 ".data file, or a damaged one",
                                 what, declared));
  const std::size_t S = static_cast<std::size_t>(declared);

  Strands s;
  // Every strand needs at least its 4-byte count, which bounds what a lying header can make us
  // reserve.
  const std::size_t plausible = std::min(S, (size - 4) / 4);
  s.offsets.reserve(plausible + 1);
  std::size_t at = 4, dropped = 0;
  for (std::size_t i = 0; i < S; ++i) {
    if (size - at < 4)
      return bad_input(fmt::format("{}: declares {} strands but the file ends after {} (byte {} of "
                                   "{}): the file is truncated",
                                   what, S, i, at, size));
    const std::int32_t n = get_i32(b, at);
    at += 4;
    if (n < 0)
      return bad_input(fmt::format("{}: strand {} declares {} points (a negative count) at byte {}: "
                                   "the file is damaged",
                                   what, i, n, at - 4));
    if (static_cast<std::uint64_t>(n) * 12 > size - at)
      return bad_input(fmt::format("{}: strand {} of {} declares {} points ({} bytes) but only {} "
                                   "bytes remain (byte {} of {}): the file is truncated",
                                   what, i, S, n, std::uint64_t(n) * 12, size - at, at, size));
    if (n < 2) {
      ++dropped;
      at += 12 * static_cast<std::size_t>(n);
      continue;
    }
    for (std::int32_t p = 0; p < n; ++p, at += 12) {
      s.positions.push_back(
          to_coif({get_f32(b, at), get_f32(b, at + 4), get_f32(b, at + 8)}, options.data_frame));
      s.radius.push_back(options.default_radius_cm);
    }
    s.offsets.push_back(static_cast<std::uint32_t>(s.positions.size()));
  }
  if (at != size) log::warning("{}: {} bytes after the last strand are ignored", what, size - at);
  if (dropped)
    log::warning("{}: dropped {} of {} strands with fewer than 2 points (bald scalp samples)", what,
                 dropped, S);
  COIF_TRY(validate(s, what));
  return s;
}

Status write_usc_data(const Strands& strands, const std::filesystem::path& path,
                      const ExportOptions& options) {
  auto bytes = encode_usc_data(strands, options);
  if (!bytes) return bytes.error().prepend(path.string());
  return write_file_atomic(path, *bytes);
}

Result<Strands> read_usc_data(const std::filesystem::path& path, const ImportOptions& options) {
  auto bytes = read_file(path, options.max_file_bytes);
  COIF_TRY(bytes);
  return decode_usc_data(*bytes, path.string(), options);
}

}  // namespace coif::io
