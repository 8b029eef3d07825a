#pragma once
// Leveled messages (in the manner of polyscope's messages.h). One process-wide sink, replaceable
// so the GUI can show messages in a panel and tests can capture them or turn errors into failures.
#include <fmt/format.h>
#include <functional>
#include <string>
#include <string_view>

namespace coif::log {

enum class Level { Debug = 0, Info = 1, Warning = 2, Error = 3, Off = 4 };

std::string_view to_string(Level level);
/// Parses "debug", "info", "warning"/"warn", "error", "off"; false when the text is none of them.
bool parse_level(std::string_view text, Level& r_level);

using Sink = std::function<void(Level, std::string_view message)>;

/// Messages below this level are dropped before formatting reaches the sink.
void set_level(Level level);
Level level();

/// Replaces the sink (nullptr restores the default, which writes "coif: warning: ..." to stderr).
/// Returns the previous sink. Thread-safe: messages from parallel loops are serialised.
Sink set_sink(Sink sink);

void write(Level level, std::string_view message);

inline bool enabled(Level l) { return l >= level(); }

template <class... Args>
void debug(fmt::format_string<Args...> pattern, Args&&... args) {
  if (enabled(Level::Debug)) write(Level::Debug, fmt::format(pattern, std::forward<Args>(args)...));
}
template <class... Args>
void info(fmt::format_string<Args...> pattern, Args&&... args) {
  if (enabled(Level::Info)) write(Level::Info, fmt::format(pattern, std::forward<Args>(args)...));
}
template <class... Args>
void warning(fmt::format_string<Args...> pattern, Args&&... args) {
  if (enabled(Level::Warning)) write(Level::Warning, fmt::format(pattern, std::forward<Args>(args)...));
}
template <class... Args>
void error(fmt::format_string<Args...> pattern, Args&&... args) {
  if (enabled(Level::Error)) write(Level::Error, fmt::format(pattern, std::forward<Args>(args)...));
}

/// Captures every message while alive (tests, the GUI's message panel).
class ScopedCapture {
 public:
  ScopedCapture();
  ~ScopedCapture();
  ScopedCapture(const ScopedCapture&) = delete;
  ScopedCapture& operator=(const ScopedCapture&) = delete;
  const std::string& text() const { return text_; }
  int count(Level level) const { return counts_[static_cast<int>(level)]; }

 private:
  Sink previous_;
  std::string text_;
  int counts_[4] = {0, 0, 0, 0};
};

}  // namespace coif::log
