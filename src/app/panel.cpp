// The menus, the tool panel on the right, the status bar and the modal prompts. Every widget
// that changes the document builds a project::Command and goes through App::apply (undoable;
// sliders coalesce by merge key and are sealed when released).
#include <algorithm>
#include <cstring>

#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include "app_state.h"
#include "param_widgets.h"
#include "coif/core/log.h"
#include "coif/pipeline/strand_accounting.h"
#include "coif/pipeline/stroke_use.h"
#include "coif/session/file_dialog.h"

namespace coif::app {
namespace {

constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;

// A styling step's or template's free-form parameters: one widget per value.
bool edit_params(project::Params& params) {
  bool changed = false;
  for (auto& [name, value] : params) {
    ImGui::PushID(name.c_str());
    if (auto* b = std::get_if<bool>(&value)) changed |= ImGui::Checkbox(name.c_str(), b);
    else if (auto* d = std::get_if<double>(&value)) changed |= ImGui::InputDouble(name.c_str(), d, 0, 0, "%.4g");
    else if (auto* s = std::get_if<std::string>(&value)) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s", s->c_str());
      if (ImGui::InputText(name.c_str(), buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue)) {
        *s = buf;
        changed = true;
      }
    } else if (auto* v = std::get_if<std::vector<double>>(&value)) {
      for (std::size_t i = 0; i < v->size(); ++i) {
        ImGui::PushID(int(i));
        changed |= ImGui::InputDouble(i == 0 ? name.c_str() : "##more", &(*v)[i], 0, 0, "%.4g");
        ImGui::PopID();
      }
    }
    ImGui::PopID();
  }
  return changed;
}

}  // namespace

