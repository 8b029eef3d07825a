#include "coif/io/usd_curves.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "sample_strands.h"

namespace coif::io {
namespace {

// The numbers of the array that follows `key = [` in the .usda text (parentheses and commas
// are separators), parsed with strtof so the exactness of the printed floats is tested too.
std::vector<float> array_after(const std::string& text, const std::string& key) {
  const auto at = text.find(key + " = [");
  if (at == std::string::npos) return {};
  const auto end = text.find(']', at + key.size() + 4);  // past the key's own "[]"
  std::vector<float> out;
  const char* p = text.c_str() + at + key.size() + 4;
  const char* stop = text.c_str() + end;
  while (p < stop) {
    if (*p == '(' || *p == ')' || *p == ',' || *p == ' ') { ++p; continue; }
    char* next = nullptr;
    out.push_back(std::strtof(p, &next));
    if (next == p) return {};  // not a number: fail the comparison
    p = next;
  }
  return out;
}

TEST(UsdCurves, StageMetadataAndCurveSchema) {
  const std::string t = encode_usda_curves(test::sample_strands(3));
  EXPECT_EQ(t.rfind("#usda 1.0\n", 0), 0u);
  for (const char* needle : {"upAxis = \"Y\"", "metersPerUnit = 0.01", "defaultPrim = \"hair\"",
                             "def BasisCurves \"hair\"", "uniform token type = \"linear\"",
                             "uniform token wrap = \"nonperiodic\"", "interpolation = \"vertex\""})
    EXPECT_NE(t.find(needle), std::string::npos) << needle;
  EXPECT_EQ(t.find("displayColor"), std::string::npos);
  EXPECT_NE(encode_usda_curves(test::sample_strands(3, true)).find("color3f[] primvars:displayColor"),
            std::string::npos);
}

TEST(UsdCurves, ArraysReadBackExactly) {
  const Strands s = test::sample_strands(6, true);
  const std::string t = encode_usda_curves(s);
  const auto counts = array_after(t, "int[] curveVertexCounts");
  ASSERT_EQ(counts.size(), s.strand_count());
  for (std::size_t i = 0; i < counts.size(); ++i) EXPECT_EQ(counts[i], static_cast<float>(s.points_in(i)));
  const auto points = array_after(t, "point3f[] points");
  ASSERT_EQ(points.size(), 3 * s.point_count());
  for (std::size_t p = 0; p < s.point_count(); ++p)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(points[3 * p + c], s.positions[p][c]) << "point " << p;
  const auto widths = array_after(t, "float[] widths");
  ASSERT_EQ(widths.size(), s.point_count());
  for (std::size_t p = 0; p < s.point_count(); ++p) ASSERT_EQ(widths[p], 2.0f * s.radius[p]);
  const auto colors = array_after(t, "color3f[] primvars:displayColor");
  ASSERT_EQ(colors.size(), 3 * s.point_count());
  EXPECT_EQ(colors[4], s.color[1].y);

  // The extent bounds every point, grown by half the widest fibre.
  const auto extent = array_after(t, "float3[] extent");
  ASSERT_EQ(extent.size(), 6u);
  for (const glm::vec3& p : s.positions)
    for (int c = 0; c < 3; ++c) {
      EXPECT_LE(extent[c], p[c]);
      EXPECT_GE(extent[3 + c], p[c]);
    }
}

TEST(UsdCurves, WriteProducesTheSameTextOnDisk) {
  const auto dir = test::scratch_dir("usda");
  const Strands s = test::sample_strands(2);
  ASSERT_TRUE(write_usda_curves(s, dir / "hair.usda"));
  std::ifstream in(dir / "hair.usda");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), encode_usda_curves(s));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace coif::io
