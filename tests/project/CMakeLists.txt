coif_add_test(project_tests
  SOURCES project_io_test.cpp project_save_test.cpp project_check_test.cpp history_test.cpp
          document_test.cpp example_long_straight_test.cpp selection_io_test.cpp photo_weight_test.cpp
          tie_part_io_test.cpp param_schema_test.cpp
          test_util.cpp
  LIBS coif::project nlohmann_json::nlohmann_json)
