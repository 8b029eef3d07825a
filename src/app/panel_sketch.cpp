// The Sketch panel's parts for issue 13: "Suggest strokes" (sketch/suggest_view.h on the
// snapshot's mask and field of the chosen view, added as one AddStrokes edit: one undo step
// removes them all, and they are ordinary strokes to edit or delete afterwards) and each photo's
// weight in the field solve (SetViewPhotoWeight, merged while dragged, sealed on release).
#include <fmt/format.h>
#include <imgui.h>

#include "app_state.h"
#include "coif/core/log.h"
#include "coif/head/head_model.h"
#include "coif/imaging/hair_mask.h"
#include "coif/project/commands.h"
#include "coif/sketch/sketch.h"
#include "coif/sketch/suggest_view.h"

namespace coif::app {

namespace {

// The snapshot's mask of a view as the hull used it, when it has one at the photo's size.
std::optional<imaging::HairMask> snapshot_mask(const session::PipelineSnapshot* snap, int v) {
  if (snap == nullptr || !snap->view_masks || std::size_t(v) >= snap->view_masks->size())
    return std::nullopt;
  const session::ViewMask& m = (*snap->view_masks)[std::size_t(v)];
  if (m.width <= 0 || m.height <= 0 || m.hair.size() != std::size_t(m.width) * m.height)
    return std::nullopt;
  return imaging::HairMask{m.width, m.height, m.hair};
}

std::optional<imaging::OrientationField> snapshot_field(const session::PipelineSnapshot* snap, int v) {
  if (snap == nullptr || !snap->view_fields || std::size_t(v) >= snap->view_fields->size())
    return std::nullopt;
  const session::ViewField& f = (*snap->view_fields)[std::size_t(v)];
  if (f.width <= 0 || f.height <= 0) return std::nullopt;
  return imaging::OrientationField{f.width, f.height, f.angle, f.confidence};
}

}  // namespace

void App::suggest_strokes_in(Slot slot, int count) {
  const project::Document& doc = session.document();
  const int v = doc_view(slot);
  if (v < 0) {
    status(fmt::format("the {} view has no photo to suggest strokes on", slot_name(slot)), true);
    return;
  }
  // The head orients the strokes (away from the scalp); loaded once per document head.
  if (!suggest_head || !(suggest_head_key == doc.head)) {
    auto h = sketch::load_project_head(doc);
    if (!h) {
      status(h.error().message, true);
      return;
    }
    suggest_head = std::make_shared<head::HeadModel>(std::move(*h));
    suggest_head_key = doc.head;
  }
  const auto mask = snapshot_mask(snapshot.get(), v);
  const auto field = snapshot_field(snapshot.get(), v);
  sketch::SuggestOptions o;
  o.count = count;
  auto s = sketch::suggest_view_strokes(doc, std::size_t(v), suggest_head.get(),
                                        mask ? &*mask : nullptr, field ? &*field : nullptr, o);
  if (!s) {
    status(s.error().message, true);
    return;
  }
  project::AddStrokes cmd = sketch::suggestion_command(doc, *s);
  const std::size_t n = cmd.strokes.size(), surfaces = cmd.surfaces.size();
  log::info("suggest: {} view: {} stroke(s) in {} surface(s) from {}", slot_name(slot), n,
            surfaces, s->mask_source);
  if (n == 0) {
    status(fmt::format("no confident hair streamlines to suggest in the {} view", slot_name(slot)), true);
    return;
  }
  apply(std::move(cmd), true);
  status(fmt::format("{} suggested stroke(s) in {} surface(s) in the {} view{}; Ctrl+Z removes them",
                     n, surfaces, slot_name(slot),
                     int(n) < count ? " (the hair region holds no more)" : ""));
}

void App::draw_sketch_suggestions() {
  ImGui::Separator();
  ImGui::TextUnformatted("Suggested strokes");
  static const char* kSlots[] = {"Front", "Side", "Back"};
  ImGui::SetNextItemWidth(80);
  ImGui::Combo("##suggest_view", &suggest_slot, kSlots, int(std::size(kSlots)));
  anchor("suggest.view");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::InputInt("strokes##suggest_count", &suggest_count);
  anchor("suggest.count");
  suggest_count = std::clamp(suggest_count, 1, 200);
  if (ImGui::Button("Suggest strokes")) suggest_strokes_in(Slot(suggest_slot), suggest_count);
  anchor("suggest.button");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Long, confident, well-spread streamlines of the photo's hair flow, in pairs "
                      "with a guide surface each; edit or delete them like drawn strokes");
}

void App::draw_photo_weights() {
  const project::Document& doc = session.document();
  ImGui::Separator();
  ImGui::TextUnformatted("Photo weight in the field (0: strokes only)");
  for (int s = 0; s < 3; ++s) {
    const int v = doc_view(Slot(s));
    if (v < 0) continue;
    ImGui::PushID(s + 700);
    double w = doc.views[std::size_t(v)].photo_weight;
    // The range of views[i].photo_weight (project limits::kPhotoWeight).
    const double lo = 0.0, hi = 20.0;
    if (ImGui::SliderScalar(slot_name(Slot(s)), ImGuiDataType_Double, &w, &lo, &hi, "%.2f"))
      apply(project::SetViewPhotoWeight{v, w});  // merged while dragged
    anchor(fmt::format("photo_weight.{}", slot_name(Slot(s))));
    if (ImGui::IsItemDeactivatedAfterEdit()) session.seal();
    ImGui::PopID();
  }
}

}  // namespace coif::app
