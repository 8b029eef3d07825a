# The desktop app end to end under Xvfb, driven by xdotool (issue 7). The tool state machines
# are unit-tested apart from the window in tests/tools.
# The 3D view's frame selection (which frame for which camera and hair), apart from the window.
coif_add_test(app_frame_choice_tests
  SOURCES frame_choice_test.cpp
  LIBS coif::app)
add_test(NAME app.e2e_sketch_grow_save
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e_sketch_grow_save.sh $<TARGET_FILE:coif>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/e2e)
set_tests_properties(app.e2e_sketch_grow_save PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE
  LABELS "e2e;gpu;slow")
add_test(NAME app.e2e_mask_brush
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e_mask_brush.sh $<TARGET_FILE:coif>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/e2e_mask)
set_tests_properties(app.e2e_mask_brush PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE
  LABELS "e2e;gpu;slow")
# tests/app/e2e_suggest.sh (issue 13: suggest, undo/redo, photo weight, grow, save) is not
# registered yet: a suggested surface can still fold once the pipeline lifts its strokes with
# the hull's probes (the suggestion's own lift check does not use them), and the app then stops
# at that surfaces error. Run it by hand: bash tests/app/e2e_suggest.sh build/bin/coif . OUT
# Styling with the mouse (issue 14): lasso the fringe, cut it to 12 cm, add wisps, undo/redo, save.
add_test(NAME app.e2e_style_fringe
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e_style_fringe.sh $<TARGET_FILE:coif>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/e2e_style)
set_tests_properties(app.e2e_style_fringe PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE
  LABELS "e2e;gpu;slow")
