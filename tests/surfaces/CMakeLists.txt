coif_add_test(surfaces_tests
  SOURCES build_test.cpp ply_test.cpp templates_test.cpp weave_test.cpp
  LIBS coif::surfaces coif::sketch coif::imaging coif::project coif::head OpenMeshCore)
