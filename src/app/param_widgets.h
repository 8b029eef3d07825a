#pragma once
// ImGui widgets driven by parameter descriptions (project/param_schema.h): one widget per
// ParamDesc with its unit in the label and its help, default and range in the tooltip. A change
// is reported once, when it is committed (Enter, focus loss, mouse release, a click on a
// checkbox or combo entry), never per keystroke or per frame of a drag, so each commit is one
// undo step and one pipeline update.
#include <string>

#include "coif/project/param_schema.h"
#include "coif/styling/tool_schema.h"

namespace coif::app {

struct ParamEdit {
  bool committed = false;    ///< a valid new value was committed this frame
  project::ParamValue value;  ///< the committed value (when committed)
  std::string problem;       ///< a commit refused (out of range): "expected ..., found ..."
};

/// Draws the widget of `d` showing `current`. `label` defaults to the parameter's name.
/// While the widget is active its own copy is edited; `current` is shown again once it is not.
ParamEdit param_widget(const project::ParamDesc& d, const project::ParamValue& current,
                       const char* label = nullptr);

/// Every parameter of the tool that applies to the step (param_relevant), each at the step's
/// value or its default. On a commit `params` holds the change (the key written).
ParamEdit tool_param_widgets(const styling::ToolInfo& tool, project::Params& params);

/// Every parameter of a document group (parameters.growth, volume.hull, ...) at the document's
/// value. On a commit `r_path` is the parameter's JSON path (for project::SetParameter).
ParamEdit group_param_widgets(const project::ParamGroup& group, const project::Document& doc,
                              std::string& r_path);

/// The tooltip text of a description: help, default, range and unit.
std::string param_tooltip(const project::ParamDesc& d);

}  // namespace coif::app
