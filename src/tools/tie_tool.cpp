#include "coif/tools/tie_tool.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace coif::tools {

glm::dvec3 tie_rim_direction(const project::Tie& tie) {
  const double len = glm::length(tie.normal);
  const glm::dvec3 n = len > 0.0 ? tie.normal / len : glm::dvec3(0, 0, 1);
  glm::dvec3 r = glm::dvec3(1, 0, 0) - n.x * n;
  if (glm::length(r) < 1e-6) r = glm::dvec3(0, 1, 0) - n.y * n;
  return glm::normalize(r);
}

std::vector<glm::dvec2> TieTool::ring_px(const project::Document& doc, int index,
                                         const ScreenProjection& p) const {
  std::vector<glm::dvec2> out;
  if (index < 0 || std::size_t(index) >= doc.ties.size()) return out;
  const project::Tie& t = doc.ties[std::size_t(index)];
  const double len = glm::length(t.normal);
  if (!(len > 0.0)) return out;
  const glm::dvec3 n = t.normal / len, e1 = tie_rim_direction(t), e2 = glm::cross(n, e1);
  for (int k = 0; k <= options_.ring_segments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / options_.ring_segments;
    const auto px = to_pixel(p, t.center + t.radius * (std::cos(a) * e1 + std::sin(a) * e2));
    if (!px) return {};
    out.emplace_back(px->x, px->y);
  }
  return out;
}

std::optional<std::pair<glm::dvec2, glm::dvec2>> TieTool::handles_px(const project::Document& doc,
                                                                      const ScreenProjection& p) const {
  if (selected_ < 0 || std::size_t(selected_) >= doc.ties.size()) return std::nullopt;
  const project::Tie& t = doc.ties[std::size_t(selected_)];
  const auto c = to_pixel(p, t.center);
  const auto r = to_pixel(p, t.center + t.radius * tie_rim_direction(t));
  if (!c || !r) return std::nullopt;
  return std::make_pair(glm::dvec2(c->x, c->y), glm::dvec2(r->x, r->y));
}

project::Command TieTool::add_tie(const project::Document& doc, const project::Tie& tie) {
  project::SetTies cmd{doc.ties};
  cmd.ties.push_back(tie);
  selected_ = int(cmd.ties.size()) - 1;
  return cmd;
}

ToolResult TieTool::handle(const InputEvent& e, const project::Document& doc, const ScreenProjection& p) {
  if (selected_ >= int(doc.ties.size())) selected_ = -1;  // undone or removed elsewhere
  ToolResult r;
  if (e.type == EventType::Key && e.key == Key::Delete && selected_ >= 0) {
    project::SetTies cmd{doc.ties};
    cmd.ties.erase(cmd.ties.begin() + selected_);
    selected_ = -1;
    drag_.reset();
    r.consumed = true;
    r.commands.push_back(std::move(cmd));
    return r;
  }
  if (e.type == EventType::Press && e.button == MouseButton::Left) {
    // The selected tie's handles first, then any tie's centre.
    if (auto h = handles_px(doc, p)) {
      const auto [c, rim] = *h;
      const auto depth = to_pixel(p, doc.ties[std::size_t(selected_)].center);
      for (Part part : {Part::Rim, Part::Centre}) {
        const glm::dvec2 at = part == Part::Rim ? rim : c;
        if (glm::length(e.position - at) <= options_.pick_radius_px && depth) {
          drag_ = Drag{part, doc.ties[std::size_t(selected_)], e.position, depth->z};
          r.consumed = true;
          return r;
        }
      }
    }
    for (std::size_t i = 0; i < doc.ties.size(); ++i) {
      const auto c = to_pixel(p, doc.ties[i].center);
      if (c && glm::length(e.position - glm::dvec2(c->x, c->y)) <= options_.pick_radius_px) {
        selected_ = int(i);
        drag_ = Drag{Part::Centre, doc.ties[i], e.position, c->z};
        r.consumed = true;
        return r;
      }
    }
    selected_ = -1;
    return r;  // not consumed: navigation may use the press
  }
  if (e.type == EventType::Move && drag_ && selected_ >= 0) {
    project::SetTies cmd{doc.ties};
    project::Tie& t = cmd.ties[std::size_t(selected_)];
    const glm::dvec3 at = from_pixel(p, e.position, drag_->depth);
    if (drag_->part == Part::Centre) {
      t.center = drag_->start.center + (at - from_pixel(p, drag_->press_px, drag_->depth));
    } else {
      t.radius = std::clamp(glm::length(at - drag_->start.center), 0.1, 20.0);
    }
    r.consumed = true;
    r.commands.push_back(std::move(cmd));
    return r;
  }
  if (e.type == EventType::Release && drag_) {
    drag_.reset();
    r.consumed = true;
  }
  return r;
}

}  // namespace coif::tools
