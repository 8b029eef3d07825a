coif_add_test(pipeline_tests
  SOURCES pipeline_test.cpp build_command_test.cpp photo_hull_pipeline_test.cpp photo_field_pipeline_test.cpp
    project_volume_test.cpp
  LIBS coif::pipeline coif::io coif::imaging)
target_include_directories(pipeline_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
