// docs/fidelity.md: the suite's tables, targets and pictures (issue #12 item 1).
#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <string>
#include <thread>

#include <fmt/format.h>

#include "coif/fidelity/suite.h"

namespace coif::fidelity {

namespace fs = std::filesystem;

namespace {

std::string num(double v, int digits) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : std::string("-");
}

std::string verdict(bool ok) { return ok ? "pass" : "**fail**"; }

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

// The stage-by-stage tables of `coif fidelity --diagnose` (fidelity/diagnose.h).
std::string diagnosis_section(const SuiteRun& run) {
  std::string md = "## Where the loss is (diagnosis)\n\n";
  md += "Each stage's own output scored against the truth (`--diagnose`, src/fidelity/diagnose.cpp). "
        "**mask**: the view's hair mask (what the hull carves with) against the truth's closed "
        "silhouette; **hull**: the cells the volume keeps for hair projected into the view (the best "
        "silhouette growth inside it could reach); IoU / precision / recall, front, left, back.\n\n";
  md += "| groom | mask IoU F/L/B | mask prec/rec (mean) | hull-proj IoU F/L/B | hull-proj prec/rec (mean) |\n";
  md += "|---|---|---|---|---|\n";
  for (const GroomResult& r : run.grooms) {
    if (!r.diagnosis) continue;
    const Diagnosis& d = *r.diagnosis;
    double mp = 0, mr = 0, hp = 0, hr = 0;
    for (const auto& v : d.views)
      mp += v.mask_precision / 3, mr += v.mask_recall / 3, hp += v.hull_precision / 3,
          hr += v.hull_recall / 3;
    md += fmt::format("| {} | {} / {} / {} | {} / {} | {} / {} / {} | {} / {} |\n", r.name,
                      num(d.views[0].mask_iou, 2), num(d.views[1].mask_iou, 2),
                      num(d.views[2].mask_iou, 2), num(mp, 2), num(mr, 2),
                      num(d.views[0].hull_iou, 2), num(d.views[1].hull_iou, 2),
                      num(d.views[2].hull_iou, 2), num(hp, 2), num(hr, 2));
  }
  md += "\nIn 3D, in the volume's 1 cm cells: **hull IoU** of the kept cells against the truth's "
        "cells; where the truth's cells are (kept / carved / body); **reach**: the share of kept "
        "cells the rebuilt strands occupy, of truth cells they occupy, and of rebuilt cells the "
        "truth occupies; strand lengths p10 / median / p90, cm; **field**: the solved field at the "
        "truth's kept cells against the truth's line direction, at the cells both occupy (and the "
        "rebuilt strands' own error there), and at truth cells the rebuilt hair misses, degrees.\n\n";
  md += "| groom | hull cells / truth cells | hull IoU | truth kept / carved / body | reach hull / truth / precision | lengths truth | lengths rebuilt | field: truth cells / both (strands) / missed |\n";
  md += "|---|---|---|---|---|---|---|---|\n";
  for (const GroomResult& r : run.grooms) {
    if (!r.diagnosis) continue;
    const Diagnosis& d = *r.diagnosis;
    const double tc = double(std::max<std::int64_t>(1, d.truth_cells));
    md += fmt::format(
        "| {} | {} / {} | {} | {} / {} / {} | {} / {} / {} | {} / {} / {} | {} / {} / {} | {} / {} "
        "({}) / {} |\n",
        r.name, d.hull_cells, d.truth_cells, num(d.hull_iou, 3), num(d.truth_in_hull / tc, 2),
        num(d.truth_carved / tc, 2), num(d.truth_body / tc, 2), num(d.hull_reached, 2),
        num(d.truth_reached, 2), num(d.rebuilt_in_truth, 2), num(d.truth_lengths.p10, 1),
        num(d.truth_lengths.median, 1), num(d.truth_lengths.p90, 1),
        num(d.rebuilt_lengths.p10, 1), num(d.rebuilt_lengths.median, 1),
        num(d.rebuilt_lengths.p90, 1), num(d.field_error_truth_deg, 1),
        num(d.field_error_both_deg, 1), num(d.strands_error_both_deg, 1),
        num(d.field_error_missed_deg, 1));
  }
  return md + "\n";
}

}  // namespace

