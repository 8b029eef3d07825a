// `coif fidelity [--out DIR] [--doc docs/fidelity.md] [--images DIR] [--grooms a,b]
// [--strands N] [--size PX] [--seed S] [--list]`: the fidelity suite against ground truth
// (issue #12; fidelity/suite.h): every groom's photos, traced project and truth in DIR/<groom>/,
// its build scored in 2D per view and in 3D, the tables and pictures in the report.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "coif/core/atomic_write.h"
#include "coif/core/progress.h"
#include "coif/fidelity/groom.h"
#include "coif/fidelity/suite.h"
#include "command.h"

namespace coif::cli {
namespace {

namespace fs = std::filesystem;

struct FidelityOptions {
  std::string out = "out/fidelity";
  std::string doc;
  std::string images;
  std::vector<std::string> grooms;
  int strands = 8000;
  int size = 640;
  std::uint64_t seed = 1;
  bool list = false;
  bool validation = false;
  std::string mode = "traced";
  int suggested = 20;
  bool diagnose = false;
  std::string command_line;
};

Status write_text(const fs::path& path, const std::string& text) {
  return write_file_atomically(path, [&](const fs::path& tmp) -> Status {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) return io_error(path.string() + ": writing failed");
    return {};
  });
}

int run_fidelity(const FidelityOptions& o) {
  if (o.list) {
    for (const auto& g : fidelity::grooms()) fmt::print("{:16} {}\n", g.name, g.description);
    return kExitOk;
  }
  fidelity::SuiteOptions so;
  so.out_dir = o.out;
  so.grooms = o.grooms;
  so.strands = o.strands;
  so.seed = o.seed;
  so.framing.size = o.size;
  so.render_context.validation = o.validation;
  auto modes = fidelity::parse_stroke_modes(o.mode);
  if (!modes) return report(modes.error());
  so.modes = *modes;
  so.suggested_strokes = o.suggested;
  so.diagnose = o.diagnose;
  // Pictures go beside the report (docs/images/fidelity for docs/fidelity.md) unless told.
  if (!o.images.empty())
    so.images_dir = o.images;
  else if (!o.doc.empty())
    so.images_dir = fs::path(o.doc).parent_path() / "images" / "fidelity";
  else
    so.images_dir = fs::path(o.out) / "pictures";

  TerminalProgress progress;
  auto run = fidelity::run_suite(so, progress);
  if (!run) return report(run.error());

  fmt::print("{:16} {:>8} {:>7} {:>7} {:>8} {:>9} {:>9} {:>8}  targets\n", "groom", "2D deg",
             "IoU", "3D IoU", "3D deg", "t->r cm", "r->t cm", "lift>1.5");
  for (const auto& r : run->grooms) {
    if (!r.error.empty()) {
      fmt::print("{:16} error: {}\n", r.name, r.error);
      continue;
    }
    const bool ok = fidelity::meets_targets(r);
    fmt::print("{:16} {:8.1f} {:7.3f} {:7.3f} {:8.1f} {:9.2f} {:9.2f} {:7.1f}%  {}\n", r.name,
               fidelity::mean_direction_error(r), fidelity::mean_iou(r), r.volume.occupancy_iou,
               r.volume.direction_error_deg, r.volume.truth_to_rebuilt_cm,
               r.volume.rebuilt_to_truth_cm, 100.0 * r.lift.share_far(), ok ? "pass" : "fail");
  }
  if (!o.doc.empty()) {
    const std::string md = fidelity::format_report(*run, so, o.command_line, o.doc);
    if (Status ok = write_text(o.doc, md); !ok) return report(ok.error());
    fmt::print("coif: report in {}\n", fs::absolute(o.doc).string());
  }
  // Missing a target is a measurement, not a failure of the command; a groom that could not be
  // built is.
  for (const auto& r : run->grooms)
    if (!r.error.empty()) return kExitBadInput;
  return kExitOk;
}

}  // namespace

void add_fidelity_command(CLI::App& app, Action& r_action) {
  CLI::App* cmd = app.add_subcommand(
      "fidelity",
      "Run the fidelity suite: ground-truth grooms rendered as photos, strokes traced on them, "
      "the projects built and scored against the truth (2D per view and 3D)");
  auto o = std::make_shared<FidelityOptions>();
  cmd->add_option("--out", o->out, "Folder for each groom's photos, project and truth")
      ->capture_default_str();
  cmd->add_option("--doc", o->doc, "Write the markdown report here (e.g. docs/fidelity.md)");
  cmd->add_option("--images", o->images,
                  "Folder of the side-by-side pictures (default: images/fidelity beside --doc)");
  cmd->add_option("--grooms", o->grooms, "Comma-separated groom names (default: all; see --list)")
      ->delimiter(',');
  cmd->add_option("--strands", o->strands, "Truth strands per groom, and the rebuilt project's")
      ->check(CLI::Range(100, 200000))
      ->capture_default_str();
  cmd->add_option("--size", o->size, "Photo width and height, px")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the grooms and the projects")->capture_default_str();
  cmd->add_flag("--list", o->list, "List the grooms and exit");
  cmd->add_flag("--validation", o->validation, "Enable the Khronos validation layer");
  cmd->add_option("--mode", o->mode,
                  "Strokes of each groom's project: traced (the artist's), photos (none), "
                  "suggested (coif suggest's), or all (three rows per groom)")
      ->capture_default_str();
  cmd->add_option("--suggested", o->suggested, "Suggested strokes in each groom's project, shared over its views (--mode suggested)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("--diagnose", o->diagnose,
                "Also score each stage (masks, hull, growth, field) against the truth");
  cmd->callback([&r_action, o, cmd] {
    // The command as typed, for the report (options in a fixed order).
    std::string line = "coif fidelity";
    for (const auto* opt : cmd->get_options())
      if (opt->count() > 0 && opt->get_name() != "--help")
        line += " " + opt->get_name() + (opt->get_expected_min() > 0 ? " " + opt->as<std::string>() : "");
    o->command_line = line;
    r_action = [o] { return run_fidelity(*o); };
  });
}

}  // namespace coif::cli
