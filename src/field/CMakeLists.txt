coif_add_stage(field
  SOURCES problem.cpp multigrid.cpp opennl_solve.cpp local_correction.cpp orientation_field.cpp field_solve.cpp photo_constraints.cpp
  PUBLIC_DEPS coif::volume
  PRIVATE_DEPS CGAL::CGAL)
