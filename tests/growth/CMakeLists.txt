coif_add_test(growth_tests
  SOURCES follicles_test.cpp grow_test.cpp growth_settings_test.cpp
  LIBS coif::growth coif::imaging)
target_include_directories(growth_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Long hair on the body and around the face, grown through the long_straight template.
coif_add_test(growth_drape_tests
  SOURCES drape_test.cpp tie_routing_test.cpp
  LIBS coif::growth coif::surfaces LABELS slow)
