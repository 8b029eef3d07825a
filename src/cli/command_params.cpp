// `coif params [--markdown] [GROUP]`: every parameter a project can set, from the parameter
// tables (project/param_schema.h, styling/tool_schema.h): the stage groups by JSON path and the
// styling tools by name, each with its type, default, range, unit and help. The user guide's
// parameter reference is this command's --markdown output.
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "coif/project/param_schema.h"
#include "coif/styling/tool_schema.h"
#include "command.h"

namespace coif::cli {
namespace {

void print_plain(const project::ParamTable& t) {
  fmt::print("{} ({}): {}\n", t.title, t.path, t.help);
  for (const project::ParamDesc& d : t.params) {
    std::string range = project::range_text(d, project::MessageStyle::Tool);
    if (d.type == project::ParamType::Enum) {
      range = "one of";
      for (std::string_view o : d.options) range += fmt::format(" {}", o);
    }
    fmt::print("  {:<20} {:<6} default {}{}{}{}\n      {}{}\n", d.name, project::to_string(d.type),
               project::format_value(d.default_value), d.unit.empty() ? "" : " ", d.unit,
               range.empty() ? "" : ", " + range, d.help,
               d.when_key.empty() ? "" : fmt::format(" (only with {} {})", d.when_key,
                                                     fmt::join(d.when_values, " or ")));
  }
}

int run_params(bool markdown, const std::string& only) {
  std::vector<project::ParamTable> tables = styling::parameter_tables();
  if (!only.empty()) {
    std::erase_if(tables, [&](const project::ParamTable& t) {
      return t.path != only && t.path.find("\"" + only + "\"") == std::string::npos;
    });
    if (tables.empty())
      return report(bad_input(fmt::format("no parameter group or styling tool \"{}\": run `coif "
                                          "params` for the list", only)));
  }
  if (markdown) {
    fmt::print("{}", project::markdown_reference(tables));
    return kExitOk;
  }
  for (const project::ParamTable& t : tables) {
    print_plain(t);
    fmt::print("\n");
  }
  return kExitOk;
}

}  // namespace

void add_params_command(CLI::App& app, Action& r_action) {
  CLI::App* cmd = app.add_subcommand(
      "params", "List every parameter a project can set: stages and styling tools, with type, "
                "default, range, unit and help");
  auto markdown = std::make_shared<bool>(false);
  auto only = std::make_shared<std::string>();
  cmd->add_flag("--markdown", *markdown, "Print Markdown tables (the user guide's reference)");
  cmd->add_option("GROUP", *only,
                  "Only this group (a JSON path such as parameters.growth) or styling tool (cut)");
  cmd->callback([&r_action, markdown, only] {
    r_action = [markdown, only] { return run_params(*markdown, *only); };
  });
}

}  // namespace coif::cli
