#include "frame_choice.h"

namespace coif::app {

FrameChoice::Requests FrameChoice::plan(const FrameKey& current, bool moving, bool preview_works) {
  Requests r;
  const bool full_shown = shown_ && shown_->kind == FrameKind::Full && shown_->key == current;
  if (full_shown) return r;
  if (preview_works && !shown_is_current(current) && requested_preview_ != current) {
    r.preview = true;
    requested_preview_ = current;
  }
  // The full frame waits for the camera to stop and for the preview of the same key, so the
  // preview is what shows first; it is worth seconds of CPU only once the view stays.
  const bool preview_first = !preview_works || shown_is_current(current);
  if (!moving && preview_first && requested_full_ != current) {
    r.full = true;
    requested_full_ = current;
  }
  return r;
}

bool FrameChoice::arrived(FrameKind kind, const FrameKey& key, const FrameKey& current) {
  if (!(key == current)) return false;
  if (kind == FrameKind::Preview && shown_ && shown_->kind == FrameKind::Full && shown_->key == key)
    return false;
  shown_ = Shown{kind, key};
  return true;
}

void FrameChoice::failed(FrameKind kind) {
  if (kind == FrameKind::Preview) requested_preview_.reset();
  else requested_full_.reset();
}

std::optional<FrameKind> FrameChoice::shown_kind() const {
  if (!shown_) return std::nullopt;
  return shown_->kind;
}

}  // namespace coif::app
