coif_add_test(styling_tests
  SOURCES selection_test.cpp cut_test.cpp extend_test.cpp density_test.cpp resample_test.cpp
          wisps_test.cpp perturb_test.cpp curl_test.cpp wave_test.cpp styling_step_test.cpp tool_schema_test.cpp selection_replay_test.cpp
          body_collision_test.cpp
  LIBS coif::styling)
