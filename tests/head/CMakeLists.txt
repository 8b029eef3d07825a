coif_add_test(head_tests
  SOURCES canonical_head_test.cpp head_model_test.cpp mesh_io_test.cpp
          ../support/canonical_head_cache_test.cpp
  LIBS coif::head GTest::gmock)
