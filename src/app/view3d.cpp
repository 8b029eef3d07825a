// The 3D view: two renderers on their own threads (render_service.h) draw head and hair: the
// preview pass (render/preview_renderer.h) first, after opening, after every edit and on every
// frame while the camera moves, and the full-quality K-buffer renderer when the camera stops.
// Which frame is shown for which camera and hair is frame_choice.h's rule. Guide surfaces,
// lifted splines and volume cells are drawn over it as overlays, with the shown image's camera.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "app_state.h"
#include "coif/core/log.h"
#include "coif/render/project_look.h"

namespace coif::app {

std::vector<tools::InputEvent> view_events(const Rect& r, const std::vector<RawEvent>& raw);

namespace {

void grow_bounds(glm::dvec3& lo, glm::dvec3& hi, const std::vector<glm::vec3>& points) {
  for (const auto& p : points) lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
}

ImU32 cell_color(session::CellState s, bool all) {
  switch (s) {
    case session::CellState::Free: return all ? IM_COL32(160, 160, 170, 40) : 0;
    case session::CellState::Body: return all ? IM_COL32(150, 60, 60, 60) : 0;
    case session::CellState::Surface: return IM_COL32(90, 220, 120, 200);
    case session::CellState::Scalp: return IM_COL32(90, 150, 255, 200);
    case session::CellState::Skin: return IM_COL32(240, 210, 90, 160);
    case session::CellState::Deleted: return IM_COL32(255, 80, 70, 200);
    case session::CellState::Selected: return IM_COL32(255, 160, 40, 230);
    default: return 0;
  }
}

}  // namespace

tools::VolumeBounds App::volume_bounds() const {
  tools::VolumeBounds b;
  if (snapshot && snapshot->volume && snapshot->volume->cell_size > 0) {
    const auto& v = *snapshot->volume;
    b.lo = glm::dvec3(v.origin);
    b.hi = glm::dvec3(v.origin) + glm::dvec3(v.dims) * double(v.cell_size);
  }
  return b;
}

float App::preview_density() const {
  if (!options.preview_strands || !shown_strands || shown_strands->strand_count() == 0) return 1.0f;
  return std::max(1.0f, float(session.document().parameters.growth.strand_count) /
                            float(shown_strands->strand_count()));
}

render::RenderSettings App::full_render_settings(int w, int h) const {
  render::RenderSettings full = render_settings;
  full.width = std::uint32_t(w);
  full.height = std::uint32_t(h);
  render::apply_project_look(session.document().parameters.render, full);
  // A preview grown with fewer strands than the project asks for stands for all of them.
  full.strand_density = preview_density();
  return full;
}

void App::frame_all(const Rect& r) {
  const bool empty = scene_lo.x > scene_hi.x;
  tools::frame(camera, empty ? glm::dvec3(-15) : scene_lo, empty ? glm::dvec3(15) : scene_hi,
               double(r.width()) / std::max(1.0, double(r.height())));
}

const ComposedView& App::view3d_pixels(const Rect& r, ImVec2 fb) {
  const int w = std::max(16, int(r.width() * fb.x)), h = std::max(16, int(r.height() * fb.y));
  // What to draw: the snapshot's head and final strands.
  const bool new_head = snapshot && snapshot->head && snapshot->head.get() != head_source;
  const bool new_strands = snapshot && snapshot->strands != shown_strands;
  if (new_head) {
    head_source = snapshot->head.get();
    auto m = std::make_shared<head::MeshArrays>();
    m->positions = snapshot->head->positions;
    m->indices = snapshot->head->indices;
    head_mesh = std::move(m);
    silhouettes.clear();
  }
  if (new_strands) {
    shown_strands = snapshot->strands;
    // The photo views' hair draws a thinned groom in this order (photo_hair.cpp).
    if (shown_strands) lod_order = render::lod_order(*shown_strands);
  }
  if (new_head || new_strands) {
    scene_lo = glm::dvec3(1e30), scene_hi = glm::dvec3(-1e30);
    if (head_mesh) grow_bounds(scene_lo, scene_hi, head_mesh->positions);
    if (shown_strands) grow_bounds(scene_lo, scene_hi, shown_strands->positions);
  }
  if (!camera_framed && (head_mesh || shown_strands)) {
    frame_all(r);
    camera_framed = true;
  }

  const render::RenderSettings full = full_render_settings(w, h);
  // Every frame is keyed by its camera (with the view's size) and the scene's version, raised
  // whenever the hair, the head or the look changes (frame_choice.h).
  const std::string scene_text = fmt::format(
      "{}|{}|{},{},{}|{},{},{}|{},{},{}|{}|{}|{}|{}", static_cast<const void*>(shown_strands.get()),
      static_cast<const void*>(head_mesh.get()), full.key.position.x, full.key.position.y,
      full.key.position.z, full.fill.position.x, full.fill.position.y, full.fill.position.z,
      full.hair.base_color.r, full.hair.base_color.g, full.hair.base_color.b, full.exposure,
      int(full.shading_model), full.k_nearest, full.shadow.enabled);
  if (scene_text != view_scene_text) {
    view_scene_text = scene_text;
    ++view_scene_version;
  }
  const FrameKey current{fmt::format("{},{},{},{},{},{},{},{}|{}x{}", camera.target.x, camera.target.y,
                                     camera.target.z, camera.yaw, camera.pitch, camera.distance,
                                     camera.fov_y, int(camera.projection), w, h),
                         view_scene_version};
  const bool moving = navigation.moving(now_seconds());

  // A finished frame is shown only when it is of the current camera and scene.
  auto receive = [&](RenderResult res) {
    const auto it = request_info.find(res.id);
    if (it == request_info.end()) return;
    const FrameRequest info = it->second;
    request_info.erase(it);
    if (!frame_choice.arrived(info.kind, info.key, current)) return;
    if (moving && info.kind == FrameKind::Preview) {
      orbit_last = std::chrono::steady_clock::now();
      if (orbit_frames++ == 0) orbit_started = orbit_last;
      orbit_render_ms += res.wall_ms;
    }
    view3d_image = std::move(res.image);
    view3d_camera = info.camera;
    view3d_revision = info.revision;
    view3d.key.clear();
    const auto since = [](std::chrono::steady_clock::time_point t) {
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    };
    const bool is_full = info.kind == FrameKind::Full;
    if (!first_frame_reported) {
      first_frame_reported = true;
      log::info("first 3D frame {:.0f} ms after start ({}, {} strands, {:.0f} ms to render)", since(started),
                is_full ? "full quality" : "preview", shown_strands ? shown_strands->strand_count() : 0,
                res.wall_ms);
    }
    if (is_full && !first_full_frame_reported) {
      first_full_frame_reported = true;
      log::info("first full-quality 3D frame {:.0f} ms after start ({:.0f} ms to render)", since(started),
                res.wall_ms);
    }
    if (latency && view3d_revision >= latency->revision && shown_strands) {
      const double ms = since(latency->released);
      if (!is_full && !latency->preview_ms) {
        latency->preview_ms = ms;
        log::info("{} to the first preview frame: {:.0f} ms ({} strands; the pipeline update took "
                  "{:.0f} ms)", latency->what, ms, shown_strands->strand_count(), snapshot ? snapshot->update_seconds * 1000.0 : 0.0);
      }
      if (is_full) {
        log::info("{} to updated 3D view: {:.0f} ms at full quality, {:.0f} ms to the first "
                  "preview ({} strands; the pipeline update took {:.0f} ms)", latency->what, ms,
                  latency->preview_ms.value_or(ms), shown_strands->strand_count(),
                  snapshot ? snapshot->update_seconds * 1000.0 : 0.0);
        latency.reset();
      }
    }
  };

  if (head_mesh || shown_strands) {
    const bool preview_works = previewer && !previewer->error();
    const FrameChoice::Requests want = frame_choice.plan(current, moving, preview_works);
    auto post = [&](RenderService& service, FrameKind kind) {
      RenderRequest req;
      req.id = next_request++;
      req.camera = tools::to_render_camera(camera);
      req.head = head_mesh;
      req.strands = shown_strands;
      req.settings = full;
      const std::uint64_t id = req.id;
      request_info[id] = {kind, current, camera, snapshot ? snapshot->revision : 0};
      service.request(std::move(req));
      return id;
    };
    if (want.full) post(*renderer, FrameKind::Full);
    if (want.preview) {
      const std::uint64_t id = post(*previewer, FrameKind::Preview);
      // While the camera moves, this frame waits for the preview of the camera it shows (a
      // bounded wait: a frame of the preview pass takes tens of milliseconds), so the hair and
      // the overlays drawn over it show the same camera.
      if (moving) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(400);
        while (std::chrono::steady_clock::now() < deadline) {
          auto res = previewer->take_waiting(std::chrono::duration_cast<std::chrono::milliseconds>(
              deadline - std::chrono::steady_clock::now()));
          if (!res) break;
          const bool ours = res->id == id;
          receive(std::move(*res));
          if (ours) break;
        }
      }
    }
  }
  if (previewer)
    if (auto res = previewer->take()) receive(std::move(*res));
  // When a camera move ends, how often the hair followed it (app_bench.sh reads this line).
  if (!moving && orbit_frames > 0) {
    const double s_moving = std::chrono::duration<double>(orbit_last - orbit_started).count();
    if (orbit_frames > 1)
      log::info("camera move: {} preview frames in {:.2f} s ({:.1f} per second, {:.0f} ms each to render, "
                "{} strands at {}x{})", orbit_frames, s_moving, double(orbit_frames - 1) / std::max(s_moving, 1e-3),
                orbit_render_ms / orbit_frames, shown_strands ? shown_strands->strand_count() : 0, w, h);
    orbit_frames = 0;
    orbit_render_ms = 0;
  }
  if (auto res = renderer->take()) receive(std::move(*res));
  // Requests older than the newest answered one were superseded in their service.
  while (request_info.size() > 64) request_info.erase(request_info.begin());

