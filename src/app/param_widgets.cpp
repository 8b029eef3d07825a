// Parameter widgets from descriptions. While a widget is active it edits a copy kept here by
// ImGui id (drags and text fields change their value every frame); the copy is checked against
// the description and reported when ImGui says the edit ended (IsItemDeactivatedAfterEdit).
#include "param_widgets.h"

#include <algorithm>
#include <cstdio>
#include <unordered_map>

#include <fmt/format.h>
#include <imgui.h>

namespace coif::app {

namespace {

using project::ParamDesc;
using project::ParamType;
using project::ParamValue;

std::unordered_map<ImGuiID, ParamValue>& pending() {
  static std::unordered_map<ImGuiID, ParamValue> map;
  return map;
}

std::string label_of(const ParamDesc& d, const char* label) {
  std::string text = label ? std::string(label) : std::string(d.name);
  for (char& c : text)
    if (c == '_') c = ' ';
  if (!d.unit.empty()) text += fmt::format(" ({})", d.unit);
  // The id is the parameter's name, so two tables with the same label do not share state.
  return text + "##" + std::string(d.name);
}

/// Draws the widget on `v`; true while it changed this frame (ImGui's own return value).
void draw(const ParamDesc& d, const std::string& label, ParamValue& v) {
  switch (d.type) {
    case ParamType::Bool: {
      bool b = std::holds_alternative<bool>(v) && std::get<bool>(v);
      ImGui::Checkbox(label.c_str(), &b);
      v = b;
      return;
    }
    case ParamType::Int: {
      int i = std::holds_alternative<double>(v) ? static_cast<int>(std::get<double>(v)) : 0;
      ImGui::InputInt(label.c_str(), &i);
      v = static_cast<double>(i);
      return;
    }
    case ParamType::Float: {
      double x = std::holds_alternative<double>(v) ? std::get<double>(v) : 0.0;
      ImGui::InputDouble(label.c_str(), &x, 0.0, 0.0, "%.4g");
      v = x;
      return;
    }
    case ParamType::Enum: {
      const std::string current = std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : "";
      if (ImGui::BeginCombo(label.c_str(), current.c_str())) {
        for (std::string_view o : d.options) {
          const std::string name(o);
          if (ImGui::Selectable(name.c_str(), name == current)) v = name;
        }
        ImGui::EndCombo();
      }
      return;
    }
    case ParamType::String:
    case ParamType::Path: {
      char buf[512];
      std::snprintf(buf, sizeof buf, "%s",
                    std::holds_alternative<std::string>(v) ? std::get<std::string>(v).c_str() : "");
      ImGui::InputText(label.c_str(), buf, sizeof buf);
      v = std::string(buf);
      return;
    }
    case ParamType::Color: {
      std::vector<double> a = std::holds_alternative<std::vector<double>>(v)
                                  ? std::get<std::vector<double>>(v) : std::vector<double>(3, 0.0);
      a.resize(3, 0.0);
      float c[3] = {float(a[0]), float(a[1]), float(a[2])};
      ImGui::ColorEdit3(label.c_str(), c, ImGuiColorEditFlags_Float);
      v = std::vector<double>{c[0], c[1], c[2]};
      return;
    }
    case ParamType::Vec2:
    case ParamType::Vec3:
    case ParamType::FloatList: {
      std::vector<double> a = std::holds_alternative<std::vector<double>>(v)
                                  ? std::get<std::vector<double>>(v) : std::vector<double>{};
      const int n = d.type == ParamType::Vec2 ? 2 : d.type == ParamType::Vec3 ? 3
                                                                             : static_cast<int>(a.size());
      a.resize(static_cast<std::size_t>(std::max(n, 1)), 0.0);
      ImGui::InputScalarN(label.c_str(), ImGuiDataType_Double, a.data(), std::max(n, 1), nullptr,
                          nullptr, "%.4g");
      v = a;
      return;
    }
  }
}

}  // namespace

std::string param_tooltip(const ParamDesc& d) {
  std::string t(d.help);
  t += fmt::format("\ndefault: {}", project::format_value(d.default_value));
  const std::string range = project::range_text(d, project::MessageStyle::Tool);
  if (d.type == ParamType::Enum) {
    t += "\none of:";
    for (std::string_view o : d.options) t += fmt::format(" {}", o);
  } else if (d.type == ParamType::FloatList) {
    t += fmt::format("\n{} to {} values{}{}", d.min_count, d.max_count, range.empty() ? "" : ", each ", range);
  } else if (!range.empty()) {
    t += fmt::format("\nrange: {}", range);
  }
  if (!d.zero_means.empty()) t += fmt::format(" (0: {})", d.zero_means);
  if (!d.unit.empty()) t += fmt::format("\nunit: {}", d.unit);
  t += fmt::format("\nkey: {}", d.name);
  return t;
}

ParamEdit param_widget(const ParamDesc& d, const ParamValue& current, const char* label) {
  const std::string text = label_of(d, label);
  auto& map = pending();
  // The id ImGui gives the widget (the label's "##" part included).
  const ImGuiID id = ImGui::GetID(text.c_str());
  const auto it = map.find(id);
  ParamValue work = it != map.end() ? it->second : current;
  // Half the width for the value, half for the label with its unit ("points per strand"
  // clipped at ImGui's default two thirds in the narrow panel).
  ImGui::SetNextItemWidth(std::max(80.0f, ImGui::GetContentRegionAvail().x * 0.5f));
  draw(d, text, work);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", param_tooltip(d).c_str());
  ParamEdit edit;
  const bool active = ImGui::IsItemActive();
  // Checkboxes and combo entries commit on the click itself: they are never "active" for more
  // than the frame of the click, and a combo's entries live in a popup.
  const bool instant = d.type == ParamType::Bool || d.type == ParamType::Enum;
  const bool done = instant ? !(work == current) : ImGui::IsItemDeactivatedAfterEdit();
  if (active && !instant) map[id] = work;
  else map.erase(id);
  if (done && !(work == current)) {
    edit.problem = project::check_value(d, work, project::MessageStyle::Document);
    if (edit.problem.empty()) {
      edit.committed = true;
      edit.value = std::move(work);
    } else {
      edit.problem = fmt::format("{}: {}", d.name, edit.problem);
    }
  }
  return edit;
}

ParamEdit tool_param_widgets(const styling::ToolInfo& tool, project::Params& params) {
  ParamEdit result;
  for (const ParamDesc& d : tool.params) {
    if (!styling::param_relevant(d, params)) continue;
    ParamEdit e = param_widget(d, styling::param_value(d, params));
    if (e.committed) {
      params[std::string(d.name)] = e.value;
      result = std::move(e);
    } else if (!e.problem.empty()) {
      result.problem = std::move(e.problem);
    }
  }
  return result;
}

ParamEdit group_param_widgets(const project::ParamGroup& group, const project::Document& doc,
                              std::string& r_path) {
  ParamEdit result;
  const void* object = group.clocate(doc);
  ImGui::PushID(group.path.data(), group.path.data() + group.path.size());
  for (const ParamDesc& d : group.params) {
    if (!project::relevant_in(d, group.params, object)) continue;
    ParamEdit e = param_widget(d, project::get_bound(d, object));
    if (e.committed) {
      r_path = fmt::format("{}.{}", group.path, d.name);
      result = std::move(e);
    } else if (!e.problem.empty()) {
      result.problem = fmt::format("{}.{}", group.path, e.problem);
    }
  }
  ImGui::PopID();
  return result;
}

}  // namespace coif::app
