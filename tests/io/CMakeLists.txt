coif_add_test(io_tests
  SOURCES cy_hair_test.cpp usc_data_test.cpp usd_curves_test.cpp gltf_test.cpp strands_io_test.cpp
          hair_sidecar_test.cpp
  LIBS coif::io nlohmann_json::nlohmann_json)

# The Khronos glTF validator over files written by coif::io: three ctest tests chained by
# fixtures. The validator is an npm package pinned by tests/io/validator/package-lock.json and
# installed into the build tree (never the source tree) once per build folder.
add_executable(io_write_gltf_samples write_gltf_samples.cpp)
target_link_libraries(io_write_gltf_samples PRIVATE coif::io nlohmann_json::nlohmann_json)
coif_target_warnings(io_write_gltf_samples)

set(COIF_GLTF_VALIDATOR_PREFIX ${CMAKE_CURRENT_BINARY_DIR}/gltf-validator)
set(COIF_GLTF_SAMPLES ${CMAKE_CURRENT_BINARY_DIR}/gltf-samples)

add_test(NAME io.install_gltf_validator
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_validator.sh ${COIF_GLTF_VALIDATOR_PREFIX})
set_tests_properties(io.install_gltf_validator PROPERTIES
  FIXTURES_SETUP io_gltf_validator SKIP_RETURN_CODE 77 TIMEOUT 300 RESOURCE_LOCK npm LABELS e2e)

add_test(NAME io.write_gltf_samples COMMAND io_write_gltf_samples ${COIF_GLTF_SAMPLES})
set_tests_properties(io.write_gltf_samples PROPERTIES FIXTURES_SETUP io_gltf_samples LABELS e2e)

find_program(COIF_NODE node)
if(COIF_NODE)
  add_test(NAME io.gltf_validator
    COMMAND ${COIF_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.mjs
            ${COIF_GLTF_VALIDATOR_PREFIX} ${COIF_GLTF_SAMPLES} 10)
else()
  add_test(NAME io.gltf_validator COMMAND bash -c "echo 'node not found: glTF validation skipped'; exit 77")
endif()
set_tests_properties(io.gltf_validator PROPERTIES
  FIXTURES_REQUIRED "io_gltf_validator;io_gltf_samples" SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS e2e)