  // The shown image at the view's size (one from before a resize is scaled).
  if (view3d.key.empty() || view3d.width != w || view3d.height != h) {
    view3d.key = "shown";
    view3d.width = w;
    view3d.height = h;
    if (view3d_image.width == 0) {
      view3d.rgba.assign(std::size_t(w) * std::size_t(h) * 4, 255);
      for (std::size_t i = 0; i < view3d.rgba.size(); i += 4)
        view3d.rgba[i] = 11, view3d.rgba[i + 1] = 13, view3d.rgba[i + 2] = 16;
    } else if (view3d_image.width == std::uint32_t(w) && view3d_image.height == std::uint32_t(h)) {
      view3d.rgba = view3d_image.rgba;
    } else {
      view3d.rgba = render::upscale(view3d_image, std::uint32_t(w), std::uint32_t(h)).rgba;
    }
  }
  return view3d;
}

void App::draw_view3d_overlays(const Rect& r, ImDrawList* dl) {
  const glm::dvec2 viewport(r.width(), r.height());
  // Drawn with the camera of the image under them, so splines never sit on hair of another
  // camera (while the camera moves the view waits for each new camera's preview).
  const tools::ScreenProjection sp =
      tools::screen_projection(view3d_image.width > 0 ? view3d_camera : camera, viewport);
  auto px = [&](const glm::vec3& p) -> std::optional<ImVec2> {
    const auto q = tools::to_pixel(sp, glm::dvec3(p));
    if (!q) return std::nullopt;
    return ImVec2(r.min.x + float(q->x), r.min.y + float(q->y));
  };
  if (show_surfaces_3d && snapshot && snapshot->surfaces)
    for (const auto& m : *snapshot->surfaces)
      for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const auto a = px(m.positions[m.indices[t]]), b = px(m.positions[m.indices[t + 1]]),
                   c = px(m.positions[m.indices[t + 2]]);
        if (a && b && c) dl->AddTriangleFilled(*a, *b, *c, IM_COL32(90, 200, 120, 35));
      }
  if (show_curves && snapshot && snapshot->curves)
    for (const auto& cu : *snapshot->curves) {
      std::vector<ImVec2> pts;
      for (const auto& p : cu.lifted)
        if (auto q = px(p)) pts.push_back(*q);
      if (pts.size() > 1) dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(200, 120, 255, 200), 0, 1.5f);
    }
  if (show_voxels && snapshot && snapshot->volume) {
    const session::VolumeCells& v = *snapshot->volume;
    const float s = std::max(1.5f, float(tools::pixels_per_cm(sp, camera.target) * v.cell_size * 0.25));
    for (int k = 0; k < v.dims.z; ++k)
      for (int j = 0; j < v.dims.y; ++j)
        for (int i = 0; i < v.dims.x; ++i) {
          const std::size_t idx = std::size_t(i) + std::size_t(v.dims.x) * (std::size_t(j) + std::size_t(v.dims.y) * std::size_t(k));
          const ImU32 c = cell_color(v.state[idx], show_free_cells);
          if (!c) continue;
          const glm::vec3 centre = v.origin + (glm::vec3(i, j, k) + 0.5f) * v.cell_size;
          if (auto q = px(centre)) dl->AddRectFilled(ImVec2(q->x - s, q->y - s), ImVec2(q->x + s, q->y + s), c);
        }
  }
  if (tool == ToolMode::Template) draw_template_handles(sp, r, dl);
  draw_ties(sp, r, dl);
  draw_selection(Slot::Perspective, sp, r, dl);  // selection_overlay.cpp
  if (renderer->busy() || (previewer && previewer->busy()))
    dl->AddText(ImVec2(r.max.x - 80, r.min.y + 4), IM_COL32(200, 200, 120, 255),
                renderer->busy() ? "rendering" : "preview");
  if (auto e = renderer->error())
    dl->AddText(ImVec2(r.min.x + 6, r.min.y + 22), IM_COL32(255, 120, 100, 255), e->message.c_str());
  else if (auto pe = previewer ? previewer->error() : std::nullopt)
    dl->AddText(ImVec2(r.min.x + 6, r.min.y + 22), IM_COL32(255, 120, 100, 255), pe->message.c_str());
  if (auto band = volume_tool.rubber_band(); band && mouse_owner == Slot::Perspective) {
    const ImVec2 a(r.min.x + float(band->first.x), r.min.y + float(band->first.y));
    const ImVec2 b(r.min.x + float(band->second.x), r.min.y + float(band->second.y));
    dl->AddRect(a, b, IM_COL32(255, 200, 60, 255));
  }
}

