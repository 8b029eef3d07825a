// `coif score PROJECT [--strands N] [--json OUT.json] [--masks DIR]`: builds the project's hair
// and measures, for every reference view, how well it matches the photo from the view's aligned
// camera: the mean strand-direction error against the photo's orientation field and the IoU of
// the hair silhouettes (definitions in score.h).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "coif/core/log.h"
#include "coif/core/progress.h"
#include "coif/head/head_model.h"
#include "coif/imaging/image.h"
#include "coif/imaging/orientation_field.h"
#include "coif/pipeline/pipeline.h"
#include "coif/project/project_io.h"
#include "coif/render/hair_renderer.h"
#include "coif/sketch/alignment.h"
#include "coif/sketch/sketch.h"
#include "coif/sketch/stroke_spline.h"
#include "command.h"
#include "score.h"
#include "view_camera.h"

namespace coif::cli {
namespace {

namespace fs = std::filesystem;

struct ScoreOptions {
  std::string project;
  std::optional<int> strands;
  std::string json;
  std::string masks;
  ScoreParams params;
};

struct ViewRow {
  std::size_t index = 0;
  std::string side;
  std::string photo;
  ViewScore score;
};

Status write_mask(const std::vector<std::uint8_t>& mask, int w, int h, const fs::path& path) {
  imaging::Image img = imaging::make_image(w, h, 1);
  for (std::size_t i = 0; i < mask.size(); ++i) img.pixels[i] = mask[i] ? 1.0f : 0.0f;
  return imaging::write_image(img, path);
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

int run_score(const ScoreOptions& o) {
  auto doc = project::load_project(o.project);
  if (!doc) return report(doc.error());
  if (doc->views.empty())
    return report(bad_input(o.project +
                            ": the project has no reference views (\"views\"), so there is no photo "
                            "to score against: add a view with a photo"));
  if (!o.masks.empty()) {
    std::error_code ec;
    fs::create_directories(o.masks, ec);
    if (ec) return report(bad_input("--masks " + o.masks + ": cannot create the folder: " + ec.message()));
  }

  // Check every view's alignment and photo before the (long) build.
  struct ViewInput {
    project::Alignment alignment;
    imaging::Image photo;
  };
  std::vector<ViewInput> inputs;
  for (std::size_t v = 0; v < doc->views.size(); ++v) {
    auto fit = sketch::resolve_alignment(doc->views[v].alignment,
                                         "views[" + std::to_string(v) + "].alignment");
    if (!fit) return report(fit.error());
    auto photo = sketch::load_view_photo(*doc, v);
    if (!photo) return report(photo.error());
    // A photo larger than the analysis size (imaging::kAnalysisSize) is scored at that size,
    // where the pipeline's field was computed, its alignment rescaled to the reduced pixels; so
    // it also renders within the device's image limits.
    project::Alignment alignment = fit->alignment;
    if (imaging::analysis_scale(photo->width, photo->height) > 1.0) {
      imaging::Image reduced = imaging::reduce_to_analysis_size(*photo);
      const double sx = double(photo->width) / reduced.width, sy = double(photo->height) / reduced.height;
      *photo = std::move(reduced);
      alignment.scale *= 0.5 * (sx + sy);
      for (project::Landmark& l : alignment.landmarks) l.photo /= glm::dvec2(sx, sy);
    }
    inputs.push_back({alignment, std::move(*photo)});
  }

  pipeline::PipelineOptions options;
  // The build's own count by default: the score judges the hair `coif build` makes (a sparser
  // groom drops strands differently and its silhouette closes less).
  options.strand_count = o.strands ? *o.strands : doc->parameters.growth.strand_count;
  const imaging::OrientationParams field_params = sketch::orientation_params(doc->parameters.imaging);
  pipeline::Pipeline built(std::move(*doc), options);
  {
    TerminalProgress progress;
    if (Status ok = built.update(progress); !ok) return report(ok.error());
  }
  const project::Document& d = built.document();
  const Strands& strands = built.strands();
  if (strands.strand_count() == 0)
    return report(bad_input(o.project + ": the project grows no hair, there is nothing to score"));

  // The head occludes the hair behind it; only the hair's AOV coverage is scored.
  std::vector<glm::vec3> head_positions;
  std::vector<std::uint32_t> head_indices;
  const head::TriMesh& mesh = built.head().mesh();
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    head_positions.emplace_back(p[0], p[1], p[2]);
  }
  for (auto f : mesh.faces())
    for (auto v : mesh.fv_range(f)) head_indices.push_back(static_cast<std::uint32_t>(v.idx()));
  render::Scene scene;
  scene.strands = &strands;
  scene.head_positions = head_positions;
  scene.head_indices = head_indices;

  auto renderer = render::HairRenderer::create();
  if (!renderer) return report(renderer.error());

  std::vector<ViewRow> rows;
  for (std::size_t v = 0; v < d.views.size(); ++v) {
    const project::View& view = d.views[v];
    const imaging::Image& photo = inputs[v].photo;
    const std::string where = fmt::format("views[{}] ({})", v, view.photo);

    // The pipeline's field when it computed one (same parameters), else the photo's own.
    imaging::OrientationField field;
    if (v < built.view_fields().size() && !built.view_fields()[v].empty()) {
      const imaging::OrientationField& f = built.view_fields()[v];
      field = f.width == photo.width && f.height == photo.height
                  ? f
                  : imaging::resample_orientation_field(f, photo.width, photo.height);
    } else {
      auto computed = imaging::compute_photo_orientation_field(photo, field_params);
      if (!computed) {
        computed.error().prepend(where);
        return report(computed.error());
      }
      field = std::move(*computed);
    }
    auto region = photo_hair_region(photo, field, o.params);
    if (!region) return report(region.error());

    const auto w = static_cast<std::uint32_t>(photo.width), h = static_cast<std::uint32_t>(photo.height);
    render::RenderSettings settings;
    settings.width = w;
    settings.height = h;
    settings.shadow.enabled = false;  // the AOV does not depend on lighting
    settings.orientation_aov = true;
    const render::Camera camera = aligned_view_camera(view, inputs[v].alignment, w, h);
    auto frame = renderer->render(scene, camera, settings);
    if (!frame) return report(frame.error());
    if (frame->stats.dropped_fragments > 0)
      log::warning("{}: {} hair fragments did not fit the renderer's pool; coverage may be low",
                   where, frame->stats.dropped_fragments);

    auto silhouette = rendered_silhouette(frame->orientation, photo.width, photo.height, o.params);
    if (!silhouette) return report(silhouette.error());
    auto score = score_view(field, *region, *silhouette, frame->orientation, o.params);
    if (!score) return report(score.error());
    rows.push_back({v, std::string(project::to_string(view.side)), view.photo, *score});

    if (!o.masks.empty()) {
      const fs::path dir(o.masks);
      for (auto [mask, name] : {std::pair{&*region, "photo_hair"}, std::pair{&*silhouette, "rendered_hair"}})
        if (Status ok = write_mask(*mask, photo.width, photo.height,
                                   dir / fmt::format("view{}_{}.png", v, name));
            !ok)
          return report(ok.error());
    }
  }

  // Overall: the angle error over all compared pixels together, the IoU averaged over views.
  double angle_sum = 0, iou_sum = 0;
  std::int64_t compared = 0;
  fmt::print("coif: scored {} strands against {} view(s) of {}\n", strands.strand_count(),
             rows.size(), o.project);
  fmt::print("{:>4}  {:<6}  {:>15}  {:>6}  {:>16}\n", "view", "side", "angle error deg", "IoU",
             "pixels compared");
  for (const ViewRow& r : rows) {
    fmt::print("{:>4}  {:<6}  {:>15.2f}  {:>6.3f}  {:>16}\n", r.index, r.side,
               r.score.angle_error_deg, r.score.iou, r.score.compared);
    if (r.score.compared > 0) angle_sum += r.score.angle_error_deg * static_cast<double>(r.score.compared);
    compared += r.score.compared;
    iou_sum += r.score.iou;
  }
  const double overall_angle =
      compared > 0 ? angle_sum / static_cast<double>(compared) : std::nan("");
  const double overall_iou = iou_sum / static_cast<double>(rows.size());
  fmt::print("{:>4}  {:<6}  {:>15.2f}  {:>6.3f}  {:>16}\n", "all", "", overall_angle, overall_iou,
             compared);

  if (!o.json.empty()) {
    nlohmann::json j;
    j["project"] = o.project;
    j["strands"] = strands.strand_count();
    j["thresholds"] = {{"confidence", o.params.confidence}, {"coverage", o.params.coverage},
                       {"silhouette_coverage", o.params.silhouette_coverage},
                       {"texture", o.params.texture}};
    j["views"] = nlohmann::json::array();
    for (const ViewRow& r : rows)
      j["views"].push_back({{"index", r.index},
                            {"side", r.side},
                            {"photo", r.photo},
                            {"angle_error_deg", number_or_null(r.score.angle_error_deg)},
                            {"iou", r.score.iou},
                            {"compared", r.score.compared},
                            {"photo_hair", r.score.photo_hair},
                            {"rendered_hair", r.score.rendered_hair},
                            {"intersection", r.score.intersection}});
    j["overall"] = {{"angle_error_deg", number_or_null(overall_angle)},
                    {"iou", overall_iou},
                    {"compared", compared}};
    std::ofstream out(o.json, std::ios::binary);
    out << j.dump(2) << "\n";
    out.close();
    if (!out) return report(bad_input("--json " + o.json + ": cannot write the file"));
  }
  return kExitOk;
}

}  // namespace

void add_score_command(CLI::App& app, Action& r_action) {
  CLI::App* cmd = app.add_subcommand(
      "score",
      "Build a project's hair and score it against every reference photo from the view's aligned "
      "camera: mean strand-direction error (degrees, modulo 180) over confident hair pixels, and "
      "the IoU of the rendered hair silhouette with the photo's hair region");
  auto o = std::make_shared<ScoreOptions>();
  cmd->add_option("PROJECT", o->project, "Project (.coif)")->required();
  cmd->add_option("--strands", o->strands,
                  "Number of strands to grow (default: the project's "
                  "parameters.growth.strand_count, as `coif build` grows; fewer scores faster on a "
                  "software rasteriser)")
      ->check(CLI::Range(1, 2000000));
  cmd->add_option("--json", o->json, "Also write the numbers to this JSON file");
  cmd->add_option("--masks", o->masks,
                  "Write each view's photo hair region and rendered silhouette as PNGs here "
                  "(viewN_photo_hair.png, viewN_rendered_hair.png)");
  cmd->add_option("--confidence", o->params.confidence,
                  "Photo orientation confidence that counts as confident hair")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  cmd->add_option("--coverage", o->params.coverage,
                  "Rendered hair coverage where strand directions are compared")
      ->check(CLI::Range(0.001f, 1.0f))
      ->capture_default_str();
  cmd->add_option("--silhouette-coverage", o->params.silhouette_coverage,
                  "Rendered hair coverage that starts the silhouette (closed afterwards)")
      ->check(CLI::Range(0.001f, 1.0f))
      ->capture_default_str();
  cmd->add_option("--texture", o->params.texture,
                  "Fine-texture RMS (gray levels in [0, 1]) that marks hair in a photo without alpha")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  cmd->callback([&r_action, o] { r_action = [o] { return run_score(*o); }; });
}

}  // namespace coif::cli
