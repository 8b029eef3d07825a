#include "coif/session/step_editor.h"

#include <fmt/format.h>

#include "coif/styling/tool_schema.h"

namespace coif::session {
namespace {

Status check_step(const EditSession& s, int step) {
  const std::size_t n = s.document().styling.size();
  if (step < 0 || std::size_t(step) >= n)
    return bad_input(fmt::format("styling[{}]: there is no such step (the project has {} step{})", step, n,
                                        n == 1 ? "" : "s"));
  return {};
}

// Every editor action: one command, sealed on both sides so it never merges with a drag or
// another field's edit (one action = one undo step).
Status apply_one(EditSession& s, project::Command c) {
  s.seal();
  Status r = s.apply(std::move(c));
  s.seal();
  return r;
}

Status set_step(EditSession& s, int step, project::StylingStep value) {
  if (value == s.document().styling[std::size_t(step)]) return {};  // nothing changed: no undo step
  return apply_one(s, project::SetStylingStep{step, std::move(value)});
}

}  // namespace

Status add_step(EditSession& s, std::string_view tool, const project::Selection& selection, int index) {
  if (!styling::find_tool(tool)) {
    std::string names;
    for (const styling::ToolInfo& t : styling::tools()) names += (names.empty() ? "" : ", ") + std::string(t.id);
    return bad_input(fmt::format("there is no styling tool \"{}\": use one of {}", tool, names));
  }
  return apply_one(s, project::AddStylingStep{styling::new_step(tool, selection), index});
}

Status duplicate_step(EditSession& s, int step) {
  COIF_TRY(check_step(s, step));
  project::StylingStep copy = s.document().styling[std::size_t(step)];
  if (!copy.name.empty()) copy.name += " (copy)";
  return apply_one(s, project::AddStylingStep{std::move(copy), step + 1});
}

Status remove_step(EditSession& s, int step) {
  COIF_TRY(check_step(s, step));
  return apply_one(s, project::RemoveStylingStep{step});
}

Status move_step(EditSession& s, int from, int to) {
  COIF_TRY(check_step(s, from));
  COIF_TRY(check_step(s, to));
  if (from == to) return {};
  return apply_one(s, project::MoveStylingStep{from, to});
}

Status set_step_enabled(EditSession& s, int step, bool enabled) {
  COIF_TRY(check_step(s, step));
  project::StylingStep st = s.document().styling[std::size_t(step)];
  st.enabled = enabled;
  return set_step(s, step, std::move(st));
}

Status rename_step(EditSession& s, int step, std::string name) {
  COIF_TRY(check_step(s, step));
  project::StylingStep st = s.document().styling[std::size_t(step)];
  st.name = std::move(name);
  return set_step(s, step, std::move(st));
}

Status set_step_params(EditSession& s, int step, project::Params params) {
  COIF_TRY(check_step(s, step));
  project::StylingStep st = s.document().styling[std::size_t(step)];
  st.params = std::move(params);
  return set_step(s, step, std::move(st));
}

Status set_step_selection(EditSession& s, int step, project::Selection selection) {
  COIF_TRY(check_step(s, step));
  project::StylingStep st = s.document().styling[std::size_t(step)];
  st.selection = std::move(selection);
  return set_step(s, step, std::move(st));
}

std::string step_title(const project::StylingStep& step, int index) {
  const styling::ToolInfo* t = styling::find_tool(step.tool);
  const std::string tool = t ? std::string(t->display_name) : step.tool;
  if (step.name.empty()) return fmt::format("{}. {}", index + 1, tool);
  return fmt::format("{}. {} ({})", index + 1, step.name, tool);
}

}  // namespace coif::session