void App::view3d_input(const Rect& r) {
  const glm::dvec2 viewport(r.width(), r.height());
  tools::NavigationOptions no = navigation.options();
  no.preset = preset;
  navigation.set_options(no);
  tools::FrameTargets targets;
  if (scene_lo.x <= scene_hi.x) targets.scene_lo = scene_lo, targets.scene_hi = scene_hi;
  // F frames the selected strokes (their lifted splines).
  if (snapshot && snapshot->curves && !strokes.selected_strokes().empty()) {
    glm::dvec3 slo(1e30), shi(-1e30);
    for (const auto& cu : *snapshot->curves)
      for (const auto& ref : strokes.selected_strokes())
        if (ref.view == cu.view && ref.stroke == cu.stroke) grow_bounds(slo, shi, cu.lifted);
    if (slo.x <= shi.x) targets.selection_lo = slo, targets.selection_hi = shi;
  }
  for (const tools::InputEvent& e : view_events(r, raw_events)) {
    if (navigation.handle(e, camera, viewport, now_seconds(), targets)) continue;
    tools::ToolResult res;
    const tools::ScreenProjection sp = tools::screen_projection(camera, viewport);
    if (tool == ToolMode::Volume) {
      res = volume_tool.handle(e, sp, volume_bounds());
      if (!volume_tool.message().empty()) status(volume_tool.message());
    } else if (tool == ToolMode::Template) {
      res = template_tool.handle(e, session.document(), sp);
    } else if (tool == ToolMode::Tie) {
      res = tie_tool.handle(e, session.document(), sp);
    } else if (tool == ToolMode::Select) {
      selection_input(Slot::Perspective, e, sp);  // selection_overlay.cpp
    }
    if (!res.commands.empty()) apply_all(std::move(res.commands));
    if (e.type == tools::EventType::Release) session.seal();
  }
}

