// parameters.growth.length_jitter: read, written, validated with its JSON path, and handed to
// growth with the project's growth seed.
#include "coif/growth/growth_settings.h"

#include <gtest/gtest.h>

#include "coif/project/project_io.h"
#include "coif/project/validate.h"

namespace coif::growth {
namespace {

TEST(GrowthSettings, LengthJitterRoundTripsAndReachesGrowth) {
  project::Document d;
  EXPECT_DOUBLE_EQ(d.parameters.growth.length_jitter, 0.12);  // feathered by default
  d.parameters.growth.length_jitter = 0.3;
  d.seeds.project = 77;
  const std::string json = project::to_json(d);
  EXPECT_NE(json.find("\"length_jitter\": 0.3"), std::string::npos) << json;
  auto back = project::parse_project(json, "p.coif");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_DOUBLE_EQ(back->parameters.growth.length_jitter, 0.3);
  auto s = growth_settings(*back);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_DOUBLE_EQ(s->grow.length_jitter, 0.3);
  EXPECT_EQ(s->grow.seed, project::growth_seed(*back));
  EXPECT_EQ(s->grow.seed, s->follicles.seed);
}

TEST(GrowthSettings, LengthJitterOutOfRangeNamesTheField) {
  for (double bad : {-0.1, 1.0, 2.0}) {
    project::Document d;
    d.parameters.growth.length_jitter = bad;
    const Status st = project::validate(d);
    ASSERT_FALSE(st) << bad;
    EXPECT_NE(st.error().message.find("parameters.growth.length_jitter"), std::string::npos)
        << st.error().message;
    EXPECT_NE(st.error().message.find("fraction"), std::string::npos) << st.error().message;
  }
  project::Document ok;
  ok.parameters.growth.length_jitter = 0.0;
  EXPECT_TRUE(project::validate(ok));
}

}  // namespace
}  // namespace coif::growth
