// `coif suggest PROJECT [--view NAME|all] [--count K] [--out FILE | --in-place]`: strokes
// suggested from each view's photo (sketch/suggest_view.h), appended to the view with a guide
// surface through each group, as the app's "Suggest strokes" button does. The hair masks are
// the volume stage's own (pipeline::PhotoMasks), so the strokes lie where the hull keeps hair.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "coif/pipeline/photo_masks.h"
#include "coif/project/commands.h"
#include "coif/project/project_io.h"
#include "coif/sketch/sketch.h"
#include "coif/sketch/splines_command.h"
#include "coif/sketch/suggest_view.h"
#include "command.h"

namespace coif::cli {
namespace {

struct SuggestArgs {
  std::string project;
  std::string view = "all";
  int count = 20;
  std::string out;
  bool in_place = false;
};

// The output must sit beside the project: photos, the head mesh and maps are relative to it.
Status check_output(const project::Document& doc, const std::filesystem::path& out) {
  std::error_code ec;
  const auto dir = std::filesystem::weakly_canonical(std::filesystem::absolute(out).parent_path(), ec);
  const auto base = std::filesystem::weakly_canonical(std::filesystem::absolute(doc.base_dir), ec);
  if (dir != base)
    return bad_input(fmt::format(
        "--out {}: write the project into its own folder ({}); its photos and maps are paths "
        "relative to that folder",
        out.string(), base.string()));
  return {};
}

int run_suggest(const SuggestArgs& a) {
  if (a.out.empty() == !a.in_place)
    return report(bad_input("coif suggest: give either --out FILE or --in-place"));
  auto doc = project::load_project(a.project);
  if (!doc) return report(doc.error());
  const std::filesystem::path out = a.in_place ? std::filesystem::path(a.project)
                                               : std::filesystem::path(a.out);
  if (!a.in_place)
    if (auto st = check_output(*doc, out); !st) return report(st.error());

  std::vector<std::size_t> views;
  if (a.view == "all") {
    for (std::size_t i = 0; i < doc->views.size(); ++i) views.push_back(i);
    if (views.empty())
      return report(bad_input(fmt::format("{}: the project has no views to suggest strokes on; "
                                          "add a photo first", a.project)));
  } else {
    auto v = sketch::find_view(*doc, a.view);
    if (!v) return report(v.error().prepend("--view"));
    views.push_back(*v);
  }

  auto head = sketch::load_project_head(*doc);
  if (!head) return report(head.error());
  pipeline::PhotoMasks masks;
  masks.update(*doc, *head, 0);

  sketch::SuggestOptions options;
  options.count = a.count;
  int added = 0;
  for (std::size_t v : views) {
    auto s = sketch::suggest_view_strokes(*doc, v, &*head, masks.mask(v), nullptr, options);
    if (!s) return report(s.error().prepend(a.project));
    const project::AddStrokes cmd = sketch::suggestion_command(*doc, *s);
    const std::string name = fmt::format("views[{}] ({})", v, doc->views[v].photo);
    fmt::print("{}: {} stroke(s) in {} surface(s), from {} ({} candidate streamlines)\n", name,
               cmd.strokes.size(), cmd.surfaces.size(), s->mask_source, s->result.candidates);
    if (int(cmd.strokes.size()) < a.count)
      fmt::print("  only {} of {}: the confident hair region holds no more well-spread "
                 "streamlines that a surface can be woven through\n",
                 cmd.strokes.size(), a.count);
    if (cmd.strokes.empty()) continue;
    if (auto st = project::apply_command(*doc, cmd); !st)
      return report(st.error().prepend(a.project));
    added += int(cmd.strokes.size());
  }
  if (auto st = project::save_project(*doc, out); !st) return report(st.error());
  fmt::print("{} stroke(s) added -> {}\n", added, out.string());
  return kExitOk;
}

}  // namespace

void add_suggest_command(CLI::App& app, Action& r_action) {
  auto args = std::make_shared<SuggestArgs>();
  CLI::App* cmd = app.add_subcommand(
      "suggest",
      "Suggest strokes along each view's photo: long, confident, well-spread streamlines of its "
      "orientation field inside its hair mask, root to tip, in pairs with a guide surface each");
  cmd->add_option("PROJECT", args->project, "Project file (.coif)")->required();
  cmd->add_option("--view", args->view,
                  "A side (front, back, left, right, other), a view index, or all")
      ->capture_default_str();
  cmd->add_option("--count", args->count, "Strokes per view")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  auto* out = cmd->add_option("--out", args->out,
                              "Project file to write (in the project's folder)");
  cmd->add_flag("--in-place", args->in_place, "Write the project file itself (keeps a .bak)")
      ->excludes(out);
  cmd->callback([args, &r_action] { r_action = [args] { return run_suggest(*args); }; });
}

}  // namespace coif::cli
