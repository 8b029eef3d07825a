// `coif render HAIR --out IMAGE.png [--width W --height H] [--camera ...] [--aov orientation]`:
// headless rendering on whatever Vulkan device is found (lavapipe in CI).
#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "camera_option.h"
#include "coif/head/head_model.h"
#include "coif/io/strands_io.h"
#include "coif/render/hair_renderer.h"
#include "command.h"

namespace coif::cli {
namespace {

namespace fs = std::filesystem;

struct RenderOptions {
  std::string input;
  std::string out;
  std::uint32_t width = 1024;
  std::uint32_t height = 1024;
  std::string camera = "three-quarter";
  std::string aov;
  std::string aov_out;
  bool no_head = false;
  bool no_shadows = false;
  bool validation = false;
};

// The head mesh as the plain arrays the renderer takes.
struct HeadArrays {
  std::vector<glm::vec3> positions, normals;
  std::vector<std::uint32_t> indices;
};

HeadArrays head_arrays(const head::TriMesh& mesh) {
  HeadArrays a;
  a.positions.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    a.positions.emplace_back(p[0], p[1], p[2]);
  }
  for (auto f : mesh.faces())
    for (auto v : mesh.fv_range(f)) a.indices.push_back(static_cast<std::uint32_t>(v.idx()));
  return a;
}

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

  auto strands = io::read_strands(o.input);
  if (!strands) return report(strands.error());

  std::optional<head::HeadModel> head_model;
  HeadArrays head;
  if (!o.no_head) {
    auto model = head::HeadModel::canonical();
    if (!model) return report(model.error());
    head_model.emplace(std::move(*model));
    head = head_arrays(head_model->mesh());
  }

  // Frame the hair and the head together.
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& p : strands->positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  for (const auto& p : head.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const float aspect = static_cast<float>(o.width) / static_cast<float>(std::max(1u, o.height));
  auto camera = parse_camera_option(o.camera, lo, hi, aspect);
  if (!camera) return report(camera.error());

  render::RenderSettings settings;
  settings.width = o.width;
  settings.height = o.height;
  settings.shadow.enabled = !o.no_shadows;
  if (Status ok = render::validate(settings); !ok) return report(ok.error());

  render::Scene scene;
  scene.strands = &*strands;
  scene.head_positions = head.positions;
  scene.head_indices = head.indices;
  render::ContextOptions context;
  context.validation = o.validation;
  auto stats = render::render_to_files(scene, *camera, settings, out, aov_path, context);
  if (!stats) return report(stats.error());
  fmt::print("coif: rendered {} strands to {} ({}x{}, {} fragments, {:.0f} ms on the device)\n",
             strands->strand_count(), fs::absolute(out).string(), o.width, o.height,
             stats->fragments, stats->total_ms);
  if (!aov_path.empty()) fmt::print("coif: orientation AOV in {}\n", fs::absolute(aov_path).string());
  return kExitOk;
}

}  // namespace

void add_render_command(CLI::App& app, Action& r_action) {
  CLI::App* cmd = app.add_subcommand(
      "render", "Render hair (.glb, .gltf, .hair, .data) on the canonical head to a PNG, headless");
  auto o = std::make_shared<RenderOptions>();
  cmd->add_option("INPUT", o->input, "Hair file: .glb, .gltf, .hair or .data")->required();
  cmd->add_option("--out", o->out, "Output image (.png)")->required();
  cmd->add_option("--width", o->width, "Image width in pixels")
      ->capture_default_str()->check(CLI::Range(1u, 16384u));
  cmd->add_option("--height", o->height, "Image height in pixels")
      ->capture_default_str()->check(CLI::Range(1u, 16384u));
  cmd->add_option("--camera", o->camera,
                  "front, back, left, right, three-quarter, or \"eye X Y Z, target X Y Z, fov F\"")
      ->capture_default_str();
  cmd->add_option("--aov", o->aov,
                  "'orientation': also write the strand direction and coverage per pixel (EXR)");
  cmd->add_option("--aov-out", o->aov_out, "Where the AOV goes (default: OUT_orientation.exr)");
  cmd->add_flag("--no-head", o->no_head, "Draw the hair alone");
  cmd->add_flag("--no-shadows", o->no_shadows, "Skip the self-shadow pass");
  cmd->add_flag("--validation", o->validation, "Enable the Khronos validation layer");
  cmd->callback([&r_action, o] { r_action = [o] { return run_render(*o); }; });
}

}  // namespace coif::cli
