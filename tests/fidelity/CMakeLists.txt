coif_add_test(fidelity_tests
  SOURCES metrics_test.cpp
  LIBS coif::fidelity)
