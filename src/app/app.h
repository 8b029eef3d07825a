#pragma once
// The four-view desktop app (issue 7): `coif` with no subcommand, or `coif open PROJECT`.
#include <cstdint>
#include <filesystem>
#include <optional>

namespace coif::app {

struct AppOptions {
  std::optional<std::filesystem::path> project;  ///< opened at start; none: untitled
  int width = 1600, height = 900;                ///< window size, screen coordinates
  bool validation = false;   ///< Khronos validation on both devices; any message fails the exit code
  /// Quits after the first frame that shows the 3D view's hair (or head, when there is none),
  /// printing the time from start (the start-to-first-frame benchmark).
  bool exit_after_first_frame = false;
  /// Strand count override for the app's preview (PipelineOptions::strand_count); none: the project's.
  std::optional<int> preview_strands;
};

/// Runs the app until the window closes. Exit codes as the CLI's: 0, 1 (bad input: the project
/// could not be opened), 2 (internal: no display, no Vulkan, validation messages).
int run_app(const AppOptions& options);

}  // namespace coif::app
