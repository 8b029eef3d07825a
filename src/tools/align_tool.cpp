#include "coif/tools/align_tool.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "coif/sketch/alignment.h"

namespace coif::tools {

namespace {
glm::dvec2 rotate(glm::dvec2 v, double degrees) {
  const double r = glm::radians(degrees), c = std::cos(r), s = std::sin(r);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}
double angle_deg(glm::dvec2 v) { return glm::degrees(std::atan2(v.y, v.x)); }
}  // namespace

project::Alignment scaled_about(const project::Alignment& a, glm::dvec2 pivot, double f) {
  // h' = pivot + f (h - pivot) for every mapped point h = s R q + t.
  project::Alignment r = a;
  r.landmarks.clear();
  r.scale = a.scale * f;
  r.translation = pivot + f * (a.translation - pivot);
  return r;
}

project::Alignment rotated_about(const project::Alignment& a, glm::dvec2 pivot, double deg) {
  project::Alignment r = a;
  r.landmarks.clear();
  r.rotation = std::remainder(a.rotation + deg, 360.0);
  r.translation = pivot + rotate(a.translation - pivot, deg);
  return r;
}

void AlignTool::begin_landmarks(int view) {
  landmark_view_ = view;
  pairs_.clear();
  half_ = false;
  message_.clear();
}

void AlignTool::end_landmarks() {
  if (half_) pairs_.pop_back();
  half_ = false;
  landmark_view_ = -1;
}

std::optional<project::Command> AlignTool::fit(int view) {
  auto f = sketch::fit_similarity(pairs_, "landmarks");
  if (!f) {
    message_ = f.error().message;
    return std::nullopt;
  }
  message_.clear();
  project::Alignment a = f->alignment;
  a.landmarks = pairs_;
  return project::SetAlignment{view, std::move(a)};
}

ToolResult AlignTool::landmark_click(const InputEvent& e, const project::Document& doc,
                                     const PhotoViewContext& c) {
  const project::View& v = doc.views[c.view];
  if (!half_) {
    project::Landmark l;
    l.photo = screen_to_photo(c.view2d, c.viewport, v.alignment, e.position);
    pairs_.push_back(l);
    half_ = true;
    return {true, {}};
  }
  pairs_.back().head = screen_to_head(c.view2d, c.viewport, e.position);
  half_ = false;
  ToolResult r{true, {}};
  if (pairs_.size() >= 2)
    if (auto cmd = fit(c.view)) r.commands.push_back(std::move(*cmd));
  if (pairs_.size() >= 4) landmark_view_ = -1;
  return r;
}

ToolResult AlignTool::handle(const InputEvent& e, const project::Document& doc,
                             const PhotoViewContext& c, glm::dvec2 photo_size) {
  if (c.view < 0 || c.view >= static_cast<int>(doc.views.size())) return {};
  if (landmark_view_ >= static_cast<int>(doc.views.size())) end_landmarks();
  const project::View& v = doc.views[c.view];
  switch (e.type) {
    case EventType::Press: {
      if (e.button != MouseButton::Left || e.mods.alt) return {};
      if (landmark_view_ >= 0) {
        if (landmark_view_ != c.view) return {};
        return landmark_click(e, doc, c);
      }
      Drag d;
      d.kind = e.mods.shift ? DragKind::Scale : e.mods.ctrl ? DragKind::Rotate : DragKind::Translate;
      d.view = c.view;
      d.start = v.alignment;
      // A landmark fit wins over the numbers: start from what is shown.
      if (auto resolved = sketch::resolve_alignment(v.alignment)) {
        d.start.scale = resolved->alignment.scale;
        d.start.rotation = resolved->alignment.rotation;
        d.start.translation = resolved->alignment.translation;
      }
      d.press_px = e.position;
      d.press_head = screen_to_head(c.view2d, c.viewport, e.position);
      d.pivot_head = project::photo_to_head(d.start, 0.5 * photo_size);
      drag_ = d;
      return {true, {}};
    }
    case EventType::Move: {
      if (!drag_ || drag_->view != c.view) return {drag_.has_value(), {}};
      const Drag& d = *drag_;
      const glm::dvec2 head = screen_to_head(c.view2d, c.viewport, e.position);
      project::Alignment a = d.start;
      a.landmarks.clear();
      switch (d.kind) {
        case DragKind::Translate: a.translation = d.start.translation + (head - d.press_head); break;
        case DragKind::Scale: {
          // By distance from the centre, not by vertical motion: a drag in any direction scales.
          const double r0 = glm::length(d.press_head - d.pivot_head), r1 = glm::length(head - d.pivot_head);
          if (r0 < 1e-6 || r1 < 1e-6) return {true, {}};
          a = scaled_about(d.start, d.pivot_head, r1 / r0);
          break;
        }
        case DragKind::Rotate: {
          const glm::dvec2 r0 = d.press_head - d.pivot_head, r1 = head - d.pivot_head;
          if (glm::length(r0) < 1e-9 || glm::length(r1) < 1e-9) return {true, {}};
          a = rotated_about(d.start, d.pivot_head, std::remainder(angle_deg(r1) - angle_deg(r0), 360.0));
          break;
        }
      }
      if (a == v.alignment) return {true, {}};
      return {true, {project::SetAlignment{c.view, std::move(a)}}};
    }
    case EventType::Release:
      if (e.button != MouseButton::Left || !drag_) return {};
      drag_.reset();
      return {true, {}};
    case EventType::Wheel: {
      if (!e.mods.ctrl || e.mods.shift || e.mods.alt || e.wheel == 0.0 || landmark_view_ >= 0)
        return {};
      project::Alignment start = v.alignment;
      if (auto resolved = sketch::resolve_alignment(v.alignment)) {
        start.scale = resolved->alignment.scale;
        start.rotation = resolved->alignment.rotation;
        start.translation = resolved->alignment.translation;
      }
      const glm::dvec2 pivot = screen_to_head(c.view2d, c.viewport, e.position);
      return {true, {project::SetAlignment{
                        c.view, scaled_about(start, pivot,
                                             std::pow(options_.wheel_scale_per_step, e.wheel))}}};
    }
    case EventType::Key: {
      if (landmark_view_ < 0) return {};
      if (e.key == Key::Enter) {
        end_landmarks();
        return {true, {}};
      }
      if (e.key == Key::Escape) {
        end_landmarks();
        return {true, {}};
      }
      if (e.key == Key::Backspace || e.key == Key::Delete) {
        if (pairs_.empty()) return {true, {}};
        if (half_) {
          pairs_.pop_back();
          half_ = false;
        } else {
          half_ = true;  // the last pair loses its head point
        }
        return {true, {}};
      }
      return {};
    }
  }
  return {};
}

}  // namespace coif::tools
