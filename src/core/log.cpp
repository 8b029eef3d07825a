#include "coif/core/log.h"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>

namespace coif::log {
namespace {

std::atomic<Level> g_level{Level::Info};
std::mutex g_mutex;

void default_sink(Level level, std::string_view message) {
  // Info is the normal voice of the program and goes unlabelled; the rest say what they are.
  std::string line = "coif: ";
  if (level != Level::Info) line.append(to_string(level)).append(": ");
  line.append(message).append("\n");
  std::fputs(line.c_str(), stderr);
}

Sink& sink_ref() {
  static Sink sink = default_sink;
  return sink;
}

}  // namespace

std::string_view to_string(Level level) {
  switch (level) {
    case Level::Debug: return "debug";
    case Level::Info: return "info";
    case Level::Warning: return "warning";
    case Level::Error: return "error";
    case Level::Off: return "off";
  }
  return "?";
}

bool parse_level(std::string_view text, Level& r_level) {
  if (text == "debug") r_level = Level::Debug;
  else if (text == "info") r_level = Level::Info;
  else if (text == "warning" || text == "warn") r_level = Level::Warning;
  else if (text == "error") r_level = Level::Error;
  else if (text == "off") r_level = Level::Off;
  else return false;
  return true;
}

void set_level(Level level) { g_level.store(level); }
Level level() { return g_level.load(); }

Sink set_sink(Sink sink) {
  std::lock_guard lock(g_mutex);
  Sink previous = std::move(sink_ref());
  sink_ref() = sink ? std::move(sink) : Sink(default_sink);
  return previous;
}

void write(Level level, std::string_view message) {
  if (level < g_level.load() || level == Level::Off) return;
  std::lock_guard lock(g_mutex);
  sink_ref()(level, message);
}

ScopedCapture::ScopedCapture() {
  // The sink runs under g_mutex, so appending here needs no lock of its own.
  previous_ = set_sink([this](Level level, std::string_view message) {
    text_.append(to_string(level)).append(": ").append(message).append("\n");
    if (level != Level::Off) ++counts_[static_cast<int>(level)];
  });
}

ScopedCapture::~ScopedCapture() { set_sink(std::move(previous_)); }

}  // namespace coif::log
