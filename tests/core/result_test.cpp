#include "coif/core/result.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace coif {
namespace {

Result<int> parse_positive(int v) {
  if (v <= 0) return bad_input("value: expected a positive number, got " + std::to_string(v));
  return v;
}

Result<int> doubled(int v) {
  auto r = parse_positive(v);
  COIF_TRY(r);
  return *r * 2;
}

TEST(Result, HoldsValueOrError) {
  auto ok = parse_positive(3);
  ASSERT_TRUE(ok);
  EXPECT_EQ(*ok, 3);
  auto bad = parse_positive(-1);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().kind, ErrorKind::BadInput);
  EXPECT_NE(bad.error().message.find("got -1"), std::string::npos);
}

TEST(Result, TryPropagatesTheFirstError) {
  EXPECT_EQ(*doubled(4), 8);
  auto r = doubled(0);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "value: expected a positive number, got 0");
}

TEST(Result, MoveOnlyValues) {
  Result<std::unique_ptr<int>> r(std::make_unique<int>(7));
  ASSERT_TRUE(r);
  std::unique_ptr<int> p = std::move(r).value();
  EXPECT_EQ(*p, 7);
}

TEST(Result, VoidStatusAndPrepend) {
  Status ok;
  EXPECT_TRUE(ok);
  Status bad = not_found("no such file");
  ASSERT_FALSE(bad);
  bad.error().prepend("photo.jpg");
  EXPECT_EQ(bad.error().message, "photo.jpg: no such file");
  EXPECT_EQ(to_string(ErrorKind::Internal), "internal error");
}

}  // namespace
}  // namespace coif
