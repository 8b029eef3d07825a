#pragma once
// `coif surfaces PROJECT --out FILE.ply [--ascii] [--save-template FILE.json --surface I]`:
// builds every guide surface of a project (build.h) and writes them with their flow (ply.h);
// optionally saves one sketched surface as a reusable "mesh" template (templates.h).
#include <filesystem>
#include <optional>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/surfaces/build.h"
#include "coif/surfaces/ply.h"

namespace coif::surfaces {

struct SurfacesCommandArgs {
  std::filesystem::path project;
  std::filesystem::path out;                      ///< .ply
  PlyEncoding encoding = PlyEncoding::BinaryLittleEndian;
  std::optional<std::filesystem::path> save_template;  ///< a .json template file to write
  int template_surface = 0;                       ///< which of the output surfaces to save
  SurfaceBuildOptions build;
};

struct SurfacesSummary {
  std::size_t surfaces = 0;
  std::size_t vertices = 0;
  std::size_t triangles = 0;
};

Result<SurfacesSummary> run_surfaces_command(const SurfacesCommandArgs& args,
                                             Progress& progress = null_progress());

}  // namespace coif::surfaces