void App::draw_menu_bar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New")) {
      if (session.is_modified()) status("save or undo the changes first (the document is modified)", true);
      else session.new_document();
    }
    if (ImGui::MenuItem("Open...", "Ctrl+O"))
      ask_path("Open project", false, {".coif"}, [this](const auto& p) { open_project(p); });
    if (ImGui::MenuItem("Save", "Ctrl+S")) save();
    if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S"))
      ask_path("Save project as", true, {".coif"}, [this](const auto& p) { save_as(p); });
    ImGui::Separator();
    if (ImGui::MenuItem("Export hair...", "Ctrl+E"))
      ask_path("Export hair", true, {".glb", ".gltf", ".hair", ".data", ".usda"}, [this](const auto& p) { export_to(p); });
    if (ImGui::BeginMenu("Save view as PNG")) {
      for (int s = 0; s < kSlotCount; ++s)
        if (ImGui::MenuItem(slot_name(Slot(s))))
          ask_path(fmt::format("Save the {} view as PNG", slot_name(Slot(s))), true, {".png"},
                   [this, s](const auto& p) { screenshot_view(Slot(s), p); });
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) quit_requested = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string u = session.can_undo() ? "Undo " + session.undo_label() : "Undo";
    const std::string r = session.can_redo() ? "Redo " + session.redo_label() : "Redo";
    if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, session.can_undo())) undo();
    if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, session.can_redo())) redo();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Orientation field", nullptr, &show_field);
    ImGui::MenuItem("Hair over the photos", nullptr, &show_photo_hair);
    ImGui::SliderFloat("hair opacity", &photo_hair_opacity, 0.1f, 1.0f);
    ImGui::MenuItem("Head silhouette", nullptr, &show_silhouette);
    ImGui::MenuItem("Splines", nullptr, &show_curves);
    ImGui::MenuItem("Guide surfaces (photo views)", nullptr, &show_surfaces);
    ImGui::MenuItem("Guide surfaces (3D view)", nullptr, &show_surfaces_3d);
    ImGui::MenuItem("Voxels (3D view)", nullptr, &show_voxels);
    ImGui::Separator();
    for (int s = 0; s < kSlotCount; ++s)
      if (ImGui::MenuItem(fmt::format("Maximise {}", slot_name(Slot(s))).c_str(), nullptr, maximised == Slot(s)))
        set_maximised(maximised == Slot(s) ? std::nullopt : std::optional<Slot>(Slot(s)));
    ImGui::Separator();
    if (ImGui::MenuItem("Blender navigation", nullptr, preset == tools::NavigationPreset::Blender)) preset = tools::NavigationPreset::Blender;
    if (ImGui::MenuItem("Maya navigation", nullptr, preset == tools::NavigationPreset::Maya)) preset = tools::NavigationPreset::Maya;
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void App::draw_panel(const Rect& area) {
  ImGui::SetNextWindowPos(area.min);
  ImGui::SetNextWindowSize(ImVec2(area.width(), area.height()));
  ImGui::Begin("Tools", nullptr, kFixed);
  project::Document doc = session.document();  // a copy the widgets edit; changes become commands

  ImGui::TextUnformatted("Tool (left mouse button)");
  int t = int(tool);
  // Logged when they move, like the views' layout: the end-to-end tests aim their clicks by it.
  std::string buttons;
  const char* kToolNames[] = {"Sketch", "Align", "Volume", "Template", "Mask", "Select", "Tie"};
  for (int i = 0; i < int(std::size(kToolNames)); ++i) {
    // On one row while they fit the panel, else wrapped.
    const ImGuiStyle& st = ImGui::GetStyle();
    const float w = ImGui::GetFrameHeight() + st.ItemInnerSpacing.x + ImGui::CalcTextSize(kToolNames[i]).x;
    if (i > 0 && ImGui::GetItemRectMax().x + st.ItemSpacing.x + w <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x)
      ImGui::SameLine();
    ImGui::RadioButton(kToolNames[i], &t, i);
    anchor(fmt::format("tool.{}", kToolNames[i]));
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    buttons += fmt::format(" {} {:.0f} {:.0f} {:.0f} {:.0f}", kToolNames[i], a.x, a.y, b.x - a.x, b.y - a.y);
  }
  if (buttons != last_tool_buttons) {
    log::info("tool buttons:{}", buttons);
    last_tool_buttons = buttons;
  }
  tool = ToolMode(t);

  // With the Select tool, styling is what the artist does: its sections come first.
  const bool styling_first = tool == ToolMode::Select;
  if (styling_first) {
    draw_selection_panel();  // styling_panel.cpp
    draw_styling_panel();
  }

  if (ImGui::CollapsingHeader("Photos", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (int s = 0; s < 3; ++s) {
      ImGui::PushID(s);
      const int v = doc_view(Slot(s));
      ImGui::Text("%s: %s", slot_name(Slot(s)), v >= 0 ? doc.views[std::size_t(v)].photo.c_str() : "(none)");
      if (ImGui::SmallButton("Open...")) {
        ask_path(fmt::format("Photo for the {} view", slot_name(Slot(s))), false, {".png", ".jpg", ".jpeg", ".tif", ".tiff", ".exr"},
                 [this, s](const auto& p) { set_photo(Slot(s), p); });
      }
      if (v >= 0) {
        ImGui::SameLine();
        if (ImGui::SmallButton("Landmarks")) {
          tool = ToolMode::Align;
          align.begin_landmarks(v);
          status("click a photo point, then where it belongs on the head's silhouette; 2-4 pairs, Enter fits");
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("Fit view")) view2d_fitted[s] = false;
        project::Alignment a = doc.views[std::size_t(v)].alignment;
        bool ch = ImGui::DragScalar("scale cm/px", ImGuiDataType_Double, &a.scale, 0.0005f);
        ch |= ImGui::DragScalar("rotation", ImGuiDataType_Double, &a.rotation, 0.1f);
        ch |= ImGui::DragScalarN("translation", ImGuiDataType_Double, &a.translation.x, 2, 0.05f);
        if (ch && a.scale > 0) apply(project::SetAlignment{v, a});
        if (ImGui::IsItemDeactivatedAfterEdit()) session.seal();
      }
      ImGui::PopID();
    }
  }

  if (ImGui::CollapsingHeader("Sketch", ImGuiTreeNodeFlags_DefaultOpen)) {
    tools::StrokeToolOptions so = strokes.options();
    int kind = int(so.new_stroke_kind);
    ImGui::RadioButton("Hermite (snaps)", &kind, 0); ImGui::SameLine();
    ImGui::RadioButton("Catmull-Rom", &kind, 1);
    so.new_stroke_kind = project::SplineKind(kind);
    int role = int(so.new_stroke_role);
    ImGui::RadioButton("guide stroke", &role, 0); ImGui::SameLine();
    ImGui::RadioButton("part line (on the scalp)", &role, 1);
    so.new_stroke_role = project::StrokeRole(role);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("A part line is drawn on the scalp; the hair falls away from it on either side. "
                        "Guide strokes act only through the surfaces that connect them.");
    ImGui::Checkbox("snap new strokes to the hair flow", &so.new_stroke_snap);
    strokes.set_options(so);
    ImGui::TextWrapped("Click to add points, drag to move, Ctrl+click inserts, Delete removes, Enter ends, "
                       "K switches the kind. Shift+click strokes to select them.");
    ImGui::Text("%zu strokes selected", strokes.selected_strokes().size());
    if (ImGui::Button("Connect into surface (C)")) connect_selected();
    ImGui::SameLine();
    if (ImGui::Button("Finish stroke")) strokes.finish();
    // Above the surface list, which grows with every surface: the widgets stay where they are.
    draw_sketch_suggestions();  // panel_sketch.cpp
    draw_photo_weights();
    ImGui::Separator();
    ImGui::Text("%zu guide surfaces", doc.surfaces.size());
    for (std::size_t i = 0; i < doc.surfaces.size(); ++i) {
      ImGui::PushID(int(i) + 100);
      ImGui::Text("surface %zu: %zu strokes", i + 1, doc.surfaces[i].strokes.size());
      ImGui::SameLine();
      if (ImGui::SmallButton("remove")) apply(project::RemoveSurface{int(i)}, true);
      ImGui::PopID();
    }
  }

  if (ImGui::CollapsingHeader("Hair mask", tool == ToolMode::Mask ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
    // Each photo's hair region carves the volume (the visual hull); the brush corrects it.
    int mode = int(mask_brush.mode());
    ImGui::RadioButton("add hair", &mode, 0); ImGui::SameLine();
    ImGui::RadioButton("remove hair", &mode, 1);
    mask_brush.set_mode(project::MaskEditMode(mode));
    double radius = mask_brush.radius_px();
    const double lo = mask_brush.options().min_radius_px, hi = 400.0;
    if (ImGui::SliderScalar("brush radius (photo px)", ImGuiDataType_Double, &radius, &lo, &hi, "%.0f",
                            ImGuiSliderFlags_Logarithmic))
      mask_brush.set_radius_px(radius);
    ImGui::Checkbox("show the mask over the photos", &show_mask);
    ImGui::TextWrapped("Mask tool: drag over a photo to paint hair (green); Shift or Alt+drag, or X, removes (red); "
                       "[ and ] change the radius. Each stroke is one undo step.");
    static const char* kSources[] = {"auto", "alpha", "segment", "none"};
    for (int s = 0; s < 3; ++s) {
      const int v = doc_view(Slot(s));
      if (v < 0) continue;
      ImGui::PushID(s + 900);
      project::HairMask hm = doc.views[std::size_t(v)].mask;
      int src = int(hm.source);
      ImGui::SetNextItemWidth(90);
      if (ImGui::Combo(slot_name(Slot(s)), &src, kSources, int(std::size(kSources)))) {
        hm.source = project::MaskSource(src);
        apply(project::SetViewMask{v, hm}, true);
      }
      ImGui::SameLine();
      ImGui::Text("%zu strokes", hm.edits.size());
      if (!hm.edits.empty()) {
        ImGui::SameLine();
        if (ImGui::SmallButton("clear")) {
          hm.edits.clear();
          apply(project::SetViewMask{v, hm}, true);
        }
      }
      ImGui::PopID();
    }
  }

  if (ImGui::CollapsingHeader("Ties", tool == ToolMode::Tie ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
    ImGui::TextWrapped("A tie gathers the hair of its region through a ring (ponytails, buns); beyond it the "
                       "hair follows its own surfaces. Tie tool: drag the centre to move it, the rim dot to "
                       "size it; Delete removes it. The normal is the way the hair passes through.");
    if (ImGui::Button("Add tie")) {
      project::Tie t;
      t.center = {0.0, 3.0, -12.0};  // the back of the canonical head, where a ponytail is tied
      t.normal = {0.0, -0.6, -1.0};
      t.radius = 1.5;
      apply(tie_tool.add_tie(session.document(), t), true);
      tool = ToolMode::Tie;
    }
    for (std::size_t i = 0; i < doc.ties.size(); ++i) {
      ImGui::PushID(int(4000 + i));
      if (ImGui::Selectable(fmt::format("tie {}", i + 1).c_str(), tie_tool.selected() == int(i))) {
        tie_tool.select(int(i));
        tool = ToolMode::Tie;
      }
      project::Tie t = doc.ties[i];
      bool ch = ImGui::DragScalarN("centre cm", ImGuiDataType_Double, &t.center.x, 3, 0.05f);
      ch |= ImGui::DragScalarN("normal", ImGuiDataType_Double, &t.normal.x, 3, 0.01f);
      ch |= ImGui::DragScalar("radius cm", ImGuiDataType_Double, &t.radius, 0.02f);
      const double n2 = t.normal.x * t.normal.x + t.normal.y * t.normal.y + t.normal.z * t.normal.z;
      if (ch && t.radius > 0.0 && t.radius <= 20.0 && n2 > 1e-12) {
        project::SetTies cmd{doc.ties};
        cmd.ties[i] = t;
        apply(std::move(cmd));
      }
      if (ImGui::IsItemDeactivatedAfterEdit()) session.seal();
      ImGui::PopID();
    }
  }

  if (ImGui::CollapsingHeader("Templates")) {
    static char name[64] = "bun";
    ImGui::InputText("name", name, sizeof name);
    ImGui::SameLine();
    if (ImGui::Button("Insert")) {
      project::Template tp;
      tp.name = name;
      apply(project::AddTemplate{tp}, true);
      template_tool.select(int(session.document().templates.size()) - 1);
      tool = ToolMode::Template;
    }
    for (std::size_t i = 0; i < doc.templates.size(); ++i) {
      ImGui::PushID(int(i) + 200);
      if (ImGui::Selectable(fmt::format("{} {}", i + 1, doc.templates[i].name).c_str(), template_tool.selected() == int(i)))
        template_tool.select(int(i));
      project::TemplateTransform tr = doc.templates[i].transform;
      bool ch = ImGui::DragScalarN("translate", ImGuiDataType_Double, &tr.translate.x, 3, 0.1f);
      ch |= ImGui::DragScalarN("rotate", ImGuiDataType_Double, &tr.rotate.x, 3, 0.5f);
      ch |= ImGui::DragScalarN("scale", ImGuiDataType_Double, &tr.scale.x, 3, 0.01f);
      if (ch && tr.scale.x > 0 && tr.scale.y > 0 && tr.scale.z > 0) apply(project::SetTemplateTransform{int(i), tr});
      if (ImGui::IsItemDeactivatedAfterEdit()) session.seal();
      project::Params params = doc.templates[i].params;
      if (edit_params(params)) apply(project::SetTemplateParams{int(i), params}, true);
      if (ImGui::SmallButton("remove")) apply(project::RemoveTemplate{int(i)}, true);
      ImGui::PopID();
    }
  }

  // Every parameter of a document group from its description (param_widgets.h): a committed
  // change is one SetParameter undo step and dirties only the group's stage.
  auto group_fields = [&](std::string_view path) {
    const project::ParamGroup* g = project::find_group(path);
    if (!g) return;
    std::string changed;
    const ParamEdit e = group_param_widgets(*g, doc, changed);
    if (e.committed) apply(project::SetParameter{changed, e.value}, true);
    else if (!e.problem.empty()) status(e.problem, true);
  };

  if (ImGui::CollapsingHeader("Volume")) {
    group_fields("volume");
    group_fields("volume.bounds");
    if (ImGui::TreeNode("visual hull")) {
      group_fields("volume.hull");
      ImGui::TreePop();
    }
    int shape = int(volume_tool.shape());
    ImGui::RadioButton("box", &shape, 0); ImGui::SameLine();
    ImGui::RadioButton("sphere", &shape, 1);
    volume_tool.set_shape(tools::VolumeShape(shape));
    ImGui::TextWrapped("Volume tool: drag in a front/side/back view or an axis 3D view; Shift adds, Ctrl removes.");
    const std::pair<const char*, project::VolumeOp> ops[] = {
        {"Hide", project::VolumeOp::Hide}, {"Unhide all", project::VolumeOp::UnhideAll},
        {"Delete selected", project::VolumeOp::DeleteSelected}, {"Delete unselected", project::VolumeOp::DeleteUnselected},
        {"Undo edit", project::VolumeOp::Undo}, {"Reset", project::VolumeOp::Reset}};
    for (std::size_t i = 0; i < std::size(ops); ++i) {
      if (i % 2) ImGui::SameLine();
      if (ImGui::Button(ops[i].first)) apply(tools::volume_command(ops[i].second), true);
    }
    ImGui::Checkbox("show voxels in the 3D view", &show_voxels);
    ImGui::SameLine();
    ImGui::Checkbox("free and removed too", &show_free_cells);
    ImGui::TextColored(ImVec4(0.35f, 0.86f, 0.47f, 1), "surface"); ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.35f, 0.59f, 1, 1), "scalp"); ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.94f, 0.82f, 0.35f, 1), "skin"); ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.31f, 0.27f, 1), "deleted"); ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.63f, 0.16f, 1), "selected");
    ImGui::Text("%zu volume edits (hidden cells are not drawn)", doc.volume.edits.size());
    if (tool == ToolMode::Template) ImGui::TextUnformatted("Template tool: G move, R rotate, S scale");
  }

  if (ImGui::CollapsingHeader("Growth", ImGuiTreeNodeFlags_DefaultOpen)) {
    group_fields("parameters.growth");
    if (options.preview_strands) ImGui::Text("preview: %d strands (--preview-strands)", *options.preview_strands);
    project::Seeds seeds = doc.seeds;
    if (ImGui::InputScalar("seed", ImGuiDataType_U64, &seeds.project, nullptr, nullptr, nullptr, ImGuiInputTextFlags_EnterReturnsTrue))
      apply(project::SetSeeds{seeds}, true);
    if (ImGui::Button("Grow now (G)")) {
      worker.submit(session.document(), project::stage_bit(project::Stage::Growth), session.revision());
    }
    if (ImGui::TreeNode("orientation field")) {
      group_fields("parameters.field");
      ImGui::TreePop();
    }
    if (ImGui::TreeNode("photo analysis")) {
      group_fields("parameters.imaging");
      ImGui::TreePop();
    }
    if (ImGui::TreeNode("stroke lifting")) {
      group_fields("parameters.sketch");
      ImGui::TreePop();
    }
  }

  if (!styling_first) {
    draw_selection_panel();
    draw_styling_panel();
  }

  if (ImGui::CollapsingHeader("Render")) {
    group_fields("parameters.render");
    if (ImGui::TreeNode("key light")) {
      group_fields("parameters.render.key_light");
      ImGui::TreePop();
    }
    if (ImGui::TreeNode("fill light")) {
      group_fields("parameters.render.fill_light");
      ImGui::TreePop();
    }
    int k = int(render_settings.k_nearest);
    if (ImGui::SliderInt("K nearest", &k, 1, 32)) render_settings.k_nearest = std::uint32_t(k);
    ImGui::Checkbox("self-shadow", &render_settings.shadow.enabled);
  }

  if (ImGui::CollapsingHeader("Pipeline", ImGuiTreeNodeFlags_DefaultOpen)) {
    const session::WorkerProgress wp = worker.progress();
    if (wp.busy) {
      ImGui::ProgressBar(float(wp.fraction), ImVec2(-80, 0), wp.stage.c_str());
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) worker.cancel();
    } else {
      ImGui::TextUnformatted(snapshot ? fmt::format("up to date ({:.2f} s)", snapshot->update_seconds).c_str() : "idle");
    }
    if (snapshot) {
      for (const pipeline::StageReport& r : snapshot->reports)
        if (r.runs > 0) ImGui::Text("%-9s %6.0f ms%s", std::string(pipeline::to_string(r.stage)).c_str(),
                                    r.seconds * 1000.0, r.ran_last_update ? "" : " (cached)");
      if (snapshot->strands) ImGui::Text("%zu strands", snapshot->strands->strand_count());
      // Where the strands went and why (the build's summary line), and strokes that do nothing.
      if (snapshot->strands)
        ImGui::TextWrapped("%s", pipeline::describe_strands(pipeline::account_strands(
                                      snapshot->reports, session.document().parameters.growth.strand_count))
                                      .c_str());
      for (const project::Problem& w : pipeline::unused_stroke_warnings(session.document()))
        ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.35f, 1.0f), "%s: %s", w.path.c_str(), w.message.c_str());
    }
  }
  log_anchors();
  ImGui::End();
}

