coif_add_test(sketch_tests
  SOURCES
    alignment_test.cpp
    lift_test.cpp
    sketch_test.cpp
    spline_test.cpp
    stroke_spline_test.cpp
    suggest_strokes_test.cpp
    view_frame_test.cpp
  LIBS coif::sketch coif::imaging coif::project coif::head)
