// The built hair over each photo, as the paper's workflow needs: the artist judges the 3D hair
// against the photo it came from. Each photo view asks a second render thread for the hair seen
// from that view's own orthographic camera (the View2D framing: head-view cm along the view's
// axis), with the head as a holdout so hair behind it stays hidden while the photo shows through,
// at reduced quality (these are overlays; the 3D view has the full-quality frames). Requests wait
// while the 3D view renders, so on two cores the 3D view keeps priority.
#include <algorithm>

#include <fmt/format.h>

#include "app_state.h"
#include "coif/core/log.h"
#include "coif/sketch/view_frame.h"

namespace coif::app {

void App::request_photo_hair(Slot slot, const Rect& r, ImVec2 fb) {
  if (!show_photo_hair || !shown_strands || shown_strands->strand_count() == 0) return;
  if (!photo_renderer) {
    render::ContextOptions ro;
    ro.validation = options.validation;
    ro.validation_log = photo_render_log;
    photo_renderer = std::make_unique<RenderService>(ro);
  }
  PhotoHair& ph = photo_hair[int(slot)];
  const int w = std::max(16, int(r.width() * fb.x)), h = std::max(16, int(r.height() * fb.y));
  const tools::View2D& v2 = view2d[int(slot)];
  const project::View view = slot_view(slot);
  const project::ViewSide side = view.side;
  const double yaw = view.yaw;
  const std::string key = fmt::format("{}|{}|{}x{}|{},{},{}|{}", int(side), yaw, w, h, v2.center.x, v2.center.y,
                                      v2.pixels_per_cm, static_cast<const void*>(shown_strands.get()));
  if (key == ph.requested_key) return;
  // One overlay at a time, and never while the pipeline updates or the 3D view renders (they
  // share two cores with it).
  if (renderer->busy() || photo_renderer->busy() || worker.busy()) return;
  const sketch::ViewFrame f = sketch::view_frame(side, yaw);
  render::Camera cam;
  cam.projection = render::Projection::Orthographic;
  cam.target = glm::vec3(sketch::to_world(f, v2.center, 0.0));
  cam.eye = glm::vec3(sketch::to_world(f, v2.center, 300.0));
  cam.up = glm::vec3(f.up);
  cam.ortho_half_height = float(0.5 * r.height() / v2.pixels_per_cm);
  const render::RenderSettings full = full_render_settings(w, h);
  // Half resolution and at most ~6k strands (density-compensated): an overlay, not the render.
  const float fraction = std::min(1.0f, 6000.0f / float(shown_strands->strand_count()));
  RenderRequest req;
  req.id = next_request++;
  req.camera = cam;
  req.head = head_mesh;
  req.strands = shown_strands;
  req.settings = render::interactive_settings(full, render::LodState{fraction, 0.5f});
  req.settings.background = glm::vec4(0.0f);
  req.settings.head_holdout = true;
  req.settings.strand_density = full.strand_density / fraction;
  if (fraction < 1.0f)
    req.subset = std::make_shared<std::vector<std::uint32_t>>(render::lod_subset(lod_order, fraction));
  ph.requested_key = key;
  ph.requested_id = req.id;
  photo_request_slot[req.id] = int(slot);
  photo_renderer->request(std::move(req));
}

void App::take_photo_hair() {
  if (!photo_renderer) return;
  auto res = photo_renderer->take();
  if (!res) return;
  auto it = photo_request_slot.find(res->id);
  if (it == photo_request_slot.end()) return;
  const int slot = it->second;
  photo_request_slot.erase(it);
  PhotoHair& ph = photo_hair[std::size_t(slot)];
  log::debug("photo hair for the {} view: {}x{}", slot_name(Slot(slot)), res->image.width, res->image.height);
  ph.image = std::move(res->image);
  ph.image_id = res->id;
}

void App::blend_photo_hair(Slot slot, ComposedView& out) {
  const PhotoHair& ph = photo_hair[int(slot)];
  if (!show_photo_hair || ph.image.width == 0 || out.width <= 0) return;
  const render::Image img = render::upscale(ph.image, std::uint32_t(out.width), std::uint32_t(out.height));
  // img.rgba is premultiplied by its alpha (transparent background).
  const float o = photo_hair_opacity;
  for (std::size_t i = 0; i + 3 < out.rgba.size() && i + 3 < img.rgba.size(); i += 4) {
    const float a = img.rgba[i + 3] / 255.0f * o;
    for (int c = 0; c < 3; ++c) {
      const float v = out.rgba[i + std::size_t(c)] * (1.0f - a) + img.rgba[i + std::size_t(c)] * o;
      out.rgba[i + std::size_t(c)] = std::uint8_t(std::clamp(v, 0.0f, 255.0f));
    }
  }
}

}  // namespace coif::app
