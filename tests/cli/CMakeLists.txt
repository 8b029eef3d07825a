# Runs the real `coif` binary and checks exit statuses and output (COIF_BINARY, see tests/).
if(TARGET coif)
  coif_add_test(cli_tests SOURCES cli_test.cpp score_test.cpp run_command.cpp LIBS coif::core)
  add_dependencies(cli_tests coif)
  target_compile_definitions(cli_tests PRIVATE COIF_BINARY_PATH="$<TARGET_FILE:coif>")
endif()
