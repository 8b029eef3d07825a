coif_add_stage(core
  SOURCES result.cpp log.cpp progress.cpp parallel.cpp atomic_write.cpp
  PUBLIC_DEPS OpenMP::OpenMP_CXX fmt::fmt)
