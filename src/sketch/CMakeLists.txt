# The sketch stage: view alignment, strokes to 2D splines (field Hermite, centripetal
# Catmull-Rom, snapping), lifting onto the head (through HeadModel, no CGAL here), overlays.
coif_add_stage(sketch
  SOURCES
    alignment.cpp
    lift.cpp
    overlay.cpp
    sketch.cpp
    splines_command.cpp
    spline.cpp
    stroke_spline.cpp
    suggest_strokes.cpp
    suggest_view.cpp
    view_frame.cpp
  PUBLIC_DEPS coif::core coif::project coif::imaging coif::head glm::glm
  PRIVATE_DEPS ${OpenCV_LIBS} fmt::fmt)
