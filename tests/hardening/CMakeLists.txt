# Hardening (issue #16): the bad-input corpus through every reader, saves under SIGKILL.
if(TARGET coif)
  coif_add_test(hardening_tests
    SOURCES bad_input_corpus_test.cpp json_depth_test.cpp ${PROJECT_SOURCE_DIR}/tests/cli/run_command.cpp
    LIBS coif::project coif::io coif::imaging coif::surfaces coif::head LABELS e2e)
  add_dependencies(hardening_tests coif)
  target_compile_definitions(hardening_tests PRIVATE COIF_BINARY_PATH="$<TARGET_FILE:coif>")
endif()
coif_add_test(kill_save_tests
  SOURCES kill_save_test.cpp
  LIBS coif::session coif::io coif::project LABELS slow)
