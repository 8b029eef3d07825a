// The hair selection in the app (issue 14 item 2): the Select tool's events from every view go
// to one tools::SelectionTool editing one tools::SelectionSet (window-free, tests/tools), the
// set is evaluated over the shown strands once per change, and the selected strands are drawn
// over every view, the photo views through their own orthographic camera and the 3D view
// through the orbit camera, so what a lasso took in the front view shows in the side view.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "app_state.h"
#include "coif/core/log.h"

namespace coif::app {

glm::dvec3 App::head_center() const {
  if (!snapshot || !snapshot->head || snapshot->head->positions.empty()) return glm::dvec3(0.0, 5.0, 0.0);
  glm::dvec3 lo(1e30), hi(-1e30);
  // The head part only: the top 30 cm of the mesh (the mesh goes down to the shoulders).
  for (const auto& p : snapshot->head->positions) hi = glm::max(hi, glm::dvec3(p));
  for (const auto& p : snapshot->head->positions)
    if (p.y > hi.y - 30.0) lo = glm::min(lo, glm::dvec3(p));
  return 0.5 * (lo + hi);
}

void App::selection_input(Slot slot, const tools::InputEvent& e, const tools::ScreenProjection& sp) {
  tools::HeadHit hit;
  if (snapshot && snapshot->head)
    hit = [mesh = snapshot->head](const tools::Ray& ray) {
      return tools::ray_mesh_hit(ray, mesh->positions, mesh->indices);
    };
  const std::uint64_t before = hair_selection.version();
  selection_tool.handle(e, sp, hair_selection, head_center(), hit);
  if (!selection_tool.message().empty()) status(selection_tool.message());
  if (hair_selection.version() != before && !selection_tool.dragging()) {
    const styling::Mask* m = selection_mask();
    log::info("selection: {} strands ({} in the {} view)", m ? selection_cache.count : 0,
              hair_selection.terms().empty() ? "none" : "drawn", slot_name(slot));
  }
}

const styling::Mask* App::selection_mask() {
  const Strands* strands = snapshot && snapshot->strands ? snapshot->strands.get() : nullptr;
  if (!strands) return nullptr;
  SelectionCache& c = selection_cache;
  if (c.version != hair_selection.version() || c.strands != strands) {
    c.version = hair_selection.version();
    c.strands = strands;
    auto m = hair_selection.evaluate(*strands);
    c.error = m ? "" : m.error().message;
    c.mask = m ? std::move(*m) : styling::Mask{};
    c.count = styling::count_selected(c.mask);
  }
  return c.error.empty() ? &c.mask : nullptr;
}

void App::draw_selection(Slot slot, const tools::ScreenProjection& sp, const Rect& r, ImDrawList* dl) {
  auto px = [&](const glm::dvec3& p) -> std::optional<ImVec2> {
    const auto q = tools::to_pixel(sp, p);
    if (!q) return std::nullopt;
    return ImVec2(r.min.x + float(q->x), r.min.y + float(q->y));
  };
  const styling::Mask* mask = selection_mask();
  if (mask && selection_cache.count > 0) {
    const Strands& s = *selection_cache.strands;
    // At most ~2500 strands drawn (evenly spread over the selection), every point: enough to
    // read the selected region without a 10k-strand overlay costing the frame.
    const std::size_t stride = std::max<std::size_t>(1, selection_cache.count / 2500);
    std::size_t seen = 0;
    std::vector<ImVec2> pts;
    for (std::size_t i = 0; i < s.strand_count(); ++i) {
      if (!(*mask)[i] || seen++ % stride) continue;
      pts.clear();
      for (const auto& p : s.strand_positions(i))
        if (auto q = px(glm::dvec3(p))) pts.push_back(*q);
      if (pts.size() > 1) dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(255, 150, 30, 150), 0, 1.2f);
      if (!pts.empty()) dl->AddCircleFilled(pts.front(), 1.5f, IM_COL32(255, 220, 90, 220));
    }
  }
  // The shape being drawn, in the view the drag started in.
  if (tool == ToolMode::Select && mouse_owner == slot && selection_tool.dragging()) {
    const auto& o = selection_tool.outline();
    const ImU32 col = IM_COL32(255, 230, 90, 255);
    auto at = [&](glm::dvec2 q) { return ImVec2(r.min.x + float(q.x), r.min.y + float(q.y)); };
    switch (selection_tool.options().shape) {
      case tools::SelectShape::Rect:
        if (o.size() >= 2) dl->AddRect(at(o[0]), at(o[1]), col, 0, 0, 1.5f);
        break;
      case tools::SelectShape::Lasso: {
        std::vector<ImVec2> pts;
        for (const auto& q : o) pts.push_back(at(q));
        if (pts.size() > 1) dl->AddPolyline(pts.data(), int(pts.size()), col, ImDrawFlags_Closed, 1.5f);
        break;
      }
      default: break;
    }
  }
  // The brush circle under the cursor.
  const ImGuiIO& io = ImGui::GetIO();
  const tools::SelectShape shape = selection_tool.options().shape;
  const bool here = mouse_owner ? *mouse_owner == slot : r.contains(io.MousePos);
  if (tool == ToolMode::Select && here &&
      (shape == tools::SelectShape::Brush || shape == tools::SelectShape::Scalp)) {
    const float radius = float(selection_tool.options().radius_px);
    const ImU32 col = io.KeyCtrl ? IM_COL32(255, 90, 80, 255) : IM_COL32(255, 230, 90, 255);
    dl->AddCircle(io.MousePos, radius, IM_COL32(0, 0, 0, 160), 48, 3.0f);
    dl->AddCircle(io.MousePos, radius, col, 48, 1.5f);
  }
  if (tool == ToolMode::Select && mask) {
    const std::string line = fmt::format("{} of {} strands selected", selection_cache.count,
                                         selection_cache.strands->strand_count());
    dl->AddText(ImVec2(r.min.x + 6, r.max.y - 34), IM_COL32(255, 200, 90, 255), line.c_str());
  } else if (tool == ToolMode::Select && !selection_cache.error.empty()) {
    dl->AddText(ImVec2(r.min.x + 6, r.max.y - 34), IM_COL32(255, 120, 100, 255), selection_cache.error.c_str());
  }
}

}  // namespace coif::app
