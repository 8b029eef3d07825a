// The photo views: the aligned photo drawn under the head's silhouette, the strokes, their
// splines, the other views' lifted splines and the guide surfaces, all projected through the
// view's frame (sketch/view_frame.h) and pan/zoom (tools/view2d.h); input goes to the 2D
// navigation first, then to the current tool.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "app_state.h"
#include "coif/core/log.h"
#include "coif/sketch/sketch.h"
#include "coif/sketch/view_frame.h"

namespace coif::app {
namespace {

std::uint8_t to_byte(float v) { return std::uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

// An hsv hue wheel over [0, pi): orientation colours (a direction and its opposite alike).
ImU32 angle_color(float angle, float alpha) {
  const float h = std::fmod(angle / float(std::numbers::pi), 1.0f) * 6.0f;
  const float x = 1.0f - std::fabs(std::fmod(h, 2.0f) - 1.0f);
  float r = 0, g = 0, b = 0;
  switch (int(h)) {
    case 0: r = 1, g = x; break;
    case 1: r = x, g = 1; break;
    case 2: g = 1, b = x; break;
    case 3: g = x, b = 1; break;
    case 4: r = x, b = 1; break;
    default: r = 1, b = x; break;
  }
  return IM_COL32(int(r * 255), int(g * 255), int(b * 255), int(alpha * 255));
}

tools::Modifiers mods(const ImGuiIO& io) { return {io.KeyShift, io.KeyCtrl, io.KeyAlt}; }

}  // namespace

// The events of one frame in a view, in the tools' terms (positions relative to the view), from
// the raw GLFW queue so no press or key is lost between frames.
std::vector<tools::InputEvent> view_events(const Rect& r, const std::vector<RawEvent>& raw) {
  const ImGuiIO& io = ImGui::GetIO();
  std::vector<tools::InputEvent> out;
  auto rel = [&](ImVec2 q) { return glm::dvec2(q.x - r.min.x, q.y - r.min.y); };
  auto mods_of = [](int m) {
    return tools::Modifiers{(m & GLFW_MOD_SHIFT) != 0, (m & GLFW_MOD_CONTROL) != 0, (m & GLFW_MOD_ALT) != 0};
  };
  if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) out.push_back(tools::mouse_move(rel(io.MousePos), mods(io)));
  static const std::pair<int, tools::Key> keys[] = {
      {GLFW_KEY_DELETE, tools::Key::Delete}, {GLFW_KEY_BACKSPACE, tools::Key::Backspace},
      {GLFW_KEY_ENTER, tools::Key::Enter},   {GLFW_KEY_KP_ENTER, tools::Key::Enter},
      {GLFW_KEY_ESCAPE, tools::Key::Escape}, {GLFW_KEY_HOME, tools::Key::Home},
      {GLFW_KEY_A, tools::Key::A},           {GLFW_KEY_F, tools::Key::F},
      {GLFW_KEY_H, tools::Key::H},           {GLFW_KEY_K, tools::Key::K},
      {GLFW_KEY_I, tools::Key::I},
      {GLFW_KEY_R, tools::Key::R},           {GLFW_KEY_S, tools::Key::S},
      {GLFW_KEY_X, tools::Key::X},           {GLFW_KEY_KP_0, tools::Key::Numpad0},
      {GLFW_KEY_KP_1, tools::Key::Numpad1},  {GLFW_KEY_KP_2, tools::Key::Numpad2},
      {GLFW_KEY_KP_3, tools::Key::Numpad3},  {GLFW_KEY_KP_4, tools::Key::Numpad4},
      {GLFW_KEY_KP_5, tools::Key::Numpad5},  {GLFW_KEY_KP_6, tools::Key::Numpad6},
      {GLFW_KEY_KP_7, tools::Key::Numpad7},  {GLFW_KEY_KP_8, tools::Key::Numpad8},
      {GLFW_KEY_KP_9, tools::Key::Numpad9},  {GLFW_KEY_LEFT_BRACKET, tools::Key::LeftBracket},
      {GLFW_KEY_RIGHT_BRACKET, tools::Key::RightBracket}};
  for (const RawEvent& e : raw) {
    const tools::Modifiers m = mods_of(e.mods);
    if (e.kind == RawEvent::Button) {
      const tools::MouseButton b = e.code == GLFW_MOUSE_BUTTON_LEFT    ? tools::MouseButton::Left
                                 : e.code == GLFW_MOUSE_BUTTON_MIDDLE  ? tools::MouseButton::Middle
                                 : e.code == GLFW_MOUSE_BUTTON_RIGHT   ? tools::MouseButton::Right
                                                                       : tools::MouseButton::None;
      if (b == tools::MouseButton::None) continue;
      out.push_back(e.action == GLFW_PRESS ? tools::mouse_press(b, rel(e.pos), m) : tools::mouse_release(b, rel(e.pos), m));
    } else if (e.kind == RawEvent::Scroll) {
      out.push_back(tools::mouse_wheel(e.wheel, rel(e.pos), mods(io)));
    } else if (!io.WantTextInput && !(m.ctrl && !m.alt && e.code != GLFW_KEY_KP_1 && e.code != GLFW_KEY_KP_3 &&
                                      e.code != GLFW_KEY_KP_7)) {
      // Ctrl+letter belongs to the global shortcuts; Ctrl+numpad to the views.
      for (const auto& [glfw_key, k] : keys)
        if (glfw_key == e.code) out.push_back(tools::key_press(k, m));
    }
  }
  return out;
}

tools::PhotoViewContext App::photo_context(Slot slot, const Rect& r) const {
  tools::PhotoViewContext c;
  c.view = doc_view(slot);
  c.view2d = view2d[int(slot)];
  c.viewport = glm::dvec2(r.width(), r.height());
  return c;
}

void App::update_photo_layer(Slot slot) {
  PhotoLayer& layer = photos[int(slot)];
  const int v = doc_view(slot);
  const project::Document& doc = session.document();
  const std::string key = v >= 0 ? (doc.base_dir / doc.views[std::size_t(v)].photo).string() : "";
  if (key != layer.photo) {
    layer = PhotoLayer{};
    layer.photo = key;
    if (v >= 0) {
      auto img = sketch::load_view_photo(doc, std::size_t(v));
      if (!img) {
        layer.error = img.error().message;
        status(layer.error, true);
      } else {
        layer.photo_size = {img->width, img->height};
        layer.rgba.resize(std::size_t(img->width) * std::size_t(img->height) * 4);
        for (int y = 0; y < img->height; ++y)
          for (int x = 0; x < img->width; ++x) {
            std::uint8_t* d = &layer.rgba[(std::size_t(y) * std::size_t(img->width) + std::size_t(x)) * 4];
            const int c = img->channels;
            const float g = img->at(x, y, 0);
            d[0] = to_byte(g);
            d[1] = to_byte(c >= 3 ? img->at(x, y, 1) : g);
            d[2] = to_byte(c >= 3 ? img->at(x, y, 2) : g);
            d[3] = 255;
          }
      }
    }
  }
  // The orientation overlay, in photo space, from the snapshot's field of this view.
  const session::ViewField* field = nullptr;
  if (v >= 0 && snapshot && snapshot->view_fields && std::size_t(v) < snapshot->view_fields->size()) {
    const auto& f = (*snapshot->view_fields)[std::size_t(v)];
    if (f.width == layer.photo_size.x && f.height == layer.photo_size.y && f.width > 0) field = &f;
  }
  if (field != layer.field_source) {
    layer.field_source = field;
    layer.field_rgba.clear();
    if (field) {
      layer.field_rgba.resize(std::size_t(field->width) * std::size_t(field->height) * 4);
      for (std::size_t i = 0; i < field->angle.size(); ++i) {
        const ImU32 c = angle_color(field->angle[i], 1.0f);
        const float a = std::clamp(field->confidence[i] * 1.5f, 0.0f, 1.0f);
        std::uint8_t* d = &layer.field_rgba[i * 4];
        d[0] = std::uint8_t(c & 0xff), d[1] = std::uint8_t((c >> 8) & 0xff), d[2] = std::uint8_t((c >> 16) & 0xff);
        d[3] = to_byte(a * 0.8f);
      }
    }
  }
}

project::View App::slot_view(Slot slot) const {
  project::View frame;  // side, yaw and alignment only: cheap to make every frame
  const int v = doc_view(slot);
  if (v < 0) {
    frame.side = slot_side(slot);
    return frame;
  }
  const project::View& view = session.document().views[std::size_t(v)];
  frame.side = view.side;
  frame.yaw = view.yaw;
  frame.alignment = view.alignment;
  return frame;
}

std::optional<std::pair<glm::dvec2, glm::dvec2>> App::head_box(Slot slot) {
  const project::View view = slot_view(slot);
  // The silhouette is the whole bust (head, neck, shoulders, chest): frame the head and the
  // hair's reach below it, the top of the head down to the shoulders (kReach below the crown),
  // not the chest (framing the whole bust left the head a quarter of the view).
  constexpr double kReach = 40.0;  // cm below the top of the head: an adult's shoulders and more
  double top = -1e30;
  for (const auto& loop : silhouette(view.side, view.yaw))
    for (const auto& p : loop) top = std::max(top, p.y);
  glm::dvec2 lo(1e30), hi(-1e30);
  for (const auto& loop : silhouette(view.side, view.yaw))
    for (const auto& p : loop)
      if (p.y >= top - kReach * 0.5) lo = glm::min(lo, p), hi = glm::max(hi, p);
  if (!(lo.x < hi.x)) return std::nullopt;
  lo.y = top - kReach;
  return std::make_pair(lo - glm::dvec2(8, 0), hi + glm::dvec2(8, 4));
}

void App::fit_photo_view(Slot slot, const Rect& r) {
  // Until the head is loaded there is nothing to frame: try again next frame (fitting the
  // default view and calling it done left the torso framed after opening).
  const auto box = head_box(slot);
  if (!box) return;
  tools::fit_head_box(view2d[int(slot)], glm::dvec2(r.width(), r.height()), box->first, box->second);
  view2d_fitted[int(slot)] = true;
  // Where the view looks (the end-to-end tests turn head cm into clicks by it).
  const tools::View2D& v = view2d[int(slot)];
  log::info("view2d: {} center {:.3f} {:.3f} cm, {:.4f} px/cm, {:.0f}x{:.0f} px", slot_name(slot), v.center.x,
            v.center.y, v.pixels_per_cm, r.width(), r.height());
}

const ComposedView& App::compose_photo_view(Slot slot, const Rect& r, ImVec2 fb) {
  update_photo_layer(slot);
  if (!view2d_fitted[int(slot)]) fit_photo_view(slot, r);
  request_photo_hair(slot, r, fb);
  const PhotoLayer& layer = photos[int(slot)];
  ComposedView& out = composed[int(slot)];
  const int w = int(r.width() * fb.x), h = int(r.height() * fb.y);
  const int v = doc_view(slot);
  const tools::View2D& v2 = view2d[int(slot)];
  const project::Alignment* a = v >= 0 ? &session.document().views[std::size_t(v)].alignment : nullptr;
  const bool mask_shown = tool == ToolMode::Mask && show_mask;
  if (mask_shown) update_mask_overlay(slot);
  const std::string key = fmt::format("{}|{}x{}|{},{},{}|{}|{}|{}|{}|{}|{}|{}", layer.photo, w, h, v2.center.x, v2.center.y,
                                      v2.pixels_per_cm, a ? fmt::format("{},{},{},{}", a->scale, a->rotation,
                                      a->translation.x, a->translation.y) : "", show_field,
                                      static_cast<const void*>(layer.field_source), layer.rgba.size(),
                                      show_photo_hair ? photo_hair[int(slot)].image_id : 0, photo_hair_opacity,
                                      mask_shown ? layer.mask_version : 0);
  if (key == out.key) return out;
  out.key = key;
  out.width = w;
  out.height = h;
  out.rgba.assign(std::size_t(w) * std::size_t(h) * 4, 0);
  for (std::size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 255;
  // Background: the renderer's dark grey, so photo and 3D views match.
  for (std::size_t i = 0; i < out.rgba.size(); i += 4) out.rgba[i] = 38, out.rgba[i + 1] = 40, out.rgba[i + 2] = 46;
  if (!a || layer.rgba.empty()) {
    blend_photo_hair(slot, out);
    return out;
  }
  // photo px -> framebuffer px of the view: an affine map; three points fix it.
  const glm::dvec2 viewport(r.width(), r.height());
  const glm::dvec2 o = tools::photo_to_screen(v2, viewport, *a, {0, 0});
  const glm::dvec2 ex = tools::photo_to_screen(v2, viewport, *a, {1, 0}) - o;
  const glm::dvec2 ey = tools::photo_to_screen(v2, viewport, *a, {0, 1}) - o;
  cv::Matx23d m(ex.x * fb.x, ey.x * fb.x, o.x * fb.x, ex.y * fb.y, ey.y * fb.y, o.y * fb.y);
  cv::Mat dst(h, w, CV_8UC4, out.rgba.data());
  const cv::Mat src(layer.photo_size.y, layer.photo_size.x, CV_8UC4, const_cast<std::uint8_t*>(layer.rgba.data()));
  cv::warpAffine(src, dst, m, dst.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  if (show_field && !layer.field_rgba.empty()) {
    cv::Mat over(h, w, CV_8UC4, cv::Scalar(0, 0, 0, 0));
    const cv::Mat fsrc(layer.photo_size.y, layer.photo_size.x, CV_8UC4,
                       const_cast<std::uint8_t*>(layer.field_rgba.data()));
    cv::warpAffine(fsrc, over, m, over.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
    for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
      const float al = over.data[i + 3] / 255.0f;
      for (int c = 0; c < 3; ++c)
        out.rgba[i + std::size_t(c)] = std::uint8_t(out.rgba[i + std::size_t(c)] * (1 - al) + over.data[i + std::size_t(c)] * al);
    }
  }
  blend_photo_hair(slot, out);
  // The hair mask last, over the hair too: while painting it the artist compares it with the photo.
  if (mask_shown && !layer.mask_rgba.empty()) {
    cv::Mat over(h, w, CV_8UC4, cv::Scalar(0, 0, 0, 0));
    const cv::Mat msrc(layer.photo_size.y, layer.photo_size.x, CV_8UC4,
                       const_cast<std::uint8_t*>(layer.mask_rgba.data()));
    cv::warpAffine(msrc, over, m, over.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
    for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
      const float al = over.data[i + 3] / 255.0f;
      if (al == 0.0f) continue;
      for (int c = 0; c < 3; ++c)
        out.rgba[i + std::size_t(c)] = std::uint8_t(out.rgba[i + std::size_t(c)] * (1 - al) + over.data[i + std::size_t(c)] * al);
    }
  }
  return out;
}

namespace {

// Paints one brush edit into a label image (photo pixels) by the pipeline's own rule
// (imaging::apply_mask_brush): a pixel whose centre (x + 0.5, y + 0.5) lies within the radius of
// the edit's polyline, so the tint covers exactly the pixels the edit changes in the hull's mask.
void paint_edit(cv::Mat& labels, const project::MaskEdit& e, std::uint8_t value) {
  if (e.points.empty() || !(e.radius > 0)) return;
  const double r2 = e.radius * e.radius;
  for (std::size_t i = 0; i < e.points.size(); ++i) {
    const glm::dvec2 a = e.points[i == 0 ? 0 : i - 1], b = e.points[i], ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const int x0 = std::max(0, int(std::floor(std::min(a.x, b.x) - e.radius)));
    const int x1 = std::min(labels.cols - 1, int(std::ceil(std::max(a.x, b.x) + e.radius)));
    const int y0 = std::max(0, int(std::floor(std::min(a.y, b.y) - e.radius)));
    const int y1 = std::min(labels.rows - 1, int(std::ceil(std::max(a.y, b.y) + e.radius)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const glm::dvec2 p(x + 0.5, y + 0.5);
        const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
        const glm::dvec2 d = p - (a + t * ab);
        if (glm::dot(d, d) <= r2) labels.at<std::uint8_t>(y, x) = value;
      }
  }
}

}  // namespace

void App::update_mask_overlay(Slot slot) {
  PhotoLayer& layer = photos[int(slot)];
  const int v = doc_view(slot);
  if (v < 0 || layer.rgba.empty()) {
    if (!layer.mask_rgba.empty()) layer.mask_rgba.clear(), ++layer.mask_version;
    return;
  }
  const auto& edits = session.document().views[std::size_t(v)].mask.edits;
  std::optional<project::MaskEdit> active;
  if (mask_brush.dragging() && mask_brush.active_view() == v) active = mask_brush.active_edit();
  // The hull's mask of this view, when the pipeline made one at the photo's size.
  std::shared_ptr<const std::vector<session::ViewMask>> source;
  if (snapshot && snapshot->view_masks && std::size_t(v) < snapshot->view_masks->size()) {
    const session::ViewMask& m = (*snapshot->view_masks)[std::size_t(v)];
    if (m.width == layer.photo_size.x && m.height == layer.photo_size.y && !m.hair.empty()) source = snapshot->view_masks;
  }
  if (!layer.mask_rgba.empty() && edits == layer.mask_edits && active == layer.mask_active &&
      source == layer.mask_source)
    return;
  layer.mask_edits = edits;
  layer.mask_active = active;
  layer.mask_source = source;
  ++layer.mask_version;
  const int w = layer.photo_size.x, h = layer.photo_size.y;
  cv::Mat labels(h, w, CV_8U, cv::Scalar(0));
  auto label = [](const project::MaskEdit& e) { return std::uint8_t(e.mode == project::MaskEditMode::Add ? 1 : 2); };
  for (const auto& e : edits) paint_edit(labels, e, label(e));
  if (active) paint_edit(labels, *active, label(*active));
  layer.mask_rgba.assign(labels.total() * 4, 0);
  const std::uint8_t* hair = source ? (*source)[std::size_t(v)].hair.data() : nullptr;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      std::uint8_t* d = &layer.mask_rgba[i * 4];
      if (hair) {
        // Outside the hair: shaded, so what carves reads at a glance; the edge: outlined.
        const bool in = hair[i] != 0;
        const bool edge = in && ((x > 0 && !hair[i - 1]) || (x + 1 < w && !hair[i + 1]) ||
                                 (y > 0 && !hair[i - std::size_t(w)]) || (y + 1 < h && !hair[i + std::size_t(w)]));
        if (edge) {
          d[0] = 255, d[1] = 220, d[2] = 80, d[3] = 220;
          continue;
        }
        if (!in) d[0] = 15, d[1] = 20, d[2] = 45, d[3] = 140;
      }
      if (labels.data[i] == 1) d[0] = 70, d[1] = 220, d[2] = 110, d[3] = 115;
      else if (labels.data[i] == 2) d[0] = 235, d[1] = 70, d[2] = 60, d[3] = 115;
    }
}

void App::draw_mask_brush(Slot slot, const Rect& r, ImDrawList* dl) {
  const int v = doc_view(slot);
  const ImGuiIO& io = ImGui::GetIO();
  const bool here = mouse_owner ? *mouse_owner == slot : r.contains(io.MousePos);
  if (v < 0 || !here) return;
  const tools::PhotoViewContext ctx = photo_context(slot, r);
  const auto& al = session.document().views[std::size_t(v)].alignment;
  const glm::dvec2 cursor(io.MousePos.x - r.min.x, io.MousePos.y - r.min.y);
  const glm::dvec2 at = tools::screen_to_photo(ctx.view2d, ctx.viewport, al, cursor);
  const float radius = float(mask_brush.radius_px() * tools::screen_pixels_per_photo_pixel(ctx, al, at));
  // The mode the next press paints (Shift/Alt held invert it), so the circle says what will happen.
  const project::MaskEditMode mode = mask_brush.dragging() && mask_brush.active_edit()
                                         ? mask_brush.active_edit()->mode
                                         : mask_brush.mode_for({io.KeyShift, io.KeyCtrl, io.KeyAlt});
  const bool add = mode == project::MaskEditMode::Add;
  const ImU32 col = add ? IM_COL32(90, 240, 130, 255) : IM_COL32(255, 90, 80, 255);
  dl->AddCircle(io.MousePos, std::max(radius, 1.0f), IM_COL32(0, 0, 0, 160), 64, 3.0f);
  dl->AddCircle(io.MousePos, std::max(radius, 1.0f), col, 64, 1.5f);
  const std::string label = fmt::format("{} {:.0f} px", add ? "add" : "remove", mask_brush.radius_px());
  dl->AddText(ImVec2(io.MousePos.x + radius * 0.72f + 4, io.MousePos.y + radius * 0.72f + 2), col, label.c_str());
}

const std::vector<std::vector<glm::dvec2>>& App::silhouette(project::ViewSide side, double yaw) {
  const std::string key = fmt::format("{}|{}|{}", int(side), yaw, static_cast<const void*>(head_source));
  if (auto it = silhouettes.find(key); it != silhouettes.end()) return it->second;
  auto& loops = silhouettes[key];
  if (!snapshot || !snapshot->head) return loops;
  // Rasterise the head's triangles in head-view cm at 1 mm and trace the outline.
  const session::DrawMesh& m = *snapshot->head;
  const sketch::ViewFrame f = sketch::view_frame(side, yaw);
  std::vector<cv::Point2d> uv(m.positions.size());
  double lo_u = 1e30, lo_v = 1e30, hi_u = -1e30, hi_v = -1e30;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const glm::dvec3 q = sketch::to_view(f, glm::dvec3(m.positions[i]));
    uv[i] = {q.x, q.y};
    lo_u = std::min(lo_u, q.x), hi_u = std::max(hi_u, q.x), lo_v = std::min(lo_v, q.y), hi_v = std::max(hi_v, q.y);
  }
  if (uv.empty()) return loops;
  const double res = 10.0;  // pixels per cm
  const int W = int((hi_u - lo_u) * res) + 4, H = int((hi_v - lo_v) * res) + 4;
  cv::Mat mask(H, W, CV_8U, cv::Scalar(0));
  auto px = [&](const cv::Point2d& p) { return cv::Point(int((p.x - lo_u) * res) + 2, int((hi_v - p.y) * res) + 2); };
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const cv::Point tri[3] = {px(uv[m.indices[t]]), px(uv[m.indices[t + 1]]), px(uv[m.indices[t + 2]])};
    cv::fillConvexPoly(mask, tri, 3, cv::Scalar(255));
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  for (const auto& c : contours) {
    std::vector<glm::dvec2> loop;
    for (const cv::Point& p : c) loop.emplace_back((p.x - 2) / res + lo_u, hi_v - (p.y - 2) / res);
    loops.push_back(std::move(loop));
  }
  return loops;
}

void App::draw_photo_overlays(Slot slot, const Rect& r, ImDrawList* dl) {
  const int v = doc_view(slot);
  const project::Document& doc = session.document();
  const glm::dvec2 viewport(r.width(), r.height());
  const tools::View2D& v2 = view2d[int(slot)];
  const project::View shown = slot_view(slot);
  const project::ViewSide side = shown.side;
  const double yaw = shown.yaw;
  const sketch::ViewFrame frame = sketch::view_frame(side, yaw);
  auto head_px = [&](glm::dvec2 cm) {
    const glm::dvec2 s = tools::head_to_screen(v2, viewport, cm);
    return ImVec2(r.min.x + float(s.x), r.min.y + float(s.y));
  };
  auto world_px = [&](const glm::vec3& p) {
    const glm::dvec3 q = sketch::to_view(frame, glm::dvec3(p));
    return head_px({q.x, q.y});
  };
  if (v < 0) {
    dl->AddText(ImVec2(r.min.x + 6, r.min.y + 22), IM_COL32(180, 180, 190, 255),
                "No photo: drop an image here or use Photos > Open in the panel");
  } else if (!photos[int(slot)].error.empty()) {
    dl->AddText(ImVec2(r.min.x + 6, r.min.y + 22), IM_COL32(255, 120, 100, 255), photos[int(slot)].error.c_str());
  }
  if (show_silhouette)
    for (const auto& loop : silhouette(side, yaw)) {
      std::vector<ImVec2> pts;
      for (const auto& p : loop) pts.push_back(head_px(p));
      if (pts.size() > 2) dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(240, 240, 240, 150), ImDrawFlags_Closed, 1.5f);
    }
  if (show_surfaces && snapshot && snapshot->surfaces)
    for (const auto& m : *snapshot->surfaces)
      for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const ImVec2 a = world_px(m.positions[m.indices[t]]), b = world_px(m.positions[m.indices[t + 1]]),
                     c = world_px(m.positions[m.indices[t + 2]]);
        dl->AddTriangleFilled(a, b, c, IM_COL32(90, 200, 120, 40));
      }
  if (show_curves && snapshot && snapshot->curves)
    for (const auto& cu : *snapshot->curves) {
      std::vector<ImVec2> pts;
      if (cu.view == v && v >= 0) {
        const auto& al = doc.views[std::size_t(v)].alignment;
        for (const auto& p : cu.photo) {
          const glm::dvec2 s = tools::photo_to_screen(v2, viewport, al, glm::dvec2(p));
          pts.emplace_back(r.min.x + float(s.x), r.min.y + float(s.y));
        }
        const bool sel = std::any_of(strokes.selected_strokes().begin(), strokes.selected_strokes().end(),
                                     [&](const project::StrokeRef& s) { return s.view == cu.view && s.stroke == cu.stroke; });
        if (pts.size() > 1) dl->AddPolyline(pts.data(), int(pts.size()), sel ? IM_COL32(255, 170, 40, 255) : IM_COL32(60, 210, 255, 255), 0, 2.0f);
      } else {
        for (const auto& p : cu.lifted) pts.push_back(world_px(p));
        if (pts.size() > 1) dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(200, 120, 255, 170), 0, 1.5f);
      }
    }
  // Control points of this view's strokes (from the document: they show before the worker ran).
  if (v >= 0) {
    const auto& view = doc.views[std::size_t(v)];
    for (std::size_t s = 0; s < view.strokes.size(); ++s)
      for (std::size_t k = 0; k < view.strokes[s].points.size(); ++k) {
        const glm::dvec2 sp = tools::photo_to_screen(v2, viewport, view.alignment, view.strokes[s].points[k]);
        const ImVec2 c(r.min.x + float(sp.x), r.min.y + float(sp.y));
        const auto sel = strokes.selected_point();
        const bool hot = sel && sel->view == v && sel->stroke == int(s) && sel->point == int(k);
        dl->AddRectFilled(ImVec2(c.x - 3, c.y - 3), ImVec2(c.x + 3, c.y + 3), hot ? IM_COL32(255, 230, 80, 255) : IM_COL32(255, 255, 255, 230));
      }
    if (auto p = strokes.pending_point(); p && strokes.pending_view() == v) {
      const glm::dvec2 sp = tools::photo_to_screen(v2, viewport, view.alignment, *p);
      dl->AddCircleFilled(ImVec2(r.min.x + float(sp.x), r.min.y + float(sp.y)), 4, IM_COL32(255, 230, 80, 255));
    }
  }
  if (tool == ToolMode::Mask) {
    draw_mask_brush(slot, r, dl);
    // Say when this view's mask does not carve (the pipeline's reason: empty, no alpha, ...).
    if (v >= 0 && snapshot && snapshot->view_masks && std::size_t(v) < snapshot->view_masks->size()) {
      const session::ViewMask& m = (*snapshot->view_masks)[std::size_t(v)];
      const std::string line = m.used ? fmt::format("hair mask: {}, carves the volume", m.method)
                                      : fmt::format("hair mask not used: {}", m.skipped.empty() ? "the hull is off" : m.skipped);
      dl->AddText(ImVec2(r.min.x + 6, r.max.y - 18), m.used ? IM_COL32(255, 220, 80, 255) : IM_COL32(255, 140, 110, 255),
                  line.c_str());
    }
  }
  if (tool == ToolMode::Template) {
    draw_template_handles(tools::screen_projection(v2, viewport, slot_view(slot)), r, dl);
  }
  draw_selection(slot, tools::screen_projection(v2, viewport, slot_view(slot)), r, dl);
  if (auto band = volume_tool.rubber_band(); band && mouse_owner == slot) {
    const ImVec2 a(r.min.x + float(band->first.x), r.min.y + float(band->first.y));
    const ImVec2 b(r.min.x + float(band->second.x), r.min.y + float(band->second.y));
    if (volume_tool.shape() == tools::VolumeShape::Box) dl->AddRect(a, b, IM_COL32(255, 200, 60, 255));
    else dl->AddCircle(a, std::hypot(b.x - a.x, b.y - a.y), IM_COL32(255, 200, 60, 255), 48);
  }
}

