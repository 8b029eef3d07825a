#include "coif/tools/mask_brush.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/tools/view2d.h"

namespace coif::tools {

MaskBrushTool::MaskBrushTool(MaskBrushOptions options) : options_(options) {
  set_radius_px(options_.radius_px);
}

void MaskBrushTool::toggle_mode() {
  mode_ = mode_ == project::MaskEditMode::Add ? project::MaskEditMode::Remove : project::MaskEditMode::Add;
}

project::MaskEditMode MaskBrushTool::mode_for(const Modifiers& m) const {
  if (!(m.shift || m.alt)) return mode_;
  return mode_ == project::MaskEditMode::Add ? project::MaskEditMode::Remove : project::MaskEditMode::Add;
}

void MaskBrushTool::set_radius_px(double r) {
  if (!std::isfinite(r)) return;
  radius_ = std::clamp(r, options_.min_radius_px, options_.max_radius_px);
}

ToolResult MaskBrushTool::handle(const InputEvent& e, const project::Document& doc,
                                 const PhotoViewContext& ctx) {
  ToolResult out;
  const bool view_ok = ctx.view >= 0 && std::size_t(ctx.view) < doc.views.size();
  auto photo_point = [&](int view) {
    return screen_to_photo(ctx.view2d, ctx.viewport, doc.views[std::size_t(view)].alignment, e.position);
  };
  switch (e.type) {
    case EventType::Press: {
      if (e.button != MouseButton::Left || e.mods.ctrl) return out;
      out.consumed = true;
      if (!view_ok) {
        message_ = "open a photo in this view before painting its hair mask (Photos > Open)";
        return out;
      }
      message_.clear();
      view_ = ctx.view;
      project::MaskEdit edit;
      edit.mode = mode_for(e.mods);
      edit.radius = radius_;
      edit.points.push_back(photo_point(view_));
      stroke_ = std::move(edit);
      return out;
    }
    case EventType::Move: {
      if (!stroke_) return out;
      out.consumed = true;
      // A drag keeps its view even when the cursor leaves it (the app gives the mouse to the view
      // the drag started in); the event's context is that view's.
      if (ctx.view != view_ || std::size_t(view_) >= doc.views.size()) return out;
      const glm::dvec2 p = photo_point(view_);
      const double step = std::max(1.0, options_.spacing * stroke_->radius);
      if (glm::length(p - stroke_->points.back()) < step) return out;
      if (int(stroke_->points.size()) >= options_.max_points) {
        message_ = fmt::format("a brush stroke holds at most {} positions: release and paint on", options_.max_points);
        return out;
      }
      stroke_->points.push_back(p);
      return out;
    }
    case EventType::Release: {
      if (!stroke_ || e.button != MouseButton::Left) return out;
      out.consumed = true;
      project::MaskEdit edit = std::move(*stroke_);
      stroke_.reset();
      if (std::size_t(view_) >= doc.views.size()) return out;  // the view went away mid-drag
      if (ctx.view == view_) {
        // The release position ends the stroke exactly where the button went up.
        const glm::dvec2 p = photo_point(view_);
        if (glm::length(p - edit.points.back()) >= 0.5 && int(edit.points.size()) < options_.max_points)
          edit.points.push_back(p);
      }
      project::HairMask mask = doc.views[std::size_t(view_)].mask;
      mask.edits.push_back(std::move(edit));
      out.commands.push_back(project::SetViewMask{view_, std::move(mask)});
      return out;
    }
    case EventType::Key: {
      if (e.mods.ctrl) return out;
      if (e.key == Key::Escape && stroke_) {
        stroke_.reset();
        out.consumed = true;
      } else if (e.key == Key::LeftBracket) {
        set_radius_px(radius_ / options_.radius_step);
        out.consumed = true;
      } else if (e.key == Key::RightBracket) {
        set_radius_px(radius_ * options_.radius_step);
        out.consumed = true;
      } else if (e.key == Key::X && !e.mods.alt && !e.mods.shift) {
        toggle_mode();
        out.consumed = true;
      }
      return out;
    }
    case EventType::Wheel:
      return out;
  }
  return out;
}

double screen_pixels_per_photo_pixel(const PhotoViewContext& ctx, const project::Alignment& a,
                                     glm::dvec2 photo_px) {
  // Alignments are similarities, so one unit step along x measures the scale in every direction.
  const glm::dvec2 s0 = photo_to_screen(ctx.view2d, ctx.viewport, a, photo_px);
  const glm::dvec2 s1 = photo_to_screen(ctx.view2d, ctx.viewport, a, photo_px + glm::dvec2(1.0, 0.0));
  return glm::length(s1 - s0);
}

}  // namespace coif::tools