void App::draw_status_bar(const Rect& area) {
  ImGui::SetNextWindowPos(area.min);
  ImGui::SetNextWindowSize(ImVec2(area.width(), area.height()));
  ImGui::Begin("##status", nullptr, kFixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  const ImVec4 color = status_error ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f) : ImVec4(0.8f, 0.8f, 0.85f, 1.0f);
  ImGui::TextColored(color, "%s", status_text.c_str());
  ImGui::End();
}

void App::draw_popups() {
  if (show_quit_prompt) {
    ImGui::OpenPopup("Unsaved changes");
    show_quit_prompt = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has unsaved changes.", session.title().c_str());
    if (ImGui::Button("Save and quit")) {
      if (save()) quit_confirmed = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Quit without saving")) {
      autosave.discard(session);
      quit_confirmed = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (recovery_offer) ImGui::OpenPopup("Recover");
  if (ImGui::BeginPopupModal("Recover", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("Coif did not close cleanly last time. An autosave newer than the");
    ImGui::Text("project exists: %s", recovery_offer ? recovery_offer->autosave.string().c_str() : "");
    if (ImGui::Button("Recover it")) {
      if (Status s = autosave.recover(session, *recovery_offer); !s) status(s.error().message, true);
      else status("recovered the autosave; save to keep it");
      recovery_offer.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard it")) {
      session::discard_recovery(*recovery_offer);
      recovery_offer.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void App::draw_browser() {
  if (!browser.open) return;
  ImGui::OpenPopup(browser.title.c_str());
  ImGui::SetNextWindowSize(ImVec2(520, 420), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(browser.title.c_str(), nullptr)) return;
  ImGui::TextUnformatted(browser.dir.string().c_str());
  if (ImGui::Button("Up")) browser.dir = browser.dir.parent_path();
  session::ListOptions lo;
  lo.extensions = browser.extensions;
  auto entries = session::list_directory(browser.dir, lo);
  ImGui::BeginChild("files", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * 2));
  if (!entries) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", entries.error().message.c_str());
  else
    for (const auto& e : *entries) {
      const std::string label = e.is_directory ? e.name + "/" : e.name;
      if (ImGui::Selectable(label.c_str(), browser.name == e.name, ImGuiSelectableFlags_AllowDoubleClick)) {
        if (e.is_directory) browser.dir = e.path;
        else browser.name = e.name;
      }
    }
  ImGui::EndChild();
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s", browser.name.c_str());
  if (ImGui::InputText("file", buf, sizeof buf)) browser.name = buf;
  bool done = false;
  if (ImGui::Button(browser.save ? "Save" : "Open") && !browser.name.empty()) {
    const std::filesystem::path chosen = browser.dir / browser.name;
    auto cb = browser.on_choose;
    browser.open = false;
    done = true;
    ImGui::CloseCurrentPopup();
    if (cb) cb(chosen);
  }
  ImGui::SameLine();
  if (!done && ImGui::Button("Cancel")) {
    browser.open = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace coif::app
