# The surfaces stage: guide surfaces woven through lifted strokes, template library, PLY output.
coif_add_stage(surfaces
  SOURCES
    build.cpp
    guide_surface.cpp
    ply.cpp
    surfaces_command.cpp
    templates.cpp
    weave.cpp
  PUBLIC_DEPS coif::sketch OpenMeshCore glm::glm
  PRIVATE_DEPS coif::io nlohmann_json::nlohmann_json fmt::fmt)
# The built-in template library, read at run time from the source tree (see templates.h).
target_compile_definitions(coif_surfaces PRIVATE
  COIF_TEMPLATE_DIR="${PROJECT_SOURCE_DIR}/assets/templates")