void App::draw_template_handles(const tools::ScreenProjection& projection, const Rect& r, ImDrawList* dl) {
  const ImU32 colors[4] = {IM_COL32(235, 80, 80, 255), IM_COL32(90, 220, 90, 255),
                           IM_COL32(90, 140, 255, 255), IM_COL32(240, 240, 240, 255)};
  for (const tools::Handle& h : template_tool.handles(session.document(), projection)) {
    const ImVec2 a(r.min.x + float(h.a_px.x), r.min.y + float(h.a_px.y));
    const ImVec2 b(r.min.x + float(h.b_px.x), r.min.y + float(h.b_px.y));
    const ImU32 c = colors[std::clamp(h.axis, 0, 3)];
    const float w = template_tool.active_axis() == h.axis ? 3.5f : 2.0f;
    if (h.ring) dl->AddCircle(a, float(h.ring_radius_px), c, 48, w);
    else if (h.axis == 3) dl->AddRect(ImVec2(a.x - 5, a.y - 5), ImVec2(a.x + 5, a.y + 5), c, 0, 0, w);
    else {
      dl->AddLine(a, b, c, w);
      dl->AddCircleFilled(b, 4.5f, c);
    }
  }
}

void App::draw_ties(const tools::ScreenProjection& projection, const Rect& r, ImDrawList* dl) {
  const project::Document& doc = session.document();
  auto at = [&](glm::dvec2 p) { return ImVec2(r.min.x + float(p.x), r.min.y + float(p.y)); };
  for (std::size_t i = 0; i < doc.ties.size(); ++i) {
    const bool selected = tool == ToolMode::Tie && tie_tool.selected() == int(i);
    const ImU32 c = selected ? IM_COL32(255, 200, 60, 255) : IM_COL32(220, 170, 90, 170);
    const auto ring = tie_tool.ring_px(doc, int(i), projection);
    for (std::size_t k = 1; k < ring.size(); ++k) dl->AddLine(at(ring[k - 1]), at(ring[k]), c, selected ? 2.5f : 1.5f);
  }
  if (tool != ToolMode::Tie) return;
  if (auto h = tie_tool.handles_px(doc, projection)) {
    dl->AddCircleFilled(at(h->first), 5.0f, IM_COL32(240, 240, 240, 255));
    dl->AddCircleFilled(at(h->second), 4.5f, IM_COL32(255, 200, 60, 255));
  }
}

}  // namespace coif::app