std::string describe_machine() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(colon + 2);
      break;
    }
  return fmt::format("{}, {} hardware threads", model, std::thread::hardware_concurrency());
}

double mean_direction_error(const GroomResult& r) {
  double sum = 0;
  int n = 0;
  for (const auto& v : r.views)
    if (std::isfinite(v.direction_error_deg)) sum += v.direction_error_deg, ++n;
  return n ? sum / n : std::nan("");
}

double mean_iou(const GroomResult& r) {
  double sum = 0;
  int n = 0;
  for (const auto& v : r.views)
    if (std::isfinite(v.iou)) sum += v.iou, ++n;
  return n ? sum / n : std::nan("");
}

bool meets_targets(const GroomResult& r, const Targets& t) {
  return r.error.empty() && mean_direction_error(r) <= t.direction_error_deg &&
         mean_iou(r) >= t.iou && r.volume.occupancy_iou >= t.occupancy_iou &&
         r.volume.direction_error_deg <= t.direction_error_3d_deg;
}

std::string format_report(const SuiteRun& run, const SuiteOptions& o, const std::string& command,
                          const fs::path& doc_path) {
  const Targets t;
  std::string md;
  md += "# Fidelity against ground truth\n\n";
  md += "Written by `coif fidelity` (src/fidelity/suite.cpp); do not edit by hand, re-run the command.\n\n";
  md += "Each groom below is a hairstyle written by code as explicit strand curves on the canonical "
        "head (src/fidelity/grooms/), not grown by Coif. It is rendered from the front, the "
        "subject's left and the back (opaque photos, the head drawn, orthographic cameras of 48 x 48 "
        "cm); at most 20 strokes are traced along strands visible in those photos and grouped in "
        "pairs into guide surfaces (no template); the project is built by the pipeline as it is "
        "today and the rebuilt hair is scored against the truth:\n\n";
  md += "- **2D direction error**: mean angle between the truth's and the rebuilt hair's strand "
        "directions (the renderer's orientation AOV) over pixels both cover (coverage >= " +
        num(o.view_compare.coverage, 2) + "), degrees;\n";
  md += "- **IoU**: the silhouettes' intersection over union (coverage >= " +
        num(o.view_compare.silhouette_coverage, 2) + ", closed by a " +
        std::to_string(o.view_compare.close_radius) + " px disc);\n";
  md += "- **3D IoU**: occupancy of " + num(o.volume_compare.cell, 1) +
        " cm cells; **3D direction**: mean angle between the cells' line directions where both "
        "occupy; **distances**: mean distance from truth points to the nearest rebuilt strand and "
        "back, cm.\n\n";
  md += fmt::format("Targets (issue #12), mean over the views: 2D direction error <= {:.0f} deg, "
                    "IoU >= {:.2f}; 3D occupancy IoU >= {:.1f}, 3D direction error <= {:.0f} deg.\n\n",
                    t.direction_error_deg, t.iou, t.occupancy_iou, t.direction_error_3d_deg);
  md += "Command: `" + command + "`  \n";
  md += "Machine: " + describe_machine() + "; Vulkan device: " + run.device + "  \n";
  md += fmt::format("Date: {}; {} strands per groom, photos {} px; the whole run took {:.0f} s.\n\n",
                    utc_now(), o.strands, o.framing.size, run.seconds);

  md += "## Summary\n\n";
  md += "| groom | 2D dir (deg) | IoU | 3D IoU | 3D dir (deg) | truth -> rebuilt (cm) | rebuilt -> truth (cm) | targets |\n";
  md += "|---|---|---|---|---|---|---|---|\n";
  int passed = 0;
  for (const GroomResult& r : run.grooms) {
    if (!r.error.empty()) {
      md += "| " + r.name + " | - | - | - | - | - | - | **error** |\n";
      continue;
    }
    const bool ok = meets_targets(r, t);
    passed += ok;
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", r.name,
                      num(mean_direction_error(r), 1), num(mean_iou(r), 3),
                      num(r.volume.occupancy_iou, 3), num(r.volume.direction_error_deg, 1),
                      num(r.volume.truth_to_rebuilt_cm, 2), num(r.volume.rebuilt_to_truth_cm, 2),
                      verdict(ok));
  }
  md += fmt::format("\n{} of {} grooms meet every target.\n\n", passed, run.grooms.size());
  bool diagnosed = false;
  for (const GroomResult& r : run.grooms) diagnosed = diagnosed || r.diagnosis.has_value();
  if (diagnosed) md += diagnosis_section(run);

  for (const GroomResult& r : run.grooms) {
    md += "## " + r.name + "\n\n" + r.description + ".\n\n";
    if (!r.error.empty()) {
      md += "The run failed for this groom: " + r.error + "\n\n";
      continue;
    }
    md += fmt::format("{} truth strands (median length {:.1f} cm); {} strokes in {} surfaces; the "
                      "build grew {} strands in {:.1f} s. Lifting: {:.1f}% of {} control points more than "
                      "1.5 cm from the truth's depth (mean {:.2f} cm); {} surface(s) redrawn.\n\n",
                      r.truth_strands, r.truth_length_cm, r.strokes, r.surfaces, r.rebuilt_strands,
                      r.build_seconds, 100.0 * r.lift.share_far(), r.lift.points, r.lift.mean_cm,
                      r.redraws);
    md += "| view | 2D dir (deg) | IoU | pixels compared | truth px | rebuilt px |\n|---|---|---|---|---|---|\n";
    for (std::size_t v = 0; v < kSuiteSides.size(); ++v) {
      const ViewMetrics& m = r.views[v];
      md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", project::to_string(kSuiteSides[v]),
                        num(m.direction_error_deg, 1), num(m.iou, 3), m.compared, m.truth_pixels,
                        m.rebuilt_pixels);
    }
    const double d2 = mean_direction_error(r), iou = mean_iou(r);
    md += fmt::format("| **mean** | {} ({}) | {} ({}) | | | |\n\n", num(d2, 1),
                      verdict(d2 <= t.direction_error_deg), num(iou, 3), verdict(iou >= t.iou));
    const VolumeMetrics& vm = r.volume;
    md += "| 3D IoU | 3D dir (deg) | truth cells | rebuilt cells | both | truth -> rebuilt (cm) | rebuilt -> truth (cm) |\n";
    md += "|---|---|---|---|---|---|---|\n";
    md += fmt::format("| {} ({}) | {} ({}) | {} | {} | {} | {} | {} |\n\n", num(vm.occupancy_iou, 3),
                      verdict(vm.occupancy_iou >= t.occupancy_iou), num(vm.direction_error_deg, 1),
                      verdict(vm.direction_error_deg <= t.direction_error_3d_deg), vm.truth_cells,
                      vm.rebuilt_cells, vm.both_cells, num(vm.truth_to_rebuilt_cm, 2),
                      num(vm.rebuilt_to_truth_cm, 2));
    if (!r.picture.empty()) {
      std::error_code ec;
      const fs::path base = doc_path.empty() ? fs::current_path() : fs::absolute(doc_path).parent_path();
      fs::path rel = fs::relative(fs::absolute(r.picture), base, ec);
      if (ec || rel.empty()) rel = r.picture;
      md += "Photos (above: front, left, back) and the rebuilt hair from the same cameras (below):\n\n";
      md += "![" + r.name + "](" + rel.generic_string() + ")\n\n";
    }
  }
  return md;
}

}  // namespace coif::fidelity
