#include "coif/tools/volume_tool.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace coif::tools {

int view_axis(const ScreenProjection& s, double tol) {
  if (!s.orthographic) return -1;
  const glm::dvec3 d = view_direction(s, 0.5 * s.viewport);
  for (int k = 0; k < 3; ++k)
    if (std::abs(d[k]) >= 1.0 - tol) return k;
  return -1;
}

std::optional<std::pair<glm::dvec3, glm::dvec3>> screen_rect_to_box(const ScreenProjection& s,
                                                                    glm::dvec2 a, glm::dvec2 b,
                                                                    const VolumeBounds& bounds) {
  const int k = view_axis(s);
  if (k < 0) return std::nullopt;
  const glm::dvec3 pa = from_pixel(s, a, 0.5), pb = from_pixel(s, b, 0.5);
  glm::dvec3 lo = glm::min(pa, pb), hi = glm::max(pa, pb);
  lo[k] = bounds.lo[k];
  hi[k] = bounds.hi[k];
  lo = glm::max(lo, bounds.lo);
  hi = glm::min(hi, bounds.hi);
  for (int i = 0; i < 3; ++i)
    if (!(lo[i] <= hi[i])) return std::nullopt;
  return std::make_pair(lo, hi);
}

project::Command volume_command(project::VolumeOp op) {
  project::VolumeEdit e;
  e.op = op;
  return project::AddVolumeEdit{e};
}

std::optional<std::pair<glm::dvec2, glm::dvec2>> VolumeTool::rubber_band() const {
  if (!drag_) return std::nullopt;
  return std::make_pair(drag_->start, drag_->now);
}

ToolResult VolumeTool::handle(const InputEvent& e, const ScreenProjection& s,
                              const VolumeBounds& bounds) {
  using project::VolumeOp;
  switch (e.type) {
    case EventType::Press:
      if (e.button != MouseButton::Left || e.mods.alt) return {};
      if (view_axis(s) < 0) {
        message_ = "box and sphere selection work in the front, back, side, top or bottom "
                   "orthographic view: press numpad 1, 3 or 7 in the 3D view, or use a photo view";
        return {true, {}};
      }
      message_.clear();
      drag_ = Drag{e.position, e.position, e.mods};
      return {true, {}};
    case EventType::Move:
      if (!drag_) return {};
      drag_->now = e.position;
      return {true, {}};
    case EventType::Release: {
      if (e.button != MouseButton::Left || !drag_) return {};
      const Drag d = *drag_;
      drag_.reset();
      project::VolumeEdit edit;
      edit.mode = d.mods.ctrl ? project::SelectMode::Remove : project::SelectMode::Add;
      const glm::dvec2 end = e.position;
      if (shape_ == VolumeShape::Box) {
        auto box = screen_rect_to_box(s, d.start, end, bounds);
        if (!box || glm::length(end - d.start) < 1.0) {
          message_ = box ? "" : "the rectangle misses the volume";
          return {true, {}};
        }
        edit.op = VolumeOp::SelectBox;
        edit.shape = project::RegionShape::Box;
        edit.min = box->first;
        edit.max = box->second;
      } else {
        const int k = view_axis(s);
        glm::dvec3 c = from_pixel(s, d.start, 0.5);
        c[k] = 0.5 * (bounds.lo[k] + bounds.hi[k]);
        const double radius = glm::length(from_pixel(s, end, 0.5) - from_pixel(s, d.start, 0.5));
        if (!(radius > 0.0)) return {true, {}};
        edit.op = VolumeOp::SelectSphere;
        edit.shape = project::RegionShape::Sphere;
        edit.center = c;
        edit.radius = radius;
      }
      ToolResult r{true, {}};
      if (!d.mods.shift && !d.mods.ctrl) r.commands.push_back(volume_command(VolumeOp::Unselect));
      r.commands.push_back(project::AddVolumeEdit{edit});
      return r;
    }
    case EventType::Key: {
      const Modifiers m = e.mods;
      if (e.key == Key::H && !m.shift && !m.ctrl)
        return {true, {volume_command(m.alt ? VolumeOp::UnhideAll : VolumeOp::Hide)}};
      if ((e.key == Key::Delete || e.key == Key::X) && !m.ctrl && !m.alt)
        return {true, {volume_command(m.shift ? VolumeOp::DeleteUnselected
                                              : VolumeOp::DeleteSelected)}};
      if (e.key == Key::A && m.alt && !m.shift && !m.ctrl)
        return {true, {volume_command(VolumeOp::Unselect)}};
      return {};
    }
    case EventType::Wheel: return {};
  }
  return {};
}

}  // namespace coif::tools
