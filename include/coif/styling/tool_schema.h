#pragma once
// The styling tools and their parameters, declared once (project/param_schema.h): the step
// checks of styling_step.cpp, `coif check`, `coif params` and the app's step editor all read
// these tables. A step's "params" (project::Params) holds values by JSON name; a key that is
// absent takes the description's default, which equals the tool's parameter struct's default.
//
//   for (const ToolInfo& t : styling::tools())            // every tool, in menu order
//     for (const project::ParamDesc& d : t.params) ...    // name, type, default, range, unit, help
//   project::StylingStep st = styling::new_step("cut");   // every parameter at its default
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "coif/project/document.h"
#include "coif/project/param_schema.h"

namespace coif::styling {

struct ToolInfo {
  std::string_view id;            ///< "cut": the step's "tool"
  std::string_view display_name;  ///< "Cut"
  std::string_view help;          ///< one line, for the Add step menu's tooltip
  bool seeded = false;            ///< the tool draws random numbers from the step's seed
  /// Bound to the tool's parameter struct (CutParams, ...); the seed is not a parameter.
  std::vector<project::ParamDesc> params;
};

/// Every styling tool, in the order the Add step menu lists them.
std::span<const ToolInfo> tools();
/// The tool named `id`, or nullptr.
const ToolInfo* find_tool(std::string_view id);

/// A new step of the tool with every parameter written at its default (so the file and the
/// panel show them all), acting on `selection`. An unknown tool gives a step with no params
/// (prepare_step reports the name).
project::StylingStep new_step(std::string_view tool,
                              const project::Selection& selection = project::Selection{});

/// The value a step uses for `d`: its own, else the default.
project::ParamValue param_value(const project::ParamDesc& d, const project::Params& params);
/// Whether `d` applies to the step (cut's plane_point only in mode "plane"; see when_key).
bool param_relevant(const project::ParamDesc& d, const project::Params& params);

/// Every parameter table a project has, for `coif params` and the user guide: the document's
/// groups (project::document_groups) then one table per styling tool.
std::vector<project::ParamTable> parameter_tables();

/// The problem of one step's params against its tool's table (unknown key, type, range), as
/// `styling[2].params.k: expected an integer >= 1, found 0.5`; "" when they fit. Does not run
/// the tool's own cross-field checks (prepare_step does).
std::string check_params(const ToolInfo& tool, const project::Params& params,
                         const std::string& path);

}  // namespace coif::styling
