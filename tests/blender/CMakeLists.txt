# The Blender add-on (src/blender/coif_hair) tested with Blender itself in batch mode:
#   blender -b --factory-startup --python-exit-code 1 --python tests/blender/<test>.py -- <args>
# scripts/install-deps.sh installs Debian's blender and python3-numpy; where Blender is absent the
# tests are skipped with a message (exit 77). blender.file_layer needs only python3 and numpy.
set(COIF_BLENDER_SRC ${CMAKE_CURRENT_SOURCE_DIR})
set(COIF_BLENDER_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(COIF_BLENDER_EXAMPLE ${PROJECT_SOURCE_DIR}/assets/examples/long_straight/long_straight.coif)
set(COIF_BLENDER_HAIR ${COIF_BLENDER_WORK}/example/long_straight.hair)
# coif render in the build test uses the same Vulkan driver as the GoogleTest suites.
set(COIF_BLENDER_ENV "${COIF_TEST_ENV};OMP_WAIT_POLICY=passive;BLENDER_USER_SCRIPTS=${COIF_BLENDER_WORK}/user/scripts;BLENDER_USER_CONFIG=${COIF_BLENDER_WORK}/user/config")

# Debian's python3 first (it is the one python3-numpy installs into).
find_program(COIF_PYTHON3 NAMES python3 HINTS /usr/bin)
add_test(NAME blender.file_layer
  COMMAND ${COIF_PYTHON3} ${COIF_BLENDER_SRC}/test_hair_file.py)
set_tests_properties(blender.file_layer PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60 LABELS blender)

find_program(COIF_BLENDER blender)

# coif_blender_test(NAME SCRIPT ARGS...): one Blender run of tests/blender/SCRIPT.
function(coif_blender_test name script)
  if(COIF_BLENDER)
    add_test(NAME blender.${name}
      COMMAND ${COIF_BLENDER} -b --factory-startup --python-exit-code 1
              --python ${COIF_BLENDER_SRC}/${script} -- ${ARGN})
  else()
    add_test(NAME blender.${name}
      COMMAND sh -c "echo 'blender not found: the Blender add-on tests are skipped (scripts/install-deps.sh installs it)'; exit 77")
  endif()
  set_tests_properties(blender.${name} PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "${COIF_BLENDER_ENV}" LABELS blender)
endfunction()

# Fixture: the bundled example built to .hair (with its sidecar and head) and .glb, 2000 strands.
add_test(NAME blender.build_example
  COMMAND ${CMAKE_COMMAND} -E env OMP_WAIT_POLICY=passive
          sh -c "mkdir -p '${COIF_BLENDER_WORK}/example' && '$<TARGET_FILE:coif>' build '${COIF_BLENDER_EXAMPLE}' --strands 2000 --out '${COIF_BLENDER_HAIR}' && '$<TARGET_FILE:coif>' build '${COIF_BLENDER_EXAMPLE}' --strands 2000 --out '${COIF_BLENDER_WORK}/example/long_straight.glb'")
set_tests_properties(blender.build_example PROPERTIES FIXTURES_SETUP blender_example TIMEOUT 300 LABELS blender)

coif_blender_test(import test_import.py
  --addon-dir ${PROJECT_SOURCE_DIR}/src/blender --hair ${COIF_BLENDER_HAIR}
  --render ${COIF_BLENDER_WORK}/import_render.png)
set_tests_properties(blender.import PROPERTIES FIXTURES_REQUIRED blender_example)

coif_blender_test(import_glb test_import_glb.py
  --addon-dir ${PROJECT_SOURCE_DIR}/src/blender --glb ${COIF_BLENDER_WORK}/example/long_straight.glb
  --hair ${COIF_BLENDER_HAIR})
set_tests_properties(blender.import_glb PROPERTIES FIXTURES_REQUIRED blender_example)

coif_blender_test(errors test_errors.py
  --addon-dir ${PROJECT_SOURCE_DIR}/src/blender --hair ${COIF_BLENDER_HAIR}
  --png ${PROJECT_SOURCE_DIR}/assets/examples/long_straight/front.png --work ${COIF_BLENDER_WORK}/errors)
set_tests_properties(blender.errors PROPERTIES FIXTURES_REQUIRED blender_example)

coif_blender_test(build_operator test_build.py
  --addon-dir ${PROJECT_SOURCE_DIR}/src/blender --coif $<TARGET_FILE:coif>
  --project ${COIF_BLENDER_EXAMPLE} --work ${COIF_BLENDER_WORK}/build)

# The zip the script makes installs and enables in a scratch user folder.
add_test(NAME blender.make_addon_zip
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/make-blender-addon.sh ${COIF_BLENDER_WORK}/coif_hair.zip)
set_tests_properties(blender.make_addon_zip PROPERTIES FIXTURES_SETUP blender_zip TIMEOUT 60 LABELS blender)
coif_blender_test(addon_zip test_addon_zip.py --zip ${COIF_BLENDER_WORK}/coif_hair.zip)
# Its own user folders: the installed add-on must not shadow the sources the other tests load.
set_tests_properties(blender.addon_zip PROPERTIES FIXTURES_REQUIRED blender_zip
  ENVIRONMENT "BLENDER_USER_SCRIPTS=${COIF_BLENDER_WORK}/zip-user/scripts;BLENDER_USER_CONFIG=${COIF_BLENDER_WORK}/zip-user/config")

# Build from Blender as an artist runs it: a Blender window (Xvfb), the operator modal until coif
# finishes. Skipped without xvfb-run or Blender.
find_program(COIF_XVFB_RUN xvfb-run)
if(COIF_BLENDER AND COIF_XVFB_RUN)
  add_test(NAME blender.build_modal
    COMMAND ${COIF_XVFB_RUN} -a -s "-screen 0 1280x800x24"
            ${COIF_BLENDER} --factory-startup --python-exit-code 1
            --python ${COIF_BLENDER_SRC}/test_build_modal.py --
            --addon-dir ${PROJECT_SOURCE_DIR}/src/blender --coif $<TARGET_FILE:coif>
            --project ${COIF_BLENDER_EXAMPLE} --work ${COIF_BLENDER_WORK}/build_modal)
else()
  add_test(NAME blender.build_modal
    COMMAND sh -c "echo 'blender or xvfb-run not found: the windowed Build test is skipped'; exit 77")
endif()
set_tests_properties(blender.build_modal PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "${COIF_BLENDER_ENV}" LABELS blender)

# Blender's Comb brush on the imported hair: a Blender window (Xvfb), Sculpt mode, one stroke made of
# real X mouse events (xdotool). Skipped without xvfb-run, xdotool or Blender.
find_program(COIF_XDOTOOL xdotool)
if(COIF_BLENDER AND COIF_XVFB_RUN AND COIF_XDOTOOL)
  add_test(NAME blender.comb
    COMMAND ${COIF_XVFB_RUN} -a -s "-screen 0 1280x800x24"
            ${COIF_BLENDER} --factory-startup --python-exit-code 1
            --python ${COIF_BLENDER_SRC}/test_comb.py --
            --addon-dir ${PROJECT_SOURCE_DIR}/src/blender --hair ${COIF_BLENDER_HAIR})
else()
  add_test(NAME blender.comb
    COMMAND sh -c "echo 'blender, xvfb-run or xdotool not found: the Comb brush test is skipped'; exit 77")
endif()
set_tests_properties(blender.comb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
  ENVIRONMENT "${COIF_BLENDER_ENV}" FIXTURES_REQUIRED blender_example LABELS blender)
