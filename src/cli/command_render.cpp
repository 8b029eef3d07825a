// `coif render PROJECT|HAIR --out IMAGE.png [--width W --height H] [--camera ...|--view V]
// [--aov orientation]`: headless rendering on whatever Vulkan device is found (lavapipe in CI).
// A project is built first (every stage, through the Pipeline); a hair file is drawn on the
// canonical head.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "camera_option.h"
#include "coif/core/progress.h"
#include "coif/head/head_model.h"
#include "coif/head/mesh_arrays.h"
#include "coif/imaging/image.h"
#include "coif/io/strands_io.h"
#include "coif/pipeline/pipeline.h"
#include "coif/project/project_io.h"
#include "coif/render/hair_renderer.h"
#include "coif/render/project_look.h"
#include "coif/sketch/alignment.h"
#include "coif/sketch/splines_command.h"
#include "command.h"
#include "view_camera.h"

namespace coif::cli {
namespace {

namespace fs = std::filesystem;

struct RenderOptions {
  std::string input;
  std::string out;
  std::optional<std::uint32_t> width;
  std::optional<std::uint32_t> height;
  std::string camera = "three-quarter";
  std::string view;
  std::optional<int> strands;
  std::vector<float> key_light;
  std::string aov;
  std::string aov_out;
  bool no_head = false;
  bool no_shadows = false;
  std::string raster = "ppll";
  bool validation = false;
};

fs::path default_aov_path(const fs::path& png) {
  fs::path p = png;
  p.replace_filename(png.stem().string() + "_orientation.exr");
  return p;
}

int run_render(const RenderOptions& o) {
  const fs::path out(o.out);
  if (out.extension() != ".png")
    return report(bad_input("--out " + o.out + ": the image is written as PNG: use a .png name"));
  if (!o.aov.empty() && o.aov != "orientation")
    return report(bad_input("--aov " + o.aov + ": the only output variable is 'orientation'"));
  const fs::path aov_path =
      o.aov.empty() ? fs::path() : (o.aov_out.empty() ? default_aov_path(out) : fs::path(o.aov_out));

  const bool is_project = fs::path(o.input).extension() == ".coif";
  if (!is_project && (!o.view.empty() || o.strands))
    return report(bad_input("--view and --strands need a project (.coif), not " + o.input));

  // The hair and the head: built from a project, or read from a file onto the canonical head.
  Strands strands;
  std::optional<head::HeadModel> own_head;
  const head::HeadModel* head_model = nullptr;
  std::optional<pipeline::Pipeline> built;
  std::optional<render::Camera> view_camera;
  std::uint32_t width = o.width.value_or(1024), height = o.height.value_or(1024);
  if (is_project) {
    auto doc = project::load_project(o.input);
    if (!doc) return report(doc.error());
    if (!o.view.empty()) {
      auto index = sketch::find_view(*doc, o.view);
      if (!index) return report(index.error());
      const project::View& view = doc->views[*index];
      auto fit = sketch::resolve_alignment(view.alignment,
                                           "views[" + std::to_string(*index) + "].alignment");
      if (!fit) return report(fit.error());
      auto photo = imaging::load_image(doc->base_dir / view.photo);
      if (!photo) return report(photo.error());
      // The photo's own size, so the render lies pixel for pixel over it.
      width = o.width.value_or(static_cast<std::uint32_t>(photo->width));
      height = o.height.value_or(static_cast<std::uint32_t>(photo->height));
      project::Alignment scaled = fit->alignment;
      scaled.scale *= static_cast<double>(photo->height) / height;
      view_camera = aligned_view_camera(view, scaled, width, height);
    }
    pipeline::PipelineOptions options;
    options.strand_count = o.strands;
    built.emplace(std::move(*doc), options);
    TerminalProgress progress;
    if (Status ok = built->update(progress); !ok) return report(ok.error());
    strands = built->strands();
    head_model = &built->head();
  } else {
    auto read = io::read_strands(o.input);
    if (!read) return report(read.error());
    strands = std::move(*read);
  }
  if (strands.strand_count() == 0) return report(bad_input(o.input + ": there is no hair to render"));

  head::MeshArrays head;
  if (!o.no_head) {
    if (head_model == nullptr) {
      auto model = head::HeadModel::canonical();
      if (!model) return report(model.error());
      own_head.emplace(std::move(*model));
      head_model = &*own_head;
    }
    head = head::mesh_arrays(head_model->mesh());
  }

  // Frame the hair and the head together.
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& p : strands.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  for (const auto& p : head.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(1u, height));
  auto camera = view_camera ? Result<render::Camera>(*view_camera)
                            : parse_camera_option(o.camera, lo, hi, aspect);
  if (!camera) return report(camera.error());

  render::RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.shadow.enabled = !o.no_shadows;
  auto raster = render::parse_raster_mode(o.raster);
  if (!raster) return report(bad_input("--raster: " + raster.error().message));
  settings.raster = *raster;
  if (built) render::apply_project_look(built->document().parameters.render, settings);
  if (!o.key_light.empty()) settings.key.position = {o.key_light[0], o.key_light[1], o.key_light[2]};
  if (Status ok = render::validate(settings); !ok) return report(ok.error());

  render::Scene scene;
  scene.strands = &strands;
  scene.head_positions = head.positions;
  scene.head_indices = head.indices;
  render::ContextOptions context;
  context.validation = o.validation;
  context.validation_log = std::make_shared<render::ValidationLog>();
  auto stats = render::render_to_files(scene, *camera, settings, out, aov_path, context);
  if (!stats) return report(stats.error());
  // With the layer on, any validation message is a bug in Coif, whatever the image looks like
  // (CI renders with --validation).
  if (const int n = context.validation_log->count(); n > 0)
    return report(internal_error(fmt::format(
        "the Vulkan validation layer reported {} message(s) while rendering; first: {}", n,
        context.validation_log->counted_messages().front())));
  fmt::print("coif: rendered {} strands to {} ({}x{}, {} fragments, {:.0f} ms on the device)\n",
             strands.strand_count(), fs::absolute(out).string(), width, height,
             stats->fragments, stats->total_ms);
  if (!aov_path.empty()) fmt::print("coif: orientation AOV in {}\n", fs::absolute(aov_path).string());
  return kExitOk;
}

}  // namespace

void add_render_command(CLI::App& app, Action& r_action) {
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a project's hair, or a hair file (.glb, .gltf, .hair, .data) on the canonical head, "
      "to a PNG, headless");
  auto o = std::make_shared<RenderOptions>();
  cmd->add_option("INPUT", o->input, "Project (.coif) or hair file (.glb, .gltf, .hair, .data)")
      ->required();
  cmd->add_option("--out", o->out, "Output image (.png)")->required();
  cmd->add_option("--width", o->width, "Image width in pixels (default 1024, or the photo's)")
      ->check(CLI::Range(1u, 16384u));
  cmd->add_option("--height", o->height, "Image height in pixels (default 1024, or the photo's)")
      ->check(CLI::Range(1u, 16384u));
  cmd->add_option("--view", o->view,
                  "Project only: render from this reference view's aligned camera (a side or an "
                  "index), pixel for pixel over its photo");
  cmd->add_option("--strands", o->strands, "Project only: number of strands to grow")
      ->check(CLI::Range(1, 2000000));
  cmd->add_option("--camera", o->camera,
                  "front, back, left, right, three-quarter, or \"eye X Y Z, target X Y Z, fov F\" "
                  "(\"ortho H\" for an orthographic camera H cm from centre to top)")
      ->capture_default_str()
      ->excludes("--view");
  cmd->add_option("--aov", o->aov,
                  "'orientation': also write the strand direction and coverage per pixel (EXR)");
  cmd->add_option("--aov-out", o->aov_out, "Where the AOV goes (default: OUT_orientation.exr)");
  cmd->add_option("--key-light", o->key_light, "Key light position X Y Z in cm (overrides the project's)")
      ->expected(3);
  cmd->add_flag("--no-head", o->no_head, "Draw the hair alone");
  cmd->add_flag("--no-shadows", o->no_shadows, "Skip the self-shadow pass");
  cmd->add_option("--raster", o->raster,
                  "How the hair is rasterised: ppll (the per-pixel linked list, default) or compute "
                  "(screen tiles in compute passes)")
      ->capture_default_str();
  cmd->add_flag("--validation", o->validation, "Enable the Khronos validation layer");
  cmd->callback([&r_action, o] { r_action = [o] { return run_render(*o); }; });
}

}  // namespace coif::cli
