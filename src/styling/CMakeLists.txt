# Styling tools (paper Sec. 5): one tool per file, parameters in a struct, one entry point.
coif_add_stage(styling
  SOURCES
    strand_ops.cpp selection.cpp cut.cpp extend.cpp density.cpp resample.cpp
    wisps.cpp perturb.cpp head_occupancy.cpp curl.cpp wave.cpp body_collision.cpp tool_schema.cpp styling_step.cpp
  PUBLIC_DEPS coif::core coif::field coif::head coif::volume coif::growth coif::project glm::glm
  PRIVATE_DEPS ${OpenCV_LIBS} fmt::fmt)
