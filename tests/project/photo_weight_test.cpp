// views[i].photo_weight (issue 13): read, written only when set, validated with its JSON path
// and range.
#include <gtest/gtest.h>

#include "coif/project/project_io.h"
#include "test_util.h"

namespace coif::project {
namespace {

TEST(PhotoWeight, DefaultIsNotWrittenAndASetWeightRoundTrips) {
  Document d = test::sample_document();
  ASSERT_GE(d.views.size(), 2u);
  EXPECT_EQ(d.views[0].photo_weight, kDefaultPhotoWeight);
  const std::string plain = to_json(d);
  EXPECT_EQ(plain.find("photo_weight"), std::string::npos) << "the default stays implicit";
  d.views[1].photo_weight = 0.25;
  d.views[0].photo_weight = 0.0;
  const std::string text = to_json(d);
  auto back = parse_project(text);
  ASSERT_TRUE(back.has_value()) << back.error().message;
  EXPECT_EQ(back->views[0].photo_weight, 0.0);
  EXPECT_EQ(back->views[1].photo_weight, 0.25);
  EXPECT_EQ(to_json(*back), text);
}

TEST(PhotoWeight, OutOfRangeOrNotANumberIsAnErrorNamingThePathAndTheRange) {
  test::Json j = test::Json::parse(to_json(test::sample_document()));
  j["views"][1]["photo_weight"] = 25;
  auto r = parse_project(j.dump(), "hair.coif");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("views[1].photo_weight"), std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("from 0 to 20"), std::string::npos) << r.error().message;
  j["views"][1]["photo_weight"] = -0.5;
  EXPECT_FALSE(parse_project(j.dump()).has_value());
  j["views"][1]["photo_weight"] = "strong";
  r = parse_project(j.dump());
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("views[1].photo_weight"), std::string::npos)
      << r.error().message;
  j["views"][1]["photo_weight"] = 20;
  EXPECT_TRUE(parse_project(j.dump()).has_value()) << "the range's ends are allowed";
}

}  // namespace
}  // namespace coif::project
