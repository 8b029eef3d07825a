// The Selection and Styling sections of the panel (issue 14 items 2 and 3): the Select tool's
// options, and the styling step editor. Every step change goes through session/step_editor.h
// (one sealed command: one undo step, a styling-only pipeline update) when a widget commits
// (Enter, focus loss, mouse release: param_widgets.h), never per keystroke.
#include <algorithm>
#include <cstdio>

#include <fmt/format.h>

#include "app_state.h"
#include "coif/core/log.h"
#include "coif/session/step_editor.h"
#include "coif/styling/tool_schema.h"
#include "param_widgets.h"

namespace coif::app {
namespace {

void tip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

std::string describe(const project::Selection& s) {
  switch (s.kind) {
    case project::SelectionKind::All: return s.invert ? "no hair" : "all the hair";
    case project::SelectionKind::None: return s.invert ? "all the hair" : "no hair";
    case project::SelectionKind::Strands: return fmt::format("{} listed strands", s.strands.size());
    default: break;
  }
  return fmt::format("{}{} ({})", s.invert ? "outside a " : "a ", project::to_string(s.kind),
                     project::to_string(project::effective_test(s)));
}

}  // namespace

void App::anchor(const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  anchors[name] = fmt::format("{:.0f} {:.0f} {:.0f} {:.0f}", a.x, a.y, b.x - a.x, b.y - a.y);
}

void App::log_anchors() {
  std::string line;
  for (const auto& [name, rect] : anchors) line += fmt::format(" {} {}", name, rect);
  if (line != last_anchors) {
    log::info("anchors:{}", line);
    last_anchors = line;
  }
  anchors.clear();
}

void App::draw_selection_panel() {
  if (!ImGui::CollapsingHeader("Selection", tool == ToolMode::Select ? ImGuiTreeNodeFlags_DefaultOpen : 0)) return;
  tools::SelectionToolOptions o = selection_tool.options();
  int shape = int(o.shape);
  const char* shapes[] = {"rectangle", "lasso", "brush", "scalp"};
  const char* shape_tips[] = {"Drag a rectangle in any view", "Drag around the hair in any view",
                              "Paint discs over the hair; [ and ] change the radius",
                              "Paint on the head in the 3D view: the strands rooted there"};
  for (int i = 0; i < 4; ++i) {
    if (i) ImGui::SameLine();
    ImGui::RadioButton(shapes[i], &shape, i);
    tip(shape_tips[i]);
    anchor(fmt::format("select.{}", shapes[i]));
  }
  o.shape = tools::SelectShape(shape);
  int test = int(o.test);
  ImGui::RadioButton("by root", &test, 0);
  tip("A strand is selected when its root lies in the region");
  ImGui::SameLine();
  ImGui::RadioButton("by any point", &test, 1);
  tip("A strand is selected when any of its points lies in the region");
  o.test = project::SelectionTest(test);
  ImGui::Checkbox("facing side only", &o.near_side);
  tip("Keep only strands rooted on the half of the head facing the view (a lasso over the fringe does not take "
      "the back hair behind it). Such a selection is stored as the list of strands it takes.");
  float radius = float(o.radius_px);
  if (ImGui::SliderFloat("brush radius (px)", &radius, float(o.min_radius_px), float(o.max_radius_px), "%.0f",
                         ImGuiSliderFlags_Logarithmic))
    o.radius_px = radius;
  tip("Radius of the brush and scalp shapes, screen pixels ([ and ] in a view)");
  selection_tool.set_options(o);
  if (ImGui::Button("All")) hair_selection.select_all();
  tip("Select all the hair (A in a view)");
  ImGui::SameLine();
  if (ImGui::Button("None")) hair_selection.select_none();
  tip("Select nothing (Alt+A in a view)");
  ImGui::SameLine();
  if (ImGui::Button("Invert")) hair_selection.invert();
  tip("Select what is not selected (I in a view)");
  const styling::Mask* m = selection_mask();
  if (m) ImGui::Text("%zu of %zu strands selected", selection_cache.count, selection_cache.strands->strand_count());
  else if (!selection_cache.error.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", selection_cache.error.c_str());
  else ImGui::TextUnformatted("no hair yet: grow it (G) to see what is selected");
  ImGui::TextWrapped("Select tool: drag in any view; Shift adds, Ctrl subtracts.");
}

project::Selection App::current_selection() {
  const styling::Mask* m = selection_mask();
  return hair_selection.to_project(m ? *m : styling::Mask{});
}

void App::add_styling_step(const std::string& tool_id, bool all_hair) {
  project::Selection sel;  // kind All
  if (!all_hair) {
    if (!hair_selection.is_single_region() && !selection_mask())
      return status("the selection is stored as the strands it takes: grow the hair (G) first", true);
    sel = current_selection();
  }
  if (Status s = session::add_step(session, tool_id, sel); !s) return status(s.error().message, true);
  open_step = int(session.document().styling.size()) - 1;
  status(fmt::format("added {} acting on {}", session::step_title(session.document().styling.back(), open_step),
                     describe(sel)));
}

void App::draw_styling_panel() {
  if (!ImGui::CollapsingHeader("Styling", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const project::Document& doc = session.document();
  ImGui::TextUnformatted("Add a step (acts on the selected hair):");
  const ImGuiStyle& st = ImGui::GetStyle();
  bool first = true;
  for (const styling::ToolInfo& t : styling::tools()) {
    const std::string label(t.display_name);
    const float w = ImGui::CalcTextSize(label.c_str()).x + st.FramePadding.x * 2;
    if (!first && ImGui::GetItemRectMax().x + st.ItemSpacing.x + w <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x)
      ImGui::SameLine();
    first = false;
    if (ImGui::Button(label.c_str())) {
      if (hair_selection.empty()) {
        pending_step_tool = std::string(t.id);
        ImGui::OpenPopup("No hair selected");
      } else {
        add_styling_step(std::string(t.id), false);
      }
    }
    tip(std::string(t.help).c_str());
    anchor(fmt::format("add.{}", t.id));
  }
  if (ImGui::BeginPopupModal("No hair selected", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("No hair is selected. Apply the new %s step to all the hair?", pending_step_tool.c_str());
    if (ImGui::Button("All the hair")) {
      add_styling_step(pending_step_tool, true);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel: select first")) {
      tool = ToolMode::Select;
      status("Select tool: drag a lasso around the hair in a view, then add the step");
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  for (std::size_t i = 0; i < doc.styling.size(); ++i) {
    const int si = int(i);
    ImGui::PushID(si + 300);
    const project::StylingStep step = doc.styling[i];  // a copy: the actions below change the list
    bool enabled = step.enabled;
    if (ImGui::Checkbox("##on", &enabled)) {
      if (Status s = session::set_step_enabled(session, si, enabled); !s) status(s.error().message, true);
    }
    tip("Enabled: unticked, the step stays in the list and the file but is skipped");
    anchor(fmt::format("step{}.enabled", i + 1));
    ImGui::SameLine();
    if (open_step == si) ImGui::SetNextItemOpen(true);
    const bool open = ImGui::TreeNode("##step", "%s%s", session::step_title(step, si).c_str(), step.enabled ? "" : " (off)");
    anchor(fmt::format("step{}", i + 1));
    if (open_step == si) open_step = -1;
    if (open) {
      // The name: committed on Enter or when the field loses focus.
      char buf[128];
      std::snprintf(buf, sizeof buf, "%s", step.name.c_str());
      ImGui::InputTextWithHint("name", step.tool.c_str(), buf, sizeof buf);
      if (ImGui::IsItemDeactivatedAfterEdit() && buf != step.name) {
        if (Status s = session::rename_step(session, si, buf); !s) status(s.error().message, true);
      }
      tip("The step's label in this list (the file keeps it as \"name\")");
      if (const styling::ToolInfo* info = styling::find_tool(step.tool)) {
        project::Params params = step.params;
        for (const project::ParamDesc& d : info->params) {
          if (!styling::param_relevant(d, params)) continue;
          const ParamEdit e = param_widget(d, styling::param_value(d, params));
          anchor(fmt::format("step{}.{}", i + 1, d.name));
          if (!e.problem.empty()) status(fmt::format("{}: {}", session::step_title(step, si), e.problem), true);
          if (!e.committed) continue;
          params[std::string(d.name)] = e.value;
          if (Status s = session::set_step_params(session, si, params); !s) status(s.error().message, true);
          else {
            status(fmt::format("{}: {} = {}", session::step_title(step, si), d.name, project::format_value(e.value)));
            // Timed to the first 3D frame that shows it (app_bench's styling figure).
            latency = PendingLatency{session.revision(), std::chrono::steady_clock::now(), std::nullopt,
                                     "styling parameter change"};
          }
          break;  // the document changed: the rest is drawn from it next frame
        }
      } else {
        ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "unknown tool \"%s\"", step.tool.c_str());
      }
      ImGui::Text("acts on %s", describe(step.selection).c_str());
      if (ImGui::SmallButton("Show selection")) {
        hair_selection.assign(step.selection);
        status(fmt::format("selected the hair of {}", session::step_title(step, si)));
      }
      tip("Make this step's selection the current one (drawn in every view)");
      ImGui::SameLine();
      if (ImGui::SmallButton("Use current selection")) {
        if (hair_selection.empty()) status("nothing is selected: select hair with the Select tool first", true);
        else if (Status s = session::set_step_selection(session, si, current_selection()); !s) status(s.error().message, true);
      }
      tip("Replace this step's selection by the current one");
      if (ImGui::SmallButton("Up") && si > 0) (void)session::move_step(session, si, si - 1);
      tip("Move the step earlier (steps run top to bottom)");
      ImGui::SameLine();
      if (ImGui::SmallButton("Down") && i + 1 < doc.styling.size()) (void)session::move_step(session, si, si + 1);
      tip("Move the step later");
      ImGui::SameLine();
      if (ImGui::SmallButton("Duplicate")) (void)session::duplicate_step(session, si);
      tip("Insert a copy right after this step");
      ImGui::SameLine();
      if (ImGui::SmallButton("Delete")) (void)session::remove_step(session, si);
      tip("Remove the step (Ctrl+Z brings it back)");
      ImGui::TreePop();
    }
    ImGui::PopID();
    if (session.document().styling.size() != doc.styling.size()) break;  // list changed under us
  }
}

}  // namespace coif::app
