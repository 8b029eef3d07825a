#include "coif/core/progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace coif {
namespace {

class RecordingProgress final : public Progress {
 public:
  std::vector<std::string> events;
  void begin(std::string_view stage) override { events.push_back("begin " + std::string(stage)); }
  void update(double f) override { events.push_back("update " + std::to_string(int(f * 100))); }
  void end() override { events.push_back("end"); }
};

TEST(Progress, StageScopeBalancesBeginAndEnd) {
  RecordingProgress p;
  {
    ProgressStage stage(p, "field solve");
    stage.update(0.5);
  }
  EXPECT_EQ(p.events, (std::vector<std::string>{"begin field solve", "update 50", "end"}));
}

TEST(Progress, CancelIsSeenByTheStage) {
  RecordingProgress p;
  ProgressStage stage(p, "growth");
  EXPECT_FALSE(stage.cancelled());
  p.request_cancel();
  EXPECT_TRUE(stage.cancelled());
  p.reset_cancel();
  EXPECT_FALSE(stage.cancelled());
}

TEST(Progress, TerminalProgressOnAFileWritesOneLinePerStage) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    TerminalProgress p(f);
    p.begin("voxelize");
    for (int i = 0; i <= 100; ++i) p.update(i / 100.0);
    p.end();
  }
  std::rewind(f);
  char buf[256] = {};
  const size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  const std::string text(buf, n);
  EXPECT_EQ(text.rfind("coif: voxelize done in ", 0), 0u) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
}

}  // namespace
}  // namespace coif
