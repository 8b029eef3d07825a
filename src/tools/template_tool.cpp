#include "coif/tools/template_tool.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace coif::tools {

glm::dmat3 euler_to_matrix(const glm::dvec3& deg) {
  glm::dmat4 m(1.0);
  m = glm::rotate(m, glm::radians(deg.z), glm::dvec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(deg.y), glm::dvec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(deg.x), glm::dvec3(1, 0, 0));
  return glm::dmat3(m);
}

glm::dvec3 matrix_to_euler(const glm::dmat3& r) {
  // R = Rz(c) Ry(b) Rx(a): row 2 is (-sin b, cos b sin a, cos b cos a) and column 0 is
  // (cos b cos c, cos b sin c, -sin b); glm indexes r[column][row].
  const double sb = std::clamp(-r[0][2], -1.0, 1.0);
  const double b = std::asin(sb);
  double a, c;
  if (std::abs(sb) < 1.0 - 1e-9) {
    a = std::atan2(r[1][2], r[2][2]);
    c = std::atan2(r[0][1], r[0][0]);
  } else {  // gimbal lock: only a -+ c is defined; put it all in a
    c = 0.0;
    a = std::atan2(-r[2][1], r[1][1]);
  }
  return glm::degrees(glm::dvec3(a, b, c));
}

namespace {

glm::dvec3 axis_direction(TransformMode mode, const project::TemplateTransform& t, int axis) {
  glm::dvec3 e(0.0);
  e[axis] = 1.0;
  if (mode == TransformMode::Scale) return euler_to_matrix(t.rotate) * e;
  return e;
}

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// An axis whose screen image is shorter than this fraction of the handle is seen end-on.
constexpr double kEndOn = 0.2;

}  // namespace

std::vector<Handle> TemplateTool::handles(const project::Document& doc,
                                          const ScreenProjection& p) const {
  std::vector<Handle> out;
  if (selected_ < 0 || selected_ >= static_cast<int>(doc.templates.size())) return out;
  const project::TemplateTransform& t = doc.templates[selected_].transform;
  const auto o = to_pixel(p, t.translate);
  const double ppcm = pixels_per_cm(p, t.translate);
  if (!o || !(ppcm > 0.0)) return out;
  const double length_cm = options_.handle_px / ppcm;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 dir = axis_direction(mode_, t, k);
    const auto b = to_pixel(p, t.translate + length_cm * dir);
    if (!b) continue;
    Handle h{k, glm::dvec2(*o), glm::dvec2(*b), dir};
    if (mode_ == TransformMode::Rotate &&
        glm::length(h.b_px - h.a_px) < kEndOn * options_.handle_px) {
      h.ring = true;
      h.ring_radius_px = 0.5 * options_.handle_px;
    }
    out.push_back(h);
  }
  out.push_back({3, glm::dvec2(*o), glm::dvec2(*o), glm::dvec3(0.0)});
  return out;
}

