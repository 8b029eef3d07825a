// Feedback that tells the truth (issue 14 item 4): the views say when the hair they show is not
// the document's (an update running, or the last one failed: the hair is from before the
// change), and where the cursor is, in cm, in every view.
#include <cmath>

#include <fmt/format.h>

#include "app_state.h"
#include "coif/tools/selection_tool.h"
#include "coif/tools/view2d.h"

namespace coif::app {

std::optional<std::string> App::hair_out_of_date() const {
  const session::WorkerProgress wp = worker.progress();
  if (wp.busy) return fmt::format("out of date: updating {} {:.0f}%", wp.stage.empty() ? "..." : wp.stage,
                                  100.0 * wp.fraction);
  if (snapshot && snapshot->outcome == session::UpdateOutcome::Failed)
    return std::string("out of date: the last update failed (see the status bar); this is the hair from before");
  if (snapshot && snapshot->revision < session.revision()) return std::string("out of date: update pending");
  return std::nullopt;
}

void App::draw_feedback(Slot slot, const Rect& r, ImDrawList* dl) {
  const ImGuiIO& io = ImGui::GetIO();
  // Out-of-date hair: the 3D view dims and says so, instead of passing old hair off as current.
  if (slot == Slot::Perspective && shown_strands) {
    if (const auto why = hair_out_of_date()) {
      const bool failed = snapshot && snapshot->outcome == session::UpdateOutcome::Failed && !worker.busy();
      dl->AddRectFilled(r.min, r.max, IM_COL32(10, 10, 14, 90));
      const ImU32 col = failed ? IM_COL32(255, 110, 90, 255) : IM_COL32(240, 200, 90, 255);
      dl->AddRectFilled(ImVec2(r.min.x, r.min.y + 20), ImVec2(r.max.x, r.min.y + 40), IM_COL32(20, 20, 24, 200));
      dl->AddText(ImVec2(r.min.x + 6, r.min.y + 22), col, why->c_str());
      dl->AddRect(r.min, r.max, col, 0, 0, 2.0f);
    }
  }
  // Where the cursor is, in cm: head-view (u, v) in a photo view, the head's surface in 3D.
  if (!r.contains(io.MousePos)) return;
  const glm::dvec2 cursor(io.MousePos.x - r.min.x, io.MousePos.y - r.min.y);
  const glm::dvec2 viewport(r.width(), r.height());
  std::string text;
  if (slot == Slot::Perspective) {
    if (snapshot && snapshot->head) {
      if (!(cursor_cache.px == cursor) || cursor_cache.mesh != snapshot->head.get() || cursor_cache.camera != camera) {
        cursor_cache.px = cursor;
        cursor_cache.mesh = snapshot->head.get();
        cursor_cache.camera = camera;
        const tools::ScreenProjection sp = tools::screen_projection(camera, viewport);
        cursor_cache.hit = tools::ray_mesh_hit(tools::pixel_ray(sp, cursor), snapshot->head->positions,
                                               snapshot->head->indices);
      }
      text = cursor_cache.hit ? fmt::format("head at x {:.1f}  y {:.1f}  z {:.1f} cm", cursor_cache.hit->x,
                                            cursor_cache.hit->y, cursor_cache.hit->z)
                              : std::string("off the head");
    }
  } else {
    const glm::dvec2 uv = tools::screen_to_head(view2d[int(slot)], viewport, cursor);
    text = fmt::format("u {:.1f}  v {:.1f} cm ({:.1f} px/cm)", uv.x, uv.y, view2d[int(slot)].pixels_per_cm);
  }
  if (text.empty()) return;
  const ImVec2 size = ImGui::CalcTextSize(text.c_str());
  const ImVec2 at(r.max.x - size.x - 6, r.max.y - size.y - 4);
  dl->AddRectFilled(ImVec2(at.x - 3, at.y - 1), ImVec2(r.max.x - 2, r.max.y - 2), IM_COL32(20, 20, 24, 170));
  dl->AddText(at, IM_COL32(210, 210, 220, 255), text.c_str());
}

}  // namespace coif::app
