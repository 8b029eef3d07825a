// The JSON nesting limit (core/json_depth.h) at its boundary, through the project reader: the
// limit itself is accepted, one more level is refused with the depth, the limit and the place;
// brackets inside strings (escaped quotes included) do not count.
#include <gtest/gtest.h>

#include <string>

#include "coif/core/json_depth.h"
#include "coif/project/project_io.h"

namespace coif {
namespace {

// A project whose unknown key "x" nests so the whole text is `depth` levels deep.
std::string project_nested(int depth) {
  return R"({"format": "coif-project", "version": "1.0", "x": )" + std::string(depth - 1, '[') +
         std::string(depth - 1, ']') + "}";
}

TEST(JsonDepth, LimitAcceptedOneMoreRefused) {
  auto ok = project::parse_project(project_nested(kMaxJsonDepth), "deep.coif");
  EXPECT_TRUE(ok) << ok.error().message;
  auto refused = project::parse_project(project_nested(kMaxJsonDepth + 1), "deep.coif");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().kind, ErrorKind::BadInput);
  const std::string& m = refused.error().message;
  EXPECT_NE(m.find("deep.coif: "), std::string::npos) << m;
  EXPECT_NE(m.find("nested 129 levels deep, deeper than the limit of 128"), std::string::npos) << m;
  // The 129th bracket (the first of "x" is the 2nd): 50 characters of prefix, then 127 brackets.
  EXPECT_NE(m.find("line 1, column 178:"), std::string::npos) << m;
}

TEST(JsonDepth, StringsAndEscapesDoNotCount) {
  const std::string brackets = R"("[[[[\"{{{{\\")";  // a string holding brackets and escapes
  const JsonDepth d = scan_json_depth("[" + brackets + ", [" + brackets + "]]", 2);
  EXPECT_EQ(d.max_depth, 2);
  EXPECT_FALSE(d.too_deep());
  const JsonDepth over = scan_json_depth("{\n  \"a\": [[1]]\n}", 2);
  EXPECT_EQ(over.max_depth, 3);
  ASSERT_TRUE(over.too_deep());
  EXPECT_EQ(over.line, 2);
  EXPECT_EQ(over.column, 9);
}

}  // namespace
}  // namespace coif
