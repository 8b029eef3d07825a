coif_add_test(volume_tests
  SOURCES volume_test.cpp volume_edit_test.cpp voxelize_test.cpp constraints_test.cpp
    face_clearance_test.cpp photo_hull_test.cpp part_line_test.cpp
  LIBS coif::volume)
target_include_directories(volume_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The one test that instantiates CGAL (the reference for the hand-written SAT test).
coif_add_test(volume_cgal_tests
  SOURCES triangle_box_test.cpp
  LIBS coif::volume CGAL::CGAL)
