#include "coif/surfaces/surfaces_command.h"

#include <fmt/format.h>

#include "coif/project/project_io.h"

namespace coif::surfaces {
namespace {

Status check_folder(const std::filesystem::path& p, std::string_view option) {
  const auto parent = std::filesystem::absolute(p).parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(parent, ec))
    return not_found(fmt::format("{} {}: the folder {} does not exist", option, p.string(),
                                 parent.string()));
  return {};
}

}  // namespace

Result<SurfacesSummary> run_surfaces_command(const SurfacesCommandArgs& args, Progress& progress) {
  COIF_TRY(check_folder(args.out, "--out"));
  if (args.save_template) COIF_TRY(check_folder(*args.save_template, "--save-template"));
  auto doc = project::load_project(args.project);
  if (!doc) return doc.error();
  auto head = sketch::load_project_head(*doc);
  if (!head) return head.error();
  auto surfaces = build_guide_surfaces(*doc, *head, args.build, progress);
  if (!surfaces) return surfaces.error();
  if (args.save_template) {
    const int i = args.template_surface;
    if (i < 0 || static_cast<std::size_t>(i) >= surfaces->size())
      return bad_input(fmt::format("--surface {}: the project has {} guide surface(s)", i,
                                   surfaces->size()));
    const auto& s = (*surfaces)[i];
    COIF_TRY(save_template(s, args.save_template->stem().string(),
                           fmt::format("saved from {} of {}", s.name, args.project.filename().string()),
                           *args.save_template));
  }
  COIF_TRY(write_surfaces_ply(*surfaces, args.out, args.encoding));
  SurfacesSummary sum;
  sum.surfaces = surfaces->size();
  for (const auto& s : *surfaces) {
    sum.vertices += s.vertices.size();
    sum.triangles += s.triangles.size();
  }
  return sum;
}

}  // namespace coif::surfaces
