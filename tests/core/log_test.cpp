#include "coif/core/log.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace coif::log {
namespace {

TEST(Log, LevelsFilterBeforeTheSink) {
  const Level saved = level();
  ScopedCapture capture;
  set_level(Level::Warning);
  info("dropped {}", 1);
  warning("kept {}", 2);
  error("kept {}", 3);
  set_level(saved);
  EXPECT_EQ(capture.count(Level::Info), 0);
  EXPECT_EQ(capture.count(Level::Warning), 1);
  EXPECT_EQ(capture.count(Level::Error), 1);
  EXPECT_EQ(capture.text(), "warning: kept 2\nerror: kept 3\n");
}

TEST(Log, ParseLevel) {
  Level l = Level::Off;
  EXPECT_TRUE(parse_level("debug", l));
  EXPECT_EQ(l, Level::Debug);
  EXPECT_TRUE(parse_level("warn", l));
  EXPECT_EQ(l, Level::Warning);
  EXPECT_FALSE(parse_level("loud", l));
  EXPECT_EQ(l, Level::Warning);
}

TEST(Log, ConcurrentMessagesAreAllDelivered) {
  ScopedCapture capture;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([] {
      for (int i = 0; i < 250; ++i) warning("message {}", i);
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(capture.count(Level::Warning), 1000);
}

TEST(Log, CaptureRestoresThePreviousSink) {
  ScopedCapture outer;
  {
    ScopedCapture inner;
    warning("inner");
    EXPECT_EQ(inner.count(Level::Warning), 1);
  }
  warning("outer");
  EXPECT_EQ(outer.count(Level::Warning), 1);
  EXPECT_EQ(outer.text(), "warning: outer\n");
}

}  // namespace
}  // namespace coif::log
