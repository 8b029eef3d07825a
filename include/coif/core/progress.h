#pragma once
// Progress of long work (stage name, fraction, cancel flag). The CLI draws it as a terminal bar,
// the GUI as a bar with a cancel button; stages only report and poll, never draw.
#include <atomic>
#include <cstdio>
#include <string>
#include <string_view>

namespace coif {

class Progress {
 public:
  virtual ~Progress() = default;
  /// A named stage starts ("field solve"); fraction restarts at 0.
  virtual void begin(std::string_view stage) = 0;
  /// Fraction of the current stage done, in [0, 1]. Called from any thread, possibly often.
  virtual void update(double fraction) = 0;
  /// The current stage is done.
  virtual void end() = 0;

  /// Asks the running work to stop at its next check; it then returns a Cancelled error.
  void request_cancel() { cancel_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancel_.load(std::memory_order_relaxed); }
  void reset_cancel() { cancel_.store(false, std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancel_{false};
};

/// Reports nothing and is never cancelled unless asked; the default for callers that pass none.
class NullProgress final : public Progress {
 public:
  void begin(std::string_view) override {}
  void update(double) override {}
  void end() override {}
};

/// Returns a process-wide NullProgress, for `Progress& progress = null_progress()` defaults.
Progress& null_progress();

/// Begins a stage on construction and ends it on destruction, so early returns stay balanced.
class ProgressStage {
 public:
  ProgressStage(Progress& progress, std::string_view stage) : progress_(progress) {
    progress_.begin(stage);
  }
  ~ProgressStage() { progress_.end(); }
  ProgressStage(const ProgressStage&) = delete;
  ProgressStage& operator=(const ProgressStage&) = delete;
  void update(double fraction) { progress_.update(fraction); }
  bool cancelled() const { return progress_.cancelled(); }

 private:
  Progress& progress_;
};

/// Draws "stage [#####.....]  42%" on a terminal, redrawn in place at most ~20 times a second;
/// on a non-terminal (a CI log) writes one line per stage when it ends, with its duration.
class TerminalProgress final : public Progress {
 public:
  explicit TerminalProgress(std::FILE* out = stderr);
  void begin(std::string_view stage) override;
  void update(double fraction) override;
  void end() override;

 private:
  void draw(double fraction, bool final);
  std::FILE* out_;
  bool is_tty_;
  std::string stage_;
  double start_seconds_ = 0;
  std::atomic<double> last_draw_seconds_{-1.0};
  std::atomic<int> last_percent_{-1};
};

}  // namespace coif
