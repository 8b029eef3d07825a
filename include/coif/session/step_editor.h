#pragma once
// The styling step editor's actions apart from the window (issue 14 item 3). Each action builds
// one styling command, applies it to the session and seals it, so it is exactly one undo step
// and dirties only the styling stage (project::dirty_stages): the pipeline worker then re-runs
// styling alone on the cached grown hair. The app's panel calls these when a widget commits
// (Enter, focus loss, mouse release; app/param_widgets.h), never per keystroke.
//
//   session::add_step(s, "cut", selection);           // every parameter at its default
//   session::set_step_params(s, 0, params);           // one committed field
//   session::duplicate_step(s, 0);                    // a copy right after it
#include <string>
#include <string_view>

#include "coif/core/result.h"
#include "coif/project/document.h"
#include "coif/session/edit_session.h"

namespace coif::session {

/// Appends (index -1) or inserts a step of `tool` with every parameter written at its default
/// (styling::new_step), acting on `selection`. An unknown tool is BadInput listing the tools.
Status add_step(EditSession& s, std::string_view tool, const project::Selection& selection, int index = -1);
/// Inserts a copy of step `step` right after it (same parameters, selection and seed, so it
/// acts the same; its name says it is a copy when the original had one).
Status duplicate_step(EditSession& s, int step);
Status remove_step(EditSession& s, int step);
/// Moves step `from` to position `to` (both in range).
Status move_step(EditSession& s, int from, int to);
/// A disabled step stays in the list and the file but is skipped by the styling stage.
Status set_step_enabled(EditSession& s, int step, bool enabled);
/// The artist's label; "" shows the tool's name again.
Status rename_step(EditSession& s, int step, std::string name);
/// Replaces the step's parameters (a committed field: the panel passes the whole map).
Status set_step_params(EditSession& s, int step, project::Params params);
/// Replaces the step's selection (the panel's "use the current selection").
Status set_step_selection(EditSession& s, int step, project::Selection selection);

/// "2. Fringe cut" / "2. cut": how the list shows step `step`.
std::string step_title(const project::StylingStep& step, int index);

}  // namespace coif::session
