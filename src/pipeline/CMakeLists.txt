# The Pipeline: every stage's cached output and dirty flags (include/coif/pipeline/pipeline.h).
# Sketch + surfaces and styling take part when their libraries are in the build.
coif_add_stage(pipeline
  SOURCES pipeline.cpp project_volume.cpp photo_masks.cpp hair_probe.cpp strand_accounting.cpp stroke_use.cpp build_command.cpp hair_shaping.cpp
  PUBLIC_DEPS coif::core coif::project coif::head coif::imaging coif::volume coif::field
              coif::growth glm::glm
  PRIVATE_DEPS coif::io fmt::fmt nlohmann_json::nlohmann_json)
if(TARGET coif::surfaces AND TARGET coif::sketch)
  target_link_libraries(coif_pipeline PRIVATE coif::sketch coif::surfaces)
  target_compile_definitions(coif_pipeline PRIVATE COIF_PIPELINE_HAS_SURFACES=1)
endif()
if(TARGET coif::styling)
  target_link_libraries(coif_pipeline PRIVATE coif::styling)
  target_compile_definitions(coif_pipeline PRIVATE COIF_PIPELINE_HAS_STYLING=1)
endif()
