#pragma once
// Which frame the app's 3D view shows and which it asks for (issue 15 item 3), apart from the
// window so it is unit-tested (tests/app/frame_choice_test.cpp).
//
// Two renderers feed the view: the preview pass (fast, every strand as a line) and the full
// renderer (seconds on lavapipe). Every frame is keyed by what it shows: the camera with the
// view's size, and the version of the scene (hair, head, look). The rules:
//   * a frame whose key is not the view's current key when it arrives is dropped: an image of
//     an older camera or older hair is never shown as current;
//   * a preview never replaces the full frame of the same key;
//   * whenever the shown frame is not of the current key, a preview is asked for (once per
//     key), so the first shaded frame after opening, after an edit and after every camera move
//     comes from the preview pass;
//   * a full frame is asked for (once per key) when the camera has stopped and the preview of
//     that key is on screen (or there is no working preview pass).
#include <cstdint>
#include <optional>
#include <string>

namespace coif::app {

struct FrameKey {
  std::string camera;       ///< camera and view size, as text
  std::uint64_t scene = 0;  ///< version of hair, head and look
  bool operator==(const FrameKey&) const = default;
};

enum class FrameKind { Preview, Full };

class FrameChoice {
 public:
  struct Requests {
    bool preview = false;
    bool full = false;
  };

  /// What to ask the renderers for now, given the key the view should show, whether the camera
  /// is moving, and whether the preview pass works (false: it failed to start or its last frame
  /// failed, and full frames are asked for directly). Marks what it returns as requested.
  Requests plan(const FrameKey& current, bool moving, bool preview_works);

  /// A finished frame of `kind` for `key`, when the view's key is `current`: true when it is
  /// to be shown (it becomes the shown frame), false when it is dropped.
  bool arrived(FrameKind kind, const FrameKey& key, const FrameKey& current);

  /// Forgets a request whose frame will not come (the renderer failed), so it is asked again.
  void failed(FrameKind kind);

  /// The shown frame is of the current key (its image matches the camera and the hair).
  bool shown_is_current(const FrameKey& current) const { return shown_ && shown_->key == current; }
  /// Kind of the shown frame, if any.
  std::optional<FrameKind> shown_kind() const;

 private:
  struct Shown {
    FrameKind kind;
    FrameKey key;
  };
  std::optional<Shown> shown_;
  std::optional<FrameKey> requested_preview_, requested_full_;
};

}  // namespace coif::app
