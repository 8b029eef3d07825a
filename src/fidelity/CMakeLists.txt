# The fidelity stage: scores a rebuilt groom against a ground-truth groom (issue #12), in 2D per
# rendered view and in 3D over the strands.
coif_add_stage(fidelity
  SOURCES metrics.cpp strand_distance.cpp cell_occupancy.cpp
          # The suite (ground-truth grooms, photos, traced strokes, the runner): docs/fidelity.md.
          drape.cpp groom_registry.cpp photos.cpp trace.cpp suite.cpp report.cpp lift_error.cpp artist_touches.cpp stroke_mode.cpp diagnose.cpp
          grooms/style.cpp grooms/chin_bob.cpp grooms/long_layered.cpp grooms/ponytail.cpp
          grooms/shoulder_curly.cpp grooms/short_crop.cpp grooms/side_swept.cpp grooms/bun.cpp
  PUBLIC_DEPS coif::core glm::glm coif::head coif::growth coif::project coif::render
  PRIVATE_DEPS fmt::fmt ${OpenCV_LIBS} coif::sketch coif::pipeline coif::io OpenImageIO::OpenImageIO)
