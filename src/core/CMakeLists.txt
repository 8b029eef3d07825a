coif_add_stage(core
  SOURCES result.cpp log.cpp progress.cpp parallel.cpp
  PUBLIC_DEPS OpenMP::OpenMP_CXX fmt::fmt)
