// `coif check PROJECT [--no-surfaces]`: validates a project file and prints every problem by its
// JSON path: the document's values and files, the styling steps, strokes that belong to no
// surface (warnings: they change nothing), and, unless --no-surfaces, whether every guide
// surface can be woven once its strokes are lifted into 3D (a surface that folds names its two
// strokes, where they cross, and how to fix it), which takes the photos' fields and masks.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/core.h>

#include "coif/imaging/image.h"
#include "coif/core/log.h"
#include "coif/pipeline/pipeline.h"
#include "coif/pipeline/stroke_use.h"
#include "coif/project/project_io.h"
#include "command.h"

namespace coif::cli {
namespace {

/// Every image the project names (photos, growth maps) that exists as a regular file, opened by
/// the same safe loader `coif build` uses and checked up to its header: format by magic bytes,
/// declared size and channels within the loader's limits. The first problem of each file.
std::vector<project::Problem> check_image_headers(const project::Document& doc) {
  std::vector<project::Problem> out;
  auto probe = [&](const std::string& field, const std::string& file) {
    if (file.empty()) return;
    const std::filesystem::path resolved = project::resolve_path(doc, file);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(resolved, ec)) return;  // check_files reports it
    auto header = imaging::probe_image(resolved);
    if (!header)
      out.push_back({project::Severity::Error, header.error().kind, field, header.error().message});
  };
  for (std::size_t i = 0; i < doc.views.size(); ++i)
    probe(fmt::format("views[{}].photo", i), doc.views[i].photo);
  probe("parameters.growth.length_map", doc.parameters.growth.length_map);
  probe("parameters.growth.density_map", doc.parameters.growth.density_map);
  return out;
}

int run_check(const std::filesystem::path& path, bool surfaces) {
  std::vector<project::Problem> problems = project::check_project(path);
  // A document that reads also gets the checks only a stage can make (styling steps' tools and
  // parameters), so `check` passes exactly the projects `build` accepts.
  const bool reads = std::none_of(problems.begin(), problems.end(), [](const project::Problem& p) {
    return p.severity == project::Severity::Error;
  });
  std::vector<std::string> weights;
  project::LoadOptions lo;
  lo.check_files = false;
  if (auto doc = project::load_project(path, lo)) {
    if (reads)
      for (project::Problem& p : pipeline::check_stage_inputs(*doc)) problems.push_back(std::move(p));
    // Images that exist are read as far as their header, as `build` would before decoding;
    // a missing file is already reported by the document's file check.
    for (project::Problem& p : check_image_headers(*doc)) problems.push_back(std::move(p));
    for (project::Problem& p : pipeline::unused_stroke_warnings(*doc)) problems.push_back(std::move(p));
    // The surfaces as `build` weaves them (a fold shows only once the strokes are lifted):
    // the pipeline up to the surfaces stage, when everything before it is sound.
    const bool sound = std::none_of(problems.begin(), problems.end(), [](const project::Problem& p) {
      return p.severity == project::Severity::Error;
    });
    if (surfaces && sound && !doc->surfaces.empty()) {
      pipeline::Pipeline pipe(*doc);
      // The stages' warnings (a reversed stroke, an unusable mask) become the check's; their
      // info lines are not its verdict.
      std::vector<std::string> stage_warnings;
      const log::Sink previous = log::set_sink([&](log::Level level, std::string_view text) {
        if (level >= log::Level::Warning) stage_warnings.emplace_back(text);
      });
      const Status s = pipe.update_through(project::Stage::Surfaces);
      log::set_sink(previous);
      for (std::string& w : stage_warnings)
        problems.push_back({project::Severity::Warning, ErrorKind::BadInput, "", std::move(w)});
      if (!s) problems.push_back({project::Severity::Error, s.error().kind, "", s.error().message});
    }
    // Shown with the verdict: how strongly each photo guides the field (0: not at all).
    for (std::size_t i = 0; i < doc->views.size(); ++i)
      weights.push_back(fmt::format(
          "  views[{}] ({}): photo_weight {}{}", i, doc->views[i].photo,
          doc->views[i].photo_weight,
          doc->views[i].photo_weight > 0 ? "" : " (the photo does not guide the field)"));
  }
  int errors = 0, warnings = 0;
  for (const auto& p : problems) {
    const bool is_error = p.severity == project::Severity::Error;
    (is_error ? errors : warnings) += 1;
    // Errors on stderr (where scripts look), warnings too: stdout carries only the verdict.
    fmt::print(stderr, "{}: {}: {}\n", path.string(), is_error ? "error" : "warning", p.text());
  }
  if (errors > 0) {
    fmt::print(stderr, "{}: {} error(s), {} warning(s)\n", path.string(), errors, warnings);
    return kExitBadInput;
  }
  fmt::print("{}: ok ({} warning(s))\n", path.string(), warnings);
  for (const std::string& w : weights) fmt::print("{}\n", w);
  return kExitOk;
}

}  // namespace

void add_check_command(CLI::App& app, Action& r_action) {
  CLI::App* cmd = app.add_subcommand(
      "check", "Validate a project file and print every problem by its JSON path");
  auto path = std::make_shared<std::string>();
  auto no_surfaces = std::make_shared<bool>(false);
  cmd->add_option("PROJECT", *path, "The .coif project file")->required();
  cmd->add_flag("--no-surfaces", *no_surfaces,
                "Skip weaving the guide surfaces (which reads the photos and lifts the strokes)");
  cmd->callback([&r_action, path, no_surfaces] {
    r_action = [path, no_surfaces] { return run_check(*path, !*no_surfaces); };
  });
}

}  // namespace coif::cli
