#include "coif/tools/selection_tool.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace coif::tools {

void SelectionTool::set_options(const SelectionToolOptions& o) {
  options_ = o;
  options_.radius_px = std::clamp(o.radius_px, o.min_radius_px, o.max_radius_px);
}

project::Selection SelectionTool::screen_region(project::SelectionKind kind, const ScreenProjection& p) const {
  project::Selection s;
  s.kind = kind;
  const double* m = &p.world_to_clip[0][0];  // glm is column-major: the project's order
  std::copy(m, m + 16, s.view_projection.begin());
  s.viewport = p.viewport;
  s.test = options_.test;
  if (kind == project::SelectionKind::ScreenRect && outline_.size() >= 2) {
    const glm::dvec2 lo = glm::min(outline_[0], outline_[1]), hi = glm::max(outline_[0], outline_[1]);
    s.rect = {lo.x, lo.y, hi.x, hi.y};
  } else if (kind == project::SelectionKind::ScreenLasso) {
    s.polygon = outline_;
  } else if (kind == project::SelectionKind::ScreenCircle && !outline_.empty()) {
    s.pixel_center = outline_.back();
    s.radius = options_.radius_px;
  }
  return s;
}

std::optional<glm::dvec4> SelectionTool::plane(const ScreenProjection& p, glm::dvec2 px,
                                               const glm::dvec3& head_center) const {
  if (!options_.near_side) return std::nullopt;
  const glm::dvec3 toward_camera = -view_direction(p, px);
  return glm::dvec4(toward_camera, -glm::dot(toward_camera, head_center));
}

void SelectionTool::paint(glm::dvec2 px, const ScreenProjection& p, SelectionSet& sel, const glm::dvec3& head_center,
                          const HeadHit& head_hit) {
  const SelectOp op = drag_->painted == 0 ? drag_->op : drag_->op == SelectOp::Subtract ? SelectOp::Subtract : SelectOp::Add;
  if (options_.shape == SelectShape::Scalp) {
    const auto hit = head_hit ? head_hit(pixel_ray(p, px)) : std::nullopt;
    if (!hit) {
      message_ = "paint on the head: the cursor is not over it";
      return;
    }
    project::Selection s;
    s.kind = project::SelectionKind::Sphere;
    s.center = *hit;
    s.radius = options_.radius_px / std::max(1e-9, pixels_per_cm(p, *hit));
    s.test = project::SelectionTest::Root;  // the patch on the scalp selects by root
    sel.apply(op, s);
  } else {
    outline_.push_back(px);
    sel.apply(op, screen_region(project::SelectionKind::ScreenCircle, p), plane(p, px, head_center));
  }
  ++drag_->painted;
  last_paint_ = px;
}

ToolResult SelectionTool::handle(const InputEvent& e, const ScreenProjection& p, SelectionSet& sel,
                                 const glm::dvec3& head_center, const HeadHit& head_hit) {
  ToolResult r;
  message_.clear();
  const bool brush = options_.shape == SelectShape::Brush || options_.shape == SelectShape::Scalp;
  switch (e.type) {
    case EventType::Press:
      if (e.button != MouseButton::Left) return r;
      drag_ = Drag{e.mods, select_op(e.mods), 0};
      outline_ = {e.position};
      if (options_.shape == SelectShape::Rect) outline_.push_back(e.position);
      if (brush) {
        outline_.clear();
        paint(e.position, p, sel, head_center, head_hit);
      }
      r.consumed = true;
      return r;
    case EventType::Move:
      if (!drag_) return r;
      r.consumed = true;
      if (options_.shape == SelectShape::Rect) outline_[1] = e.position;
      else if (options_.shape == SelectShape::Lasso) {
        if (glm::distance(outline_.back(), e.position) >= options_.lasso_spacing_px) outline_.push_back(e.position);
      } else if (glm::distance(last_paint_, e.position) >= 0.5 * options_.radius_px) {
        paint(e.position, p, sel, head_center, head_hit);
      }
      return r;
    case EventType::Release: {
      if (!drag_ || e.button != MouseButton::Left) return r;
      r.consumed = true;
      const Drag d = *drag_;
      drag_.reset();
      if (brush) {
        outline_.clear();
        return r;
      }
      if (options_.shape == SelectShape::Rect) outline_[1] = e.position;
      else if (glm::distance(outline_.back(), e.position) > 0.0) outline_.push_back(e.position);
      glm::dvec2 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
      for (const auto& q : outline_) lo = glm::min(lo, q), hi = glm::max(hi, q);
      const bool click = hi.x - lo.x < 3.0 && hi.y - lo.y < 3.0;
      if (click) {
        if (d.op == SelectOp::Replace) sel.select_none();
      } else if (options_.shape == SelectShape::Rect) {
        sel.apply(d.op, screen_region(project::SelectionKind::ScreenRect, p), plane(p, (lo + hi) * 0.5, head_center));
      } else if (outline_.size() >= 3) {
        sel.apply(d.op, screen_region(project::SelectionKind::ScreenLasso, p), plane(p, (lo + hi) * 0.5, head_center));
      } else {
        message_ = "a lasso needs at least 3 points: drag around the hair";
      }
      outline_.clear();
      return r;
    }
    case EventType::Key:
      r.consumed = true;
      if (e.key == Key::A && e.mods == kNoMods) sel.select_all();
      else if (e.key == Key::A && e.mods == kAlt) sel.select_none();
      else if (e.key == Key::I && e.mods == kNoMods) sel.invert();
      else if (e.key == Key::LeftBracket || e.key == Key::RightBracket) {
        SelectionToolOptions o = options_;
        o.radius_px *= e.key == Key::RightBracket ? 1.25 : 0.8;
        set_options(o);
        message_ = fmt::format("brush radius {:.0f} px", options_.radius_px);
      } else r.consumed = false;
      return r;
    case EventType::Wheel: return r;
  }
  return r;
}

std::optional<glm::dvec3> ray_mesh_hit(const Ray& ray, const std::vector<glm::vec3>& positions,
                                       const std::vector<std::uint32_t>& indices) {
  double best = std::numeric_limits<double>::max();
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    if (indices[t] >= positions.size() || indices[t + 1] >= positions.size() || indices[t + 2] >= positions.size())
      continue;
    const glm::dvec3 a(positions[indices[t]]), b(positions[indices[t + 1]]), c(positions[indices[t + 2]]);
    const glm::dvec3 e1 = b - a, e2 = c - a, pv = glm::cross(ray.direction, e2);
    const double det = glm::dot(e1, pv);
    if (std::fabs(det) < 1e-14) continue;
    const glm::dvec3 tv = ray.origin - a;
    const double u = glm::dot(tv, pv) / det;
    if (u < 0.0 || u > 1.0) continue;
    const glm::dvec3 qv = glm::cross(tv, e1);
    const double v = glm::dot(ray.direction, qv) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double dist = glm::dot(e2, qv) / det;
    if (dist > 0.0 && dist < best) best = dist;
  }
  if (best == std::numeric_limits<double>::max()) return std::nullopt;
  return ray.origin + best * ray.direction;
}

}  // namespace coif::tools
