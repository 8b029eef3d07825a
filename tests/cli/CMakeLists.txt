# Runs the real `coif` binary and checks exit statuses and output (COIF_BINARY, see tests/).
if(TARGET coif)
  coif_add_test(cli_tests SOURCES cli_test.cpp score_test.cpp head_test.cpp run_command.cpp
                LIBS coif::core coif::imaging glm::glm LABELS e2e gpu)
  add_dependencies(cli_tests coif)
  target_compile_definitions(cli_tests PRIVATE COIF_BINARY_PATH="$<TARGET_FILE:coif>")
endif()

# The README's main job on the bundled example: `coif build` writes 30k strands, none inside the
# head, in a glTF the Khronos validator passes (with the validator that tests/io installs into
# its build folder).
if(TARGET coif)
  add_executable(example_hair_check example_hair_check.cpp)
  target_link_libraries(example_hair_check PRIVATE coif::io coif::head)
  coif_target_warnings(example_hair_check)
  set(COIF_EXAMPLE_OUT ${CMAKE_CURRENT_BINARY_DIR}/example-build)
  file(MAKE_DIRECTORY ${COIF_EXAMPLE_OUT})
  add_test(NAME example.build
    COMMAND ${CMAKE_COMMAND} -E env OMP_WAIT_POLICY=passive
            $<TARGET_FILE:coif> build
            ${PROJECT_SOURCE_DIR}/assets/examples/long_straight/long_straight.coif
            --out ${COIF_EXAMPLE_OUT}/long_straight.glb --report ${COIF_EXAMPLE_OUT}/report.json)
  set_tests_properties(example.build PROPERTIES FIXTURES_SETUP example_hair TIMEOUT 300
    LABELS "e2e;slow")
  add_test(NAME example.hair_check
    COMMAND example_hair_check ${COIF_EXAMPLE_OUT}/long_straight.glb 30000)
  set_tests_properties(example.hair_check PROPERTIES FIXTURES_REQUIRED example_hair TIMEOUT 300
    LABELS e2e)
  if(COIF_NODE)
    add_test(NAME example.gltf_validator
      COMMAND ${COIF_NODE} ${PROJECT_SOURCE_DIR}/tests/io/validate_gltf.mjs
              ${CMAKE_BINARY_DIR}/tests/io/gltf-validator ${COIF_EXAMPLE_OUT} 1)
    set_tests_properties(example.gltf_validator PROPERTIES
      FIXTURES_REQUIRED "io_gltf_validator;example_hair" SKIP_RETURN_CODE 77 TIMEOUT 300
      LABELS e2e)
  endif()
endif()

# `coif suggest` on the chin bob example (issue #13): its own binary, since it reads the
# projects it writes back through coif::project.
if(TARGET coif)
  coif_add_test(cli_suggest_tests SOURCES suggest_test.cpp run_command.cpp
                LIBS coif::core coif::project glm::glm LABELS e2e)
  add_dependencies(cli_suggest_tests coif)
  target_compile_definitions(cli_suggest_tests PRIVATE COIF_BINARY_PATH="$<TARGET_FILE:coif>")
endif()
