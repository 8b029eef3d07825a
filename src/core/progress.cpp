#include "coif/core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

namespace coif {
namespace {

double now_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::mutex g_draw_mutex;

}  // namespace

Progress& null_progress() {
  static NullProgress progress;
  return progress;
}

TerminalProgress::TerminalProgress(std::FILE* out) : out_(out), is_tty_(isatty(fileno(out)) != 0) {}

void TerminalProgress::begin(std::string_view stage) {
  stage_ = stage;
  start_seconds_ = now_seconds();
  last_percent_.store(-1);
  last_draw_seconds_.store(-1.0);
  if (is_tty_) draw(0.0, false);
}

void TerminalProgress::update(double fraction) {
  if (!is_tty_) return;
  const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0);
  const double t = now_seconds();
  // Redraw only when the bar visibly changes and not faster than 20 Hz: parallel loops call this
  // from many threads and a terminal is slow.
  if (percent == last_percent_.load(std::memory_order_relaxed)) return;
  if (t - last_draw_seconds_.load(std::memory_order_relaxed) < 0.05) return;
  last_percent_.store(percent, std::memory_order_relaxed);
  last_draw_seconds_.store(t, std::memory_order_relaxed);
  draw(fraction, false);
}

void TerminalProgress::end() { draw(1.0, true); }

void TerminalProgress::draw(double fraction, bool final) {
  std::lock_guard lock(g_draw_mutex);
  const double elapsed = now_seconds() - start_seconds_;
  if (!is_tty_) {
    if (final) std::fprintf(out_, "coif: %s done in %.2f s\n", stage_.c_str(), elapsed);
    std::fflush(out_);
    return;
  }
  constexpr int width = 30;
  const int filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * width));
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(width - filled), '.');
  std::fprintf(out_, "\r\033[K%-22s [%s] %3d%%  %.1f s", stage_.c_str(), bar.c_str(),
               static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0), elapsed);
  if (final) std::fputc('\n', out_);
  std::fflush(out_);
}

}  // namespace coif
