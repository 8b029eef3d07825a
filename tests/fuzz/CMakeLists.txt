# libFuzzer harnesses for the readers (issue #16), built only with -DCOIF_FUZZ=ON and clang, in
# their own build folder (scripts/fuzz.sh makes build-fuzz): never part of the normal build.
# The libraries they link are compiled with -fsanitize=fuzzer-no-link,address,undefined by the
# top-level CMakeLists when COIF_FUZZ is on.
set(COIF_FUZZ_CORPUS ${PROJECT_SOURCE_DIR}/tests/hardening/corpus)
function(coif_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  coif_target_warnings(${name})
endfunction()
coif_add_fuzzer(fuzz_project LIBS coif::project)
coif_add_fuzzer(fuzz_cy_hair LIBS coif::io)
coif_add_fuzzer(fuzz_usc_data LIBS coif::io)
coif_add_fuzzer(fuzz_gltf LIBS coif::io)
coif_add_fuzzer(fuzz_photo LIBS coif::imaging)
coif_add_fuzzer(fuzz_field LIBS coif::imaging)
coif_add_fuzzer(fuzz_template LIBS coif::surfaces)
coif_add_fuzzer(fuzz_head LIBS coif::head)
