#include "coif/io/usd_curves.h"

#include <fmt/format.h>
#include <glm/common.hpp>

#include <algorithm>
#include <iterator>
#include <limits>

#include "coif/io/atomic_file.h"
#include "coif/version.h"

namespace coif::io {

namespace {

// fmt's "{}" prints a float in the shortest form that parses back to the same float (so the
// text is lossless), but as "1e-05" or "3": USD's parser accepts both.
// A fmt::memory_buffer rather than a std::string: formatting into it is several times faster
// for the millions of numbers of a full head of hair.
void append_vec3_array(fmt::memory_buffer& out, const std::vector<glm::vec3>& v) {
  auto it = std::back_inserter(out);
  out.push_back('[');
  for (std::size_t i = 0; i < v.size(); ++i)
    fmt::format_to(it, "{}({}, {}, {})", i ? ", " : "", v[i].x, v[i].y, v[i].z);
  out.push_back(']');
}

void append(fmt::memory_buffer& out, std::string_view s) { out.append(s); }

}  // namespace

std::string encode_usda_curves(const Strands& s) {
  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  fmt::format_to(it,
                 "#usda 1.0\n"
                 "(\n"
                 "    defaultPrim = \"hair\"\n"
                 "    doc = \"Coif {} hair: {} strands, {} points\"\n"
                 "    metersPerUnit = 0.01\n"
                 "    upAxis = \"Y\"\n"
                 ")\n\n"
                 "def BasisCurves \"hair\"\n"
                 "{{\n"
                 "    uniform token type = \"linear\"\n"
                 "    uniform token wrap = \"nonperiodic\"\n",
                 COIF_VERSION_STRING, s.strand_count(), s.point_count());

  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  float max_width = 0.0f;
  for (std::size_t p = 0; p < s.point_count(); ++p) {
    lo = glm::min(lo, s.positions[p]);
    hi = glm::max(hi, s.positions[p]);
    max_width = std::max(max_width, 2.0f * s.radius[p]);
  }
  // USD's extent of curves includes half the widest width on every side.
  if (s.point_count() == 0) lo = hi = glm::vec3(0.0f);
  lo -= glm::vec3(0.5f * max_width);
  hi += glm::vec3(0.5f * max_width);
  append(out, "    float3[] extent = ");
  append_vec3_array(out, {lo, hi});
  append(out, "\n    int[] curveVertexCounts = [");
  for (std::size_t i = 0; i < s.strand_count(); ++i) fmt::format_to(it, "{}{}", i ? ", " : "", s.points_in(i));
  append(out, "]\n    point3f[] points = ");
  append_vec3_array(out, s.positions);
  append(out, "\n    float[] widths = [");
  for (std::size_t p = 0; p < s.point_count(); ++p) fmt::format_to(it, "{}{}", p ? ", " : "", 2.0f * s.radius[p]);
  append(out, "] (\n        interpolation = \"vertex\"\n    )\n");
  if (!s.color.empty()) {
    append(out, "    color3f[] primvars:displayColor = ");
    append_vec3_array(out, s.color);
    append(out, " (\n        interpolation = \"vertex\"\n    )\n");
  }
  append(out, "}\n");
  return fmt::to_string(out);
}

Status write_usda_curves(const Strands& strands, const std::filesystem::path& path,
                         const ExportOptions&) {
  const std::string text = encode_usda_curves(strands);
  return write_file_atomic(
      path, {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}

}  // namespace coif::io