void App::photo_view_input(Slot slot, const Rect& r) {
  const glm::dvec2 viewport(r.width(), r.height());
  const int v = doc_view(slot);
  tools::View2DTargets targets;
  if (v >= 0) {
    targets.alignment = &session.document().views[std::size_t(v)].alignment;
    targets.photo_size = glm::dvec2(photos[int(slot)].photo_size);
  }
  if (const auto box = head_box(slot)) targets.head_lo = box->first, targets.head_hi = box->second;
  const project::View frame_view = slot_view(slot);
  // Per event: a pan or zoom earlier in the same frame moves the view.
  auto projection = [&] { return tools::screen_projection(view2d[int(slot)], viewport, frame_view); };
  view2d_controls[int(slot)].set_preset(preset);
  for (const tools::InputEvent& e : view_events(r, raw_events)) {
    if (view2d_controls[int(slot)].handle(e, view2d[int(slot)], viewport, targets)) continue;
    tools::ToolResult res;
    const project::Document& doc = session.document();
    switch (tool) {
      case ToolMode::Sketch:
        if (v < 0) {
          if (e.type == tools::EventType::Press && e.button == tools::MouseButton::Left)
            status("open a photo in this view before sketching (Photos > Open, or drop a file)", true);
          continue;
        }
        // Lifted control points of the strokes of views across this one (not the ones looking
        // along the same axis, front and back): dragging one sets its depth.
        if (snapshot && snapshot->curves) {
          const glm::dvec3 axis = sketch::view_frame(doc.views[std::size_t(v)]).toward;
          std::vector<tools::LiftedPoint> lifted;
          for (const auto& cu : *snapshot->curves) {
            if (cu.view == v || cu.view < 0 || std::size_t(cu.view) >= doc.views.size()) continue;
            const glm::dvec3 other = sketch::view_frame(doc.views[std::size_t(cu.view)]).toward;
            if (std::fabs(glm::dot(axis, other)) > 0.9) continue;
            for (std::size_t k = 0; k < cu.lifted_control.size(); ++k)
              lifted.push_back({tools::PointRef{cu.view, cu.stroke, int(k)}, glm::dvec3(cu.lifted_control[k])});
          }
          res = depth_drag.handle(e, doc, v, projection(), lifted);
          if (!depth_drag.message().empty() && depth_drag.message() != status_text) status(depth_drag.message());
          if (res.consumed || depth_drag.dragging()) break;
        }
        res = strokes.handle(e, doc, photo_context(slot, r));
        break;
      case ToolMode::Align:
        if (v < 0) continue;
        res = align.handle(e, doc, photo_context(slot, r), targets.photo_size);
        if (!align.message().empty()) status(align.message());
        break;
      case ToolMode::Volume:
        res = volume_tool.handle(e, projection(), volume_bounds());
        if (!volume_tool.message().empty()) status(volume_tool.message());
        break;
      case ToolMode::Tie:
        res = tie_tool.handle(e, doc, projection());
        break;
      case ToolMode::Template:
        res = template_tool.handle(e, doc, projection());
        break;
      case ToolMode::Select:
        selection_input(slot, e, projection());
        break;
      case ToolMode::Mask:
        res = mask_brush.handle(e, doc, photo_context(slot, r));
        if (!mask_brush.message().empty() && mask_brush.message() != status_text) status(mask_brush.message(), v < 0);
        if (!res.commands.empty()) {
          const auto& edits = std::get<project::SetViewMask>(res.commands.back()).mask.edits;
          status(fmt::format("{} the hair mask of the {} view ({} brush strokes): the volume is carved again",
                             edits.back().mode == project::MaskEditMode::Add ? "painted hair into" : "erased hair from",
                             slot_name(slot), edits.size()));
        }
        break;
    }
    const bool released = e.type == tools::EventType::Release;
    if (!res.commands.empty()) apply_all(std::move(res.commands));
    if (released) {
      session.seal();
      if (tool == ToolMode::Sketch) latency = PendingLatency{session.revision(), std::chrono::steady_clock::now(), std::nullopt};
    }
  }
}

}  // namespace coif::app
