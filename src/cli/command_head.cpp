// `coif head --out head.obj`: writes the canonical head, neck and shoulders.
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "coif/head/head_model.h"
#include "coif/head/mesh_io.h"
#include "command.h"

namespace coif::cli {
namespace {

int run_head(const std::filesystem::path& out) {
  // Refuse a bad path before spending time on the mesh.
  if (!head::is_supported_mesh_extension(out))
    return report(bad_input(out.string() + ": unsupported mesh format '" +
                            out.extension().string() + "': use .obj, .ply, .off or .stl"));
  auto model = head::HeadModel::canonical();
  if (!model) return report(model.error());
  if (Status written = head::write_mesh(model->mesh(), out); !written)
    return report(written.error());
  const auto& mesh = model->mesh();
  fmt::print("coif: wrote the canonical head to {} ({} vertices, {} triangles, scalp {:.0f} cm^2)\n",
             std::filesystem::absolute(out).string(), mesh.n_vertices(), mesh.n_faces(),
             model->scalp_area());
  return kExitOk;
}

}  // namespace

void add_head_command(CLI::App& app, Action& r_action) {
  CLI::App* cmd = app.add_subcommand(
      "head", "Write the canonical head, neck and shoulders (cm, +y up, +z out of the face)");
  auto out = std::make_shared<std::string>();
  cmd->add_option("--out", *out, "Output mesh: .obj, .ply, .off or .stl")->required();
  cmd->callback([&r_action, out] { r_action = [out] { return run_head(*out); }; });
}

}  // namespace coif::cli