ToolResult TemplateTool::handle(const InputEvent& e, const project::Document& doc,
                                const ScreenProjection& p) {
  if (selected_ >= static_cast<int>(doc.templates.size())) {
    selected_ = -1;
    drag_.reset();
  }
  switch (e.type) {
    case EventType::Press: {
      if (e.button != MouseButton::Left || e.mods.any()) return {};
      // Axis handles first; the centre only when no axis is close (it overlaps their roots).
      std::optional<Handle> hit;
      double best = options_.pick_radius_px;
      for (const Handle& h : handles(doc, p)) {
        if (h.axis == 3) continue;
        double d = 1e300;
        if (h.ring)
          d = std::abs(glm::length(e.position - h.a_px) - h.ring_radius_px);
        else if (glm::length(h.b_px - h.a_px) >= kEndOn * options_.handle_px &&
                 glm::length(e.position - h.a_px) > options_.pick_radius_px)
          d = distance_to_segment(e.position, h.a_px, h.b_px);  // end-on axes cannot be grabbed
        if (d <= best) {
          best = d;
          hit = h;
        }
      }
      if (!hit) {
        for (const Handle& h : handles(doc, p))
          if (h.axis == 3 && glm::length(e.position - h.a_px) <= 1.5 * options_.pick_radius_px)
            hit = h;
      }
      if (hit) {
        const project::TemplateTransform& t = doc.templates[selected_].transform;
        drag_ = Drag{hit->axis, *hit, t, e.position, to_pixel(p, t.translate)->z};
        return {true, {}};
      }
      // Select a template by its origin.
      for (int i = 0; i < static_cast<int>(doc.templates.size()); ++i) {
        const auto o = to_pixel(p, doc.templates[i].transform.translate);
        if (o && glm::length(glm::dvec2(*o) - e.position) <= 2.0 * options_.pick_radius_px) {
          selected_ = i;
          return {true, {}};
        }
      }
      return {};
    }
    case EventType::Move: {
      if (!drag_) return {};
      const Drag& d = *drag_;
      const glm::dvec2 drag = e.position - d.press_px;
      project::TemplateTransform t = d.start;
      const glm::dvec2 axis_px = d.handle.b_px - d.handle.a_px;
      const double axis_len = glm::length(axis_px);
      const double ppcm = pixels_per_cm(p, d.start.translate);
      const double handle_cm = options_.handle_px / std::max(ppcm, 1e-12);
      switch (mode_) {
        case TransformMode::Translate:
          if (d.axis == 3) {
            t.translate += from_pixel(p, e.position, d.press_depth) -
                           from_pixel(p, d.press_px, d.press_depth);
          } else {
            // Pixels along the screen axis per cm along the world axis: axis_len / handle_cm.
            const double cm = glm::dot(drag, axis_px / axis_len) * handle_cm / axis_len;
            t.translate += cm * d.handle.direction;
          }
          break;
        case TransformMode::Rotate: {
          if (d.axis == 3) return {true, {}};
          double deg = 0.0;
          if (d.handle.ring) {
            // End-on axis: follow the cursor's angle about the origin (screen y is down).
            const glm::dvec2 r0 = d.press_px - d.handle.a_px, r1 = e.position - d.handle.a_px;
            if (glm::length(r0) < 1e-9 || glm::length(r1) < 1e-9) return {true, {}};
            deg = glm::degrees(std::atan2(-r1.y, r1.x) - std::atan2(-r0.y, r0.x));
            deg = std::remainder(deg, 360.0);
            const glm::dvec3 to_viewer = -view_direction(p, d.handle.a_px);
            if (glm::dot(d.handle.direction, to_viewer) < 0.0) deg = -deg;
          } else {
            deg = options_.rotate_degrees_per_px * cross2(axis_px / axis_len, drag);
          }
          const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), glm::radians(deg),
                                              d.handle.direction);
          t.rotate = matrix_to_euler(glm::dmat3(turn) * euler_to_matrix(d.start.rotate));
          break;
        }
        case TransformMode::Scale:
          if (d.axis == 3) {
            t.scale = d.start.scale * std::pow(1.01, drag.x - drag.y);
          } else {
            const double f = std::max(0.01, 1.0 + glm::dot(drag, axis_px / axis_len) / axis_len);
            t.scale[d.axis] = d.start.scale[d.axis] * f;
          }
          break;
      }
      if (t == doc.templates[selected_].transform) return {true, {}};
      return {true, {project::SetTemplateTransform{selected_, std::move(t)}}};
    }
    case EventType::Release:
      if (e.button != MouseButton::Left || !drag_) return {};
      drag_.reset();
      return {true, {}};
    case EventType::Key:
      if (e.mods.any() || drag_) return {};
      if (e.key == Key::G) mode_ = TransformMode::Translate;
      else if (e.key == Key::R) mode_ = TransformMode::Rotate;
      else if (e.key == Key::S) mode_ = TransformMode::Scale;
      else return {};
      return {true, {}};
    case EventType::Wheel: return {};
  }
  return {};
}

}  // namespace coif::tools
